#pragma once
// Reads .environment files: plain text, '#' starts a comment. Two kinds of line:
//   <frame> <name> <x> <y> <z> <size>
//     a key: frame an AMC frame number (integer >= 0), position in world ASF units, size the
//     radius (>= 0); an object keyed once is static (there on every frame), one keyed more
//     often exists from its first to its last key and moves linearly between them.
//   attach <name> <bone> <dx> <dy> <dz> <size> [<first> <last>]
//     an object carried by a bone: at the bone's end plus (dx, dy, dz) in its posed axis frame
//     R·C; with first and last (AMC frame numbers) only on those frames. In a .scene's
//     environment the bone is written <character>/<bone>. The bone is checked against the
//     skeletons when the scene loads (core/scene/scene_environment.h), not here.
//   look <first> <last> <name> [<who>] | ignore <first> <last> <name> [<who>] |
//   priority <name> <factor>
//     directives (environment.h); their names are checked when the scene loads, since a
//     .scene's characters may be named too (and <who>, a .scene's character, only there).
// The leading comment block is kept in Environment::header.

#include <string>
#include <string_view>

#include "core/io/environment.h"
#include "core/util/error.h"

namespace glance {

// Parses environment text; `file` names it in errors. Fails with file:line on a wrong field
// count, a non-integer or negative frame, a non-numeric or non-finite number, a negative size,
// an object listed twice for the same frame, a name used both keyed and attached, an object
// attached twice, a range whose first frame is after its last, or a negative priority factor.
Expected<Environment> parse_environment(std::string_view text, const std::string& file);
// Reads `path` and parses it; fails when the file cannot be read or does not parse.
Expected<Environment> load_environment(const std::string& path);

}  // namespace glance
