#pragma once
// Reads .environment files: plain text, '#' starts a comment, one line per object per frame:
//   <frame> <name> <x> <y> <z> <size>
// frame an AMC frame number (integer >= 0), position in world ASF units, size the radius (>= 0).

#include <string>
#include <string_view>

#include "core/io/environment.h"
#include "core/util/error.h"

namespace glance {

// Parses environment text; `file` names it in errors. Fails with file:line on a wrong field
// count, a non-integer or negative frame, a non-numeric or non-finite number, a negative size,
// or an object listed twice for the same frame.
Expected<Environment> parse_environment(std::string_view text, const std::string& file);
// Reads `path` and parses it; fails when the file cannot be read or does not parse.
Expected<Environment> load_environment(const std::string& path);

}  // namespace glance
