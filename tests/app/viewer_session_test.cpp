// The ViewerSession alone (no widgets): loading, playback, parameters, exports, quitting.

#include <fstream>

#include <gtest/gtest.h>

#include "tests/app/recording_dialogs.h"
#include "tests/ui/scene/scene_test_paths.h"
#include "ui/app/viewer_session.h"

namespace glance::ui {
namespace {

using test::demo_amc;
using test::demo_asf;
using test::demo_env;

class Model : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(model.open_files({demo_asf(), demo_amc(), demo_env()}));
    ASSERT_TRUE(rec.alerts.empty());
  }
  test::RecordingDialogs rec;
  ViewerSession model{rec.make()};
};

TEST(ModelEmpty, TitleIsJustGlance) {
  test::RecordingDialogs rec;
  ViewerSession m(rec.make());
  EXPECT_EQ(m.title(), "Glance");
  EXPECT_EQ(m.playback().frame_count(), 0);
  EXPECT_FALSE(m.document().modified());
  EXPECT_TRUE(m.may_quit());
  EXPECT_TRUE(rec.questions.empty());
}

TEST_F(Model, TitleNamesTheMotionFile) {
  EXPECT_EQ(model.title(), "Glance \xe2\x80\x94 stick-swing.amc");
  EXPECT_EQ(model.playback().frame_count(), 600);
  EXPECT_EQ(model.playback().frame(), 0);
}

TEST_F(Model, BadFileKeepsThePreviousSceneAndAlerts) {
  const std::string dir = test::temp_dir("badfile");
  const std::string bad = dir + "/broken.asf";
  std::ofstream(bad) << ":version 1.10\n:bonedata\n  begin\n    id 1\n    name x\n    dof rw\n";
  model.playback().set_frame(42);
  EXPECT_FALSE(model.open(bad));
  ASSERT_EQ(rec.alerts.size(), 1u);
  EXPECT_NE(rec.alerts[0].find("broken.asf"), std::string::npos) << rec.alerts[0];
  EXPECT_EQ(model.document().files().asf, demo_asf());
  EXPECT_EQ(model.playback().frame_count(), 600);
  EXPECT_EQ(model.playback().frame(), 42);

  EXPECT_FALSE(model.open(dir + "/missing.amc"));
  EXPECT_EQ(rec.alerts.size(), 2u);
  EXPECT_FALSE(model.open(dir + "/notes.txt"));
  EXPECT_EQ(rec.alerts.size(), 3u);
  EXPECT_EQ(model.title(), "Glance \xe2\x80\x94 stick-swing.amc");
}

TEST_F(Model, OpeningAnotherMotionKeepsSkeletonAndEnvironment) {
  ASSERT_TRUE(model.open(test::demo("still.amc")));
  EXPECT_EQ(model.title(), "Glance \xe2\x80\x94 still.amc");
  EXPECT_EQ(model.document().files().asf, demo_asf());
  EXPECT_EQ(model.document().files().environment, demo_env());
  EXPECT_TRUE(!model.scene().environment_path.empty());
  EXPECT_EQ(model.playback().frame_count(), model.scene().characters[0].motion.frame_count());
}

TEST_F(Model, StepAndLoop) {
  model.playback().set_loop(true);
  model.playback().step(-1);
  EXPECT_EQ(model.playback().frame(), 599);
  model.playback().step(1);
  EXPECT_EQ(model.playback().frame(), 0);
  model.playback().set_loop(false);
  model.playback().step(-1);
  EXPECT_EQ(model.playback().frame(), 0);
  model.playback().last();
  EXPECT_EQ(model.playback().frame(), 599);
  model.playback().step(5);
  EXPECT_EQ(model.playback().frame(), 599);
  model.playback().set_frame(100000);
  EXPECT_EQ(model.playback().frame(), 599);
}

