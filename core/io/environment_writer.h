#pragma once
// Writes an Environment back as .environment text (environment_reader.h reads it): the
// header comment block as kept, then one `attach` line per carried object, then the keys of the
// keyed objects, frame by frame, objects in document order within a frame. Numbers are written
// in the shortest form that reads back to the same double, so parse(format(env)) gives the
// same objects, keys and offsets bit for bit.

#include <string>

#include "core/io/environment.h"

namespace glance {

// The text of `env`; never fails. Names and bones are written as they are: one holding a space
// or '#' would not read back as the same word.
std::string format_environment(const Environment& env);

}  // namespace glance
