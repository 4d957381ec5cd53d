// The one loader: a lone clip as a one-character scene, all or nothing, errors naming the file.

#include <algorithm>
#include <fstream>

#include <gtest/gtest.h>

#include "core/scene/scene_loader.h"
#include "tests/ui/scene/scene_test_paths.h"

namespace glance {
namespace {

TEST(LoadScene, DemoSceneLoadsEveryPart) {
  auto s = load_scene(SceneFiles{test::demo_asf(), test::demo_amc(), test::demo_env()});
  ASSERT_TRUE(s) << s.error().str();
  ASSERT_EQ(s->characters.size(), 1u);
  EXPECT_FALSE(s->is_multi());
  EXPECT_TRUE(s->has_motion());
  EXPECT_EQ(s->characters[0].name, "stick-swing");
  EXPECT_TRUE(s->characters[0].placement.identity);
  EXPECT_EQ(s->environment_path, test::demo_env());
  EXPECT_EQ(s->input_paths(),
            (std::vector<std::string>{test::demo_env(), test::demo_asf(), test::demo_amc()}));
  EXPECT_EQ(s->frame_count(), 600);  // the generator writes 600 frames at 120 fps
  EXPECT_EQ(s->objects.frame_count, 600);
  ASSERT_EQ(s->objects.object_count, 3);
  EXPECT_EQ(s->objects.names[0], "ball");
  // Frame 1: the ball, carried by the right hand, at (-4.4043, 22.7398, 25.4363) to the 4
  // decimals the demo file once listed it with; radius 1.2.
  EXPECT_TRUE(s->environment.objects[0].attached());
  EXPECT_NEAR(s->objects.frame(0).position[0].x, -4.4043, 5e-5);
  EXPECT_NEAR(s->objects.frame(0).position[0].y, 22.7398, 5e-5);
  EXPECT_NEAR(s->objects.frame(0).position[0].z, 25.4363, 5e-5);
  EXPECT_DOUBLE_EQ(s->objects.frame(0).radius[0], 1.2);
}

// The gaze models turn the bones below the root down to the head: a loaded clip keeps their
// values as read already (its values then), alone or in a scene.
TEST(LoadScene, AClipKeepsItsHeadChainAsRead) {
  auto s = load_scene(SceneFiles{test::demo_asf(), test::demo_amc(), test::demo_env()});
  ASSERT_TRUE(s) << s.error().str();
  const Motion& m = s->characters[0].motion;
  const Skeleton& sk = s->characters[0].skeleton;
  std::vector<int> want;
  const std::vector<int> chain = sk.chain_to(sk.find("head"));
  for (std::size_t i = 1; i < chain.size(); ++i)
    for (int d = 0; d < sk.channels(chain[i]).count; ++d)
      want.push_back(sk.channels(chain[i]).first + d);
  std::sort(want.begin(), want.end());
  ASSERT_FALSE(want.empty());
  EXPECT_EQ(m.kept_channels, want);
  ASSERT_EQ(m.kept_values.size(), want.size() * static_cast<std::size_t>(m.frame_count()));
  for (int f = 0; f < m.frame_count(); ++f)
    for (std::size_t i = 0; i < want.size(); ++i)
      ASSERT_EQ(m.kept_values[static_cast<std::size_t>(f) * want.size() + i], m.frame(f)[want[i]]);
  auto scene = load_scene(SceneFiles{"", "", "", test::demo("street.scene")});
  ASSERT_TRUE(scene) << scene.error().str();
  for (const SceneCharacter& c : scene->characters) EXPECT_FALSE(c.motion.kept_channels.empty());
}

TEST(LoadScene, SkeletonAloneGetsOneNeutralFrame) {
  auto s = load_scene(SceneFiles{test::demo_asf(), "", ""});
  ASSERT_TRUE(s) << s.error().str();
  EXPECT_FALSE(s->has_motion());
  ASSERT_EQ(s->frame_count(), 1);
  EXPECT_EQ(s->characters[0].motion.channel_count, s->characters[0].skeleton.channel_count());
  for (int c = 0; c < s->characters[0].motion.channel_count; ++c)
    EXPECT_EQ(s->characters[0].motion.frame(0)[c], 0.0);
}

TEST(LoadScene, MotionWithoutSkeletonIsRefused) {
  auto s = load_scene(SceneFiles{"", test::demo_amc(), ""});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, test::demo_amc());
}

TEST(LoadScene, BadFilesNameTheFile) {
  const std::string bad = ::testing::TempDir() + "/glance_bad.environment";
  std::ofstream(bad) << "1 ball 0 0 0 1\n2 ball zero 0 0 1\n";
  auto s = load_scene(SceneFiles{test::demo_asf(), test::demo_amc(), bad});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, bad);
  EXPECT_EQ(s.error().line, 2);
  auto missing = load_scene(SceneFiles{"/nonexistent/x.asf", "", ""});
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().str().find("/nonexistent/x.asf"), std::string::npos);
}

TEST(LoadScene, AClipAndItsEnvironmentBothBrokenReportTheClipsError) {
  // The environment is read beside the clip, on another core; the error reported is still the
  // clip's, as when they were read one after the other.
  const std::string dir = ::testing::TempDir();
  const std::string amc = dir + "/glance_both_bad.amc", env = dir + "/glance_both_bad.environment";
  std::ofstream(amc) << ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\nnosuchbone 1 2 3\n";
  std::ofstream(env) << "1 ball 0 0 0 1\n2 ball zero 0 0 1\n";
  for (int run = 0; run < 20; ++run) {
    auto s = load_scene(SceneFiles{test::demo_asf(), amc, env});
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().file, amc);
    EXPECT_EQ(s.error().line, 5);
  }
  // The environment's own error once the clip is good.
  auto s = load_scene(SceneFiles{test::demo_asf(), test::demo_amc(), env});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, env);
  EXPECT_EQ(s.error().line, 2);
}

}  // namespace
}  // namespace glance
