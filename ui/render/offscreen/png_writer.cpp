#include "ui/render/offscreen/png_writer.h"

#include <csetjmp>
#include <string>
#include <vector>

#include <png.h>

#include "core/io/file_io.h"

namespace glance::render {

namespace {

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))
      ->append(reinterpret_cast<const char*>(data), length);
}

void no_flush(png_structp) {}

// libpng reports errors by longjmp; this function owns nothing with a destructor, so jumping
// out of it is safe. Returns the libpng message, or null on success.
const char* encode(std::string* out, const std::uint8_t* rgba, int width, int height,
                   png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return "png_create_write_struct failed";
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return "png_create_info_struct failed";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return "libpng failed while encoding";
  }
  png_set_write_fn(png, out, append_bytes, no_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  // Fast compression: frames are written in sequences; size matters less than time.
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    rows[y] = const_cast<png_bytep>(rgba + stride * static_cast<std::size_t>(y));
  }
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return nullptr;
}

}  // namespace

bool write_png(const std::string& path, const std::uint8_t* rgba, int width, int height,
               std::string& error) {
  if (width <= 0 || height <= 0 || rgba == nullptr) {
    error = "cannot write an empty image to " + path;
    return false;
  }
  // Encoded in memory, then written by the one atomic write every Glance output goes through.
  std::string bytes;
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  if (const char* failure = encode(&bytes, rgba, width, height, rows.data())) {
    error = "writing " + path + ": " + failure;
    return false;
  }
  if (auto written = write_file_atomic(path, bytes); !written) {
    error = written.error().str();
    return false;
  }
  return true;
}

}  // namespace glance::render
