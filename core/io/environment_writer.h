#pragma once
// Writes an Environment back as .environment text (environment_reader.h reads it): the
// header comment block as kept; then each object's first line in document order (its `attach`
// line, or its first key), so that reading back numbers the objects the same; then the other
// keys, frame by frame, objects in document order within a frame. Numbers are written in the
// shortest form that reads back to the same double, so parse(format(env)) gives the same
// objects, in the same order, with the same keys and offsets bit for bit. An object with no
// keys and no attachment is not written.

#include <string>

#include "core/io/environment.h"

namespace glance {

// The text of `env`; never fails. Names and bones are written as they are: one holding a space
// or '#' would not read back as the same word.
std::string format_environment(const Environment& env);

}  // namespace glance
