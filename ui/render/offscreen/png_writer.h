#pragma once
// Writes RGBA8 images as PNG files, atomically: a reader sees the old file or the whole new one.

#include <cstdint>
#include <string>

namespace glance::render {

// Writes `rgba` (width * height * 4 bytes, top row first) to `path` as an 8-bit RGBA PNG, through
// the atomic write of core/io/file_io.h (a temporary beside `path`, renamed over it). Fails (false,
// reason in `error`, no file left behind) when the directory is missing or unwritable, the size is
// not positive or libpng reports an error.
bool write_png(const std::string& path, const std::uint8_t* rgba, int width, int height,
               std::string& error);

}  // namespace glance::render