TEST_F(Model, PlaybackAdvancesInRealTimeAtTheClipRate) {
  model.playback().set_playing(true);
  ASSERT_TRUE(model.playback().playing());
  // 120 fps: half a second is 60 frames, in any number of ticks.
  for (int i = 0; i < 50; ++i) model.playback().advance(0.01);
  EXPECT_EQ(model.playback().frame(), 60);
  model.playback().set_speed(2.0);
  model.playback().advance(0.25);
  EXPECT_EQ(model.playback().frame(), 120);
  // Looping wraps: 600 frames at 240 frames/s is 2.5 s.
  model.playback().advance(2.5);
  EXPECT_EQ(model.playback().frame(), 120);
  // Without loop it stops at the last frame.
  model.playback().set_loop(false);
  model.playback().advance(10.0);
  EXPECT_EQ(model.playback().frame(), 599);
  EXPECT_FALSE(model.playback().playing());
  // Paused: time passes, nothing moves.
  model.playback().advance(1.0);
  EXPECT_EQ(model.playback().frame(), 599);
}

TEST_F(Model, ParameterChangeRecomputesGazeAndMarksUnexported) {
  // Find a frame where the head actually turns toward something.
  int f = 0;
  for (; f < model.playback().frame_count(); ++f) {
    model.playback().set_frame(f);
    if (model.view().gaze.fixated) break;
  }
  ASSERT_LT(f, model.playback().frame_count());
  const double yaw_half = model.view().gaze.head_yaw_deg;
  const glm::dvec3 forward_half = model.view().gaze.head_forward;
  GazeParams p = model.params();
  p.k = 1.0;
  ASSERT_TRUE(model.set_params(p));
  EXPECT_TRUE(model.document().modified());
  // Head turn scales with k (eq. 3.2): k = 1 turns twice as far as k = 0.5 in yaw.
  EXPECT_NEAR(model.view().gaze.head_yaw_deg, 2.0 * yaw_half, 1e-6 + 1e-6 * std::abs(yaw_half));
  EXPECT_NE(model.view().gaze.head_forward, forward_half);

  p.k = 1.5;  // out of range: refused with a message, nothing changes
  EXPECT_FALSE(model.set_params(p));
  EXPECT_EQ(rec.alerts.size(), 1u);
  EXPECT_EQ(model.params().k, 1.0);

  model.reset_params();
  EXPECT_EQ(model.params().k, GazeParams{}.k);
}

TEST_F(Model, QuittingWithUnexportedChangesAsks) {
  EXPECT_TRUE(model.may_quit());
  EXPECT_TRUE(rec.questions.empty());
  GazeParams p = model.params();
  p.k2 = 3.0;
  model.set_params(p);
  rec.answer = false;
  EXPECT_FALSE(model.may_quit());
  rec.answer = true;
  EXPECT_TRUE(model.may_quit());
  EXPECT_EQ(rec.questions.size(), 2u);
  // An export clears the flag.
  const std::string dir = test::temp_dir("quit");
  ASSERT_TRUE(model.exports().export_format(*find_output_format("amc"), dir + "/out.amc"));
  EXPECT_FALSE(model.document().modified());
  EXPECT_TRUE(model.may_quit());
  EXPECT_EQ(rec.questions.size(), 2u);
}

TEST_F(Model, ExportsMatchGlanceCliAugmentByteForByte) {
  GazeParams p = model.params();
  p.k = 0.8;
  p.k1 = 2.0;
  p.k3 = 0.25;
  p.fov_h = 70.0;
  p.eye_limit = 30.0;
  ASSERT_TRUE(model.set_params(p));
  const std::string dir = test::temp_dir("export");
  ASSERT_TRUE(model.exports().export_format(*find_output_format("amc"), dir + "/viewer.amc"));
  ASSERT_TRUE(model.exports().export_format(*find_output_format("eyes"), dir + "/viewer.csv"));
  const std::string cmd = std::string(GLANCE_CLI) + " augment --asf '" + demo_asf() + "' --amc '" +
                          demo_amc() + "' --env '" + demo_env() +
                          "' --k 0.8 --k1 2 --k3 0.25 --fov-h 70 --eye-limit 30 --out-amc '" + dir +
                          "/cli.amc' --out-eyes '" + dir + "/cli.csv'";
  ASSERT_EQ(test::run(cmd), 0) << cmd;
  const std::string cli_amc = test::slurp(dir + "/cli.amc");
  ASSERT_GT(cli_amc.size(), 1000u);
  EXPECT_TRUE(cli_amc == test::slurp(dir + "/viewer.amc"));
  EXPECT_TRUE(test::slurp(dir + "/cli.csv") == test::slurp(dir + "/viewer.csv"));
  // And the gaze really changed the head: the output differs from the input.
  EXPECT_FALSE(cli_amc == test::slurp(demo_amc()));
}

