#include "ui/render/offscreen/png_writer.h"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

namespace glance::render {

namespace {

// libpng reports errors by longjmp; this function owns nothing with a destructor, so jumping
// out of it is safe. Returns the libpng message, or null on success.
const char* encode(std::FILE* file, const std::uint8_t* rgba, int width, int height,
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
  png_init_io(png, file);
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
  std::string temp = path + ".tmp-XXXXXX";
  const int fd = mkstemp(temp.data());
  if (fd < 0) {
    error = "cannot create a temporary file beside " + path + ": " + std::strerror(errno);
    return false;
  }
  std::FILE* file = fdopen(fd, "wb");
  if (file == nullptr) {
    error = "cannot open " + temp + ": " + std::strerror(errno);
    close(fd);
    unlink(temp.c_str());
    return false;
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  const char* failure = encode(file, rgba, width, height, rows.data());
  const bool flushed = std::fflush(file) == 0;
  const bool closed = std::fclose(file) == 0;
  if (failure != nullptr || !flushed || !closed) {
    error = "writing " + path + ": " + (failure ? failure : std::strerror(errno));
    unlink(temp.c_str());
    return false;
  }
  // mkstemp creates the file 0600; an image is an ordinary file.
  chmod(temp.c_str(), 0644);
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    error = "cannot rename " + temp + " to " + path + ": " + std::strerror(errno);
    unlink(temp.c_str());
    return false;
  }
  return true;
}

}  // namespace glance::render
