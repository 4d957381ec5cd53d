// Loading scenes for the viewer: all or nothing, errors naming the file.

#include <fstream>

#include <gtest/gtest.h>

#include "tests/ui/scene/scene_test_paths.h"
#include "ui/scene/scene.h"

namespace glance::scene {
namespace {

TEST(FileKind, FromExtensionAnyCase) {
  EXPECT_EQ(file_kind("a/b/walk.asf"), FileKind::skeleton);
  EXPECT_EQ(file_kind("WALK.ASF"), FileKind::skeleton);
  EXPECT_EQ(file_kind("x.amc"), FileKind::motion);
  EXPECT_EQ(file_kind("room.environment"), FileKind::environment);
  EXPECT_EQ(file_kind("room.env"), FileKind::environment);
  EXPECT_EQ(file_kind("notes.txt"), FileKind::unknown);
  EXPECT_EQ(file_kind("asf"), FileKind::unknown);
  EXPECT_EQ(base_name("/a/b/walk.amc"), "walk.amc");
  EXPECT_EQ(base_name("walk.amc"), "walk.amc");
}

TEST(LoadScene, DemoSceneLoadsEveryPart) {
  auto s = load_scene({test::demo_asf(), test::demo_amc(), test::demo_env()}, 120.0);
  ASSERT_TRUE(s) << s.error().str();
  EXPECT_TRUE(s->has_skeleton);
  EXPECT_TRUE(s->has_motion);
  EXPECT_TRUE(s->has_environment);
  EXPECT_EQ(s->frame_count(), 600);  // the generator writes 600 frames at 120 fps
  EXPECT_EQ(s->track.frame_count, 600);
  ASSERT_EQ(s->track.object_count, 3);
  EXPECT_EQ(s->track.names[0], "ball");
  // Frame 1 of the file: the ball at (-4.4043, 22.7398, 25.4363), radius 1.2.
  EXPECT_NEAR(s->track.frame(0).position[0].x, -4.4043, 1e-12);
  EXPECT_NEAR(s->track.frame(0).position[0].z, 25.4363, 1e-12);
  EXPECT_DOUBLE_EQ(s->track.frame(0).radius[0], 1.2);
}

TEST(LoadScene, SkeletonAloneGetsOneNeutralFrame) {
  auto s = load_scene({test::demo_asf(), "", ""}, 120.0);
  ASSERT_TRUE(s) << s.error().str();
  EXPECT_FALSE(s->has_motion);
  ASSERT_EQ(s->frame_count(), 1);
  EXPECT_EQ(s->motion.channel_count, s->skeleton.channel_count());
  for (int c = 0; c < s->motion.channel_count; ++c) EXPECT_EQ(s->motion.frame(0)[c], 0.0);
}

TEST(LoadScene, MotionWithoutSkeletonIsRefused) {
  auto s = load_scene({"", test::demo_amc(), ""}, 120.0);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, test::demo_amc());
}

TEST(LoadScene, BadFilesNameTheFile) {
  const std::string bad = ::testing::TempDir() + "/glance_bad.environment";
  std::ofstream(bad) << "1 ball 0 0 0 1\n2 ball zero 0 0 1\n";
  auto s = load_scene({test::demo_asf(), test::demo_amc(), bad}, 120.0);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, bad);
  EXPECT_EQ(s.error().line, 2);
  auto missing = load_scene({"/nonexistent/x.asf", "", ""}, 120.0);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().str().find("/nonexistent/x.asf"), std::string::npos);
}

}  // namespace
}  // namespace glance::scene