TEST_F(Model, ExportNeverOverwritesAnInputAndAsksBeforeReplacing) {
  const std::string before = test::slurp(demo_amc());
  EXPECT_FALSE(model.exports().export_format(*find_output_format("amc"), demo_amc()));
  EXPECT_FALSE(model.exports().export_format(*find_output_format("eyes"), demo_env()));
  EXPECT_EQ(rec.alerts.size(), 2u);
  EXPECT_TRUE(rec.questions.empty());  // refused outright, not asked
  EXPECT_TRUE(test::slurp(demo_amc()) == before);

  const std::string dir = test::temp_dir("overwrite");
  const std::string out = dir + "/existing.csv";
  std::ofstream(out) << "keep me";
  rec.answer = false;
  EXPECT_FALSE(model.exports().export_format(*find_output_format("eyes"), out));
  EXPECT_EQ(rec.questions.size(), 1u);
  EXPECT_EQ(test::slurp(out), "keep me");
  rec.answer = true;
  EXPECT_TRUE(model.exports().export_format(*find_output_format("eyes"), out));
  EXPECT_EQ(test::slurp(out).rfind("frame,state,target,", 0), 0u);
  // Atomic: no temporary file is left next to it.
  EXPECT_EQ(test::run("test $(ls -A '" + dir + "' | wc -l) -eq 1"), 0);
}

TEST_F(Model, SkeletonWithEyeBonesWritesTheAsfAndItsAmcLikeTheCli) {
  const std::string dir = test::temp_dir("asf-eyes");
  const OutputFormat& asf = *find_output_format("asf");
  ASSERT_TRUE(model.exports().export_format(asf, dir + "/viewer.asf"));
  const std::string cmd = std::string(GLANCE_CLI) + " augment --asf '" + demo_asf() + "' --amc '" +
                          demo_amc() + "' --env '" + demo_env() + "' --out-asf '" + dir +
                          "/cli.asf' --out-amc '" + dir + "/cli.amc'";
  ASSERT_EQ(test::run(cmd), 0) << cmd;
  const std::string cli_asf = test::slurp(dir + "/cli.asf");
  EXPECT_NE(cli_asf.find("name lefteye"), std::string::npos);
  EXPECT_TRUE(cli_asf == test::slurp(dir + "/viewer.asf"));
  const std::string cli_amc = test::slurp(dir + "/cli.amc");
  EXPECT_NE(cli_amc.find("\nrighteye "), std::string::npos);
  EXPECT_TRUE(cli_amc == test::slurp(dir + "/viewer.amc"));

  // The AMC beside it passes the same guard: an input is refused, an existing file asked for.
  rec.alerts.clear();
  EXPECT_FALSE(model.exports().export_format(asf, demo_asf()));
  EXPECT_EQ(rec.alerts.size(), 1u);
  const std::string other = test::temp_dir("asf-eyes-replace");
  std::ofstream(other + "/mine.amc") << "keep me";
  rec.answer = false;
  EXPECT_FALSE(model.exports().export_format(asf, other + "/mine.asf"));
  EXPECT_EQ(rec.questions.size(), 1u);
  EXPECT_EQ(test::slurp(other + "/mine.amc"), "keep me");
  EXPECT_FALSE(std::ifstream(other + "/mine.asf").good());
}

TEST_F(Model, StatusShowsFrameTimeAndGaze) {
  model.playback().set_frame(119);
  model.view();
  const std::string s = model.status();
  EXPECT_NE(s.find("Frame 120 / 600"), std::string::npos) << s;
  EXPECT_NE(s.find("0.992 s"), std::string::npos) << s;  // 119 / 120
  EXPECT_NE(s.find("paused"), std::string::npos) << s;
  EXPECT_NE(s.find("gaze: "), std::string::npos) << s;
}

}  // namespace
}  // namespace glance::ui
