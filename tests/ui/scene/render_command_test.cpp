// glance-cli render end to end: files, sizes, repeatability and bad input.

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/ui/scene/scene_test_paths.h"

namespace glance::test {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::string& args) {
  const std::string cmd = std::string(GLANCE_CLI) + " render --asf '" + demo_asf() + "' --amc '" +
                          demo_amc() + "' --env '" + demo_env() + "' " + args + " 2>/dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Width and height from a PNG's IHDR chunk; false when it is not a PNG.
bool png_size(const std::string& png, int& w, int& h) {
  if (png.size() < 24 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return false;
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  w = be32(16);
  h = be32(20);
  return true;
}

std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/glance_render_" + name;
  std::system(("rm -rf '" + dir + "'").c_str());
  return dir;
}

TEST(RenderCommand, OneFrameAtTheDefaultSizeIsTheSameOnEveryRun) {
  const std::string dir = fresh_dir("one");
  std::system(("mkdir -p '" + dir + "'").c_str());
  ASSERT_EQ(run("--frame 200 --out '" + dir + "/a.png'"), 0);
  ASSERT_EQ(run("--frame 200 --out '" + dir + "/b.png'"), 0);
  ASSERT_EQ(run("--frame 300 --out '" + dir + "/c.png'"), 0);
  const std::string a = read_all(dir + "/a.png");
  int w = 0, h = 0;
  ASSERT_TRUE(png_size(a, w, h));
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
  EXPECT_TRUE(a == read_all(dir + "/b.png"));
  EXPECT_FALSE(a == read_all(dir + "/c.png"));  // the character moved
}

TEST(RenderCommand, FrameRangeWritesOneFilePerFrame) {
  const std::string dir = fresh_dir("range");
  ASSERT_EQ(run("--frames 10:12 --out-dir '" + dir + "' --width 320 --height 180"), 0);
  for (const char* f : {"/frame_00010.png", "/frame_00011.png", "/frame_00012.png"}) {
    int w = 0, h = 0;
    ASSERT_TRUE(png_size(read_all(dir + f), w, h)) << f;
    EXPECT_EQ(w, 320);
    EXPECT_EQ(h, 180);
  }
  EXPECT_TRUE(read_all(dir + "/frame_00013.png").empty());
}

int run_scene(const std::string& args) {
  const std::string cmd = std::string(GLANCE_CLI) + " render --scene '" +
                          demo("rolling-spheres.scene") + "' " + args + " 2>/dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RenderCommand, SceneRendersEveryCharacterRepeatably) {
  const std::string dir = fresh_dir("scene");
  std::system(("mkdir -p '" + dir + "'").c_str());
  ASSERT_EQ(run_scene("--frame 100 --model natural --alpha-h 0.9 --out '" + dir + "/a.png'"), 0);
  ASSERT_EQ(run_scene("--frame 100 --model natural --alpha-h 0.9 --out '" + dir + "/b.png'"), 0);
  ASSERT_EQ(run_scene("--frame 100 --model natural --alpha-h 0.1 --out '" + dir + "/c.png'"), 0);
  const std::string a = read_all(dir + "/a.png");
  int w = 0, h = 0;
  ASSERT_TRUE(png_size(a, w, h));
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
  EXPECT_TRUE(a == read_all(dir + "/b.png"));
  EXPECT_FALSE(a == read_all(dir + "/c.png"));  // the natural model's head share shows
  EXPECT_EQ(run_scene("--frame 0 --out '" + dir + "/x.png'"), 2);  // scene frames count from 1
  EXPECT_EQ(run_scene("--frame 1 --asf a.asf --out '" + dir + "/x.png'"), 2);
}

TEST(RenderCommand, BadUsageAndBadInputExitTwo) {
  const std::string dir = fresh_dir("bad");
  EXPECT_EQ(run("--frame 9999 --out '" + dir + "/x.png'"), 2);  // no such AMC frame
  EXPECT_EQ(run("--frames 5:2 --out-dir '" + dir + "'"), 2);
  EXPECT_EQ(run("--frame 1"), 2);  // --out missing
  EXPECT_EQ(run("--frame 1 --out x.png --frames 1:2 --out-dir d"), 2);
  EXPECT_EQ(run("--frame 1 --out '" + dir + "/x.png' --k 2"), 2);
  EXPECT_EQ(run("--frame 1 --out '" + dir + "/x.png' --width 0"), 2);
  EXPECT_TRUE(read_all(dir + "/x.png").empty());
}

}  // namespace
}  // namespace glance::test
