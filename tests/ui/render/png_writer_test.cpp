#include "ui/render/offscreen/png_writer.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <png.h>

#include "scene_fixtures.h"
#include "ui/render/offscreen/offscreen_renderer.h"

namespace glance::render {
namespace {

namespace fs = std::filesystem;

// Decodes a PNG to RGBA8 with libpng's simplified API; false when it is not a readable PNG.
bool read_png(const std::string& path, int& width, int& height, std::vector<std::uint8_t>& rgba) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return false;
  image.format = PNG_FORMAT_RGBA;
  rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr)) return false;
  width = int(image.width);
  height = int(image.height);
  return true;
}

fs::path temp_dir(const char* name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(PngWriter, RoundTripsPixelsTopRowFirst) {
  const fs::path dir = temp_dir("glance_png_roundtrip");
  // 3 x 2: top row red, green, blue; bottom row white, black, half-transparent grey.
  const std::vector<std::uint8_t> rgba = {255, 0,   0,   255, 0, 255, 0, 255, 0,   0,   255, 255,
                                          255, 255, 255, 255, 0, 0,   0, 255, 128, 128, 128, 128};
  std::string error;
  const std::string path = (dir / "tiny.png").string();
  ASSERT_TRUE(write_png(path, rgba.data(), 3, 2, error)) << error;
  int width = 0, height = 0;
  std::vector<std::uint8_t> back;
  ASSERT_TRUE(read_png(path, width, height, back));
  EXPECT_EQ(width, 3);
  EXPECT_EQ(height, 2);
  EXPECT_EQ(back, rgba);
  // Only the image is left in the directory: the temporary file was renamed.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(PngWriter, MissingDirectoryFailsWithThePathAndLeavesNothing) {
  const fs::path dir = temp_dir("glance_png_missing");
  const std::string path = (dir / "no" / "such" / "dir.png").string();
  const std::vector<std::uint8_t> rgba(4 * 4 * 4, 7);
  std::string error;
  EXPECT_FALSE(write_png(path, rgba.data(), 4, 4, error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_FALSE(write_png((dir / "empty.png").string(), rgba.data(), 0, 4, error));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(RenderToPng, WritesTheSamePixelsAsRenderToPixels) {
  const fs::path dir = temp_dir("glance_render_png");
  const DrawList list = testing::sixteen_figures();
  const OrbitCamera camera = testing::framing_camera(list, 1280, 720);
  const std::string path = (dir / "figures.png").string();
  std::string error;
  ASSERT_TRUE(render_to_png(list, camera, 1280, 720, path, error)) << error;
  std::printf("wrote %s\n", path.c_str());
  std::vector<std::uint8_t> expected;
  ASSERT_TRUE(render_to_pixels(list, camera, 1280, 720, expected, error)) << error;
  int width = 0, height = 0;
  std::vector<std::uint8_t> back;
  ASSERT_TRUE(read_png(path, width, height, back));
  EXPECT_EQ(width, 1280);
  EXPECT_EQ(height, 720);
  EXPECT_EQ(back, expected);
}

}  // namespace
}  // namespace glance::render
