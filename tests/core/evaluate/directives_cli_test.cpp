// glance-cli augment with directives in the environment file (look / ignore / priority), on
// the real 07_05 walk with both models: two objects travel with the walker, a large one that
// attention prefers and a small one it leaves alone; each directive must change that choice on
// exactly its frames, and every bad directive line exits 2 with file:line: message.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include "core/gaze/head_frame.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/file_io.h"
#include "core/kinematics/pose.h"
#include "tests/core/support/cli_fixture.h"
#include "tests/core/support/eye_table.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

class DirectivesCli : public test::CliFixture, public ::testing::WithParamInterface<const char*> {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    asf_ = test::shared_path("mocap/07-walk.asf");
    amc_ = test::shared_path("mocap/07_05-walk.amc");
    skeleton_ = load_asf(asf_).value();
    motion_ = load_amc(amc_, skeleton_).value();
    head_ = build_head_frame(skeleton_, GazeParams{}).value();
    objects_ = travelling_objects();
  }

  // "big" (radius 2 head lengths) 25 head lengths ahead of the head and 8 to its left, "small"
  // (0.3) as far to its right, both keyed every 4 frames at the head's position (axes of frame
  // 0: the walk goes straight), so that both stay in view and move alike.
  std::string travelling_objects() const {
    Pose pose;
    pose.resize(skeleton_.bone_count());
    const double scale = motion_.angle_scale();
    compute_chain_pose(skeleton_, head_.chain, motion_.frame(0), scale, pose);
    const glm::dmat3 r0 = pose.rotation[head_.bone];
    const glm::dvec3 fwd = r0 * head_.forward, left = r0 * head_.left;
    const double L = head_.length;
    std::string out;
    char buf[256];
    const int n = motion_.frame_count();
    for (int f = 0; f < n; f = f + 4 < n || f == n - 1 ? f + 4 : n - 1) {
      compute_chain_pose(skeleton_, head_.chain, motion_.frame(f), scale, pose);
      const glm::dvec3 c = pose.start[head_.bone];
      const glm::dvec3 big = c + 25.0 * L * fwd + 8.0 * L * left;
      const glm::dvec3 small = c + 25.0 * L * fwd - 8.0 * L * left;
      const int number = motion_.frame_numbers[f];
      std::snprintf(buf, sizeof buf, "%d big %.9g %.9g %.9g %.9g\n%d small %.9g %.9g %.9g %.9g\n",
                    number, big.x, big.y, big.z, 2.0 * L, number, small.x, small.y, small.z,
                    0.3 * L);
      out += buf;
    }
    return out;
  }

  // Runs augment with the objects plus `directives`; the eye file's target column by AMC
  // frame number (index 0 unused).
  std::vector<std::string> targets(const std::string& directives) {
    const std::string env = path("scene.environment");
    EXPECT_TRUE(write_file_atomic(env, objects_ + directives));
    const int rc = run("--asf " + asf_ + " --amc " + amc_ + " --env " + env + " --model " +
                       GetParam() + " --out-eyes " + path("eyes.csv"));
    EXPECT_EQ(rc, 0) << err_;
    const test::EyeTable t = test::read_eye_table(path("eyes.csv"));
    std::vector<std::string> by_number(static_cast<std::size_t>(motion_.frame_count()) + 1);
    const auto frames = t.numbers("frame");
    const auto names = t.text("target");
    for (std::size_t i = 0; i < frames.size(); ++i)
      by_number.at(static_cast<std::size_t>(frames[i])) = names[i];
    return by_number;
  }

  static int count(const std::vector<std::string>& t, const std::string& name, int first,
                   int last) {
    int n = 0;
    for (int f = first; f <= last; ++f) n += t.at(f) == name;
    return n;
  }

  std::string asf_, amc_, objects_;
  Skeleton skeleton_;
  Motion motion_;
  HeadFrame head_;
};

INSTANTIATE_TEST_SUITE_P(Models, DirectivesCli, ::testing::Values("thesis", "natural"));

TEST_P(DirectivesCli, WithoutDirectivesTheBigObjectWins) {
  const auto t = targets("");
  ASSERT_EQ(motion_.frame_count(), 517);
  EXPECT_GE(count(t, "big", 1, 517), 500);
  EXPECT_EQ(count(t, "small", 1, 517), 0);
}

TEST_P(DirectivesCli, ALookNamesItsTargetOnEveryFrameOfItsRange) {
  const auto t = targets("look 150 300 small\n");
  EXPECT_EQ(count(t, "small", 150, 300), 151);
  EXPECT_EQ(count(t, "small", 1, 149) + count(t, "small", 301, 517), 0);
  // Before and after, the model's own choice.
  EXPECT_GE(count(t, "big", 20, 149), 125);
  EXPECT_GE(count(t, "big", 301, 517), 200);
}

TEST_P(DirectivesCli, TheLaterOfOverlappingLooksWins) {
  const auto t = targets("look 100 300 small\nlook 200 250 big\n");
  EXPECT_EQ(count(t, "small", 100, 199), 100);
  EXPECT_EQ(count(t, "big", 200, 250), 51);
  EXPECT_EQ(count(t, "small", 251, 300), 50);
}

TEST_P(DirectivesCli, AnIgnoredObjectIsNeverChosenInItsRange) {
  const auto t = targets("ignore 100 400 big\n");
  EXPECT_EQ(count(t, "big", 100, 400), 0);
  EXPECT_GE(count(t, "small", 100, 400), 280);  // the other one is left
  EXPECT_GE(count(t, "big", 401, 517), 100);    // and afterwards it is chosen again
}

TEST_P(DirectivesCli, PriorityZeroRemovesAnObjectAndALargeOneMakesItWin) {
  const auto removed = targets("priority big 0\n");
  EXPECT_EQ(count(removed, "big", 1, 517), 0);
  EXPECT_GE(count(removed, "small", 1, 517), 500);
  const auto raised = targets("priority small 10\n");
  EXPECT_GE(count(raised, "small", 1, 517), 500);
  // A factor near 1 changes nothing: the terms of eq. 2.1 decide as before.
  const auto same = targets("priority small 1.01\n");
  EXPECT_EQ(count(same, "small", 1, 517), 0);
}

class DirectiveFilesCli : public test::CliFixture {};

TEST_F(DirectiveFilesCli, HelpShowsTheDirectiveLines) {
  ASSERT_EQ(run("--help"), 0);
  for (const char* line :
       {"'look <first> <last>", "'ignore <first> <last> <name>'", "'priority <name> <factor>'"})
    EXPECT_NE(out_.find(line), std::string::npos) << line << "\n" << out_;
}

TEST_F(DirectiveFilesCli, BadDirectiveLinesExitTwoWithFileLineAndMessage) {
  const std::string asf = test::shared_path("mocap/07-walk.asf");
  const std::string amc = test::shared_path("mocap/07_05-walk.amc");
  struct Bad {
    std::string line, message;
  };
  const std::vector<Bad> cases = {
      {"look 10 20 nobody", ":3: unknown name 'nobody' (expected an object of this file)"},
      {"ignore 30 20 lamp", ":3: first frame 30 is after last frame 20"},
      {"priority lamp -1", ":3: factor must be >= 0, got '-1'"},
      {"priority lamp nan", ":3: expected a finite number for factor, got 'nan'"},
      {"priority lamp", ":3: expected 3 fields 'priority <name> <factor>', got 2"},
      {"look 10 lamp",
       ":3: expected 4 or 5 fields 'look <first> <last> <name> [<character>]', got 3"},
      {"ignore 1 2 lamp x y",
       ":3: expected 4 or 5 fields 'ignore <first> <last> <name> [<character>]', got 6"},
      {"ignore 1 2 lamp x",
       ":3: 'x' after the name: only a .scene's environment names whose gaze a line directs"},
      {"look 1.5 2 lamp", ":3: expected an integer frame number, got '1.5'"},
  };
  for (const Bad& b : cases) {
    const std::string env = path("bad.environment");
    ASSERT_TRUE(write_file_atomic(env, "1 lamp 0 60 400 3\n# a comment\n" + b.line + "\n"));
    EXPECT_EQ(
        run("--asf " + asf + " --amc " + amc + " --env " + env + " --out-eyes " + path("eyes.csv")),
        2)
        << b.line;
    EXPECT_NE(err_.find(env + b.message), std::string::npos) << b.line << "\n" << err_;
  }
}

TEST_F(DirectiveFilesCli, ADirectiveMayNameACharacterOfTheScene) {
  const std::string asf = test::shared_path("mocap/07-walk.asf");
  const std::string amc = test::shared_path("mocap/07_05-walk.amc");
  // Two walkers walking the same way, b 25 head lengths ahead of a (along a's forward axis at
  // the first frame, on the ground): a sees b all along.
  const Skeleton s = load_asf(asf).value();
  const Motion m = load_amc(amc, s).value();
  const HeadFrame h = build_head_frame(s, GazeParams{}).value();
  Pose pose;
  pose.resize(s.bone_count());
  compute_chain_pose(s, h.chain, m.frame(0), m.angle_scale(), pose);
  glm::dvec3 fwd = pose.rotation[h.bone] * h.forward;
  fwd.y = 0.0;
  const glm::dvec3 at = 25.0 * h.length * glm::normalize(fwd);
  ASSERT_TRUE(write_file_atomic(
      path("pair.scene"), "character a " + asf + " " + amc + " 0 0 0 0\ncharacter b " + asf + " " +
                              amc + " " + std::to_string(at.x) + " 0 " + std::to_string(at.z) +
                              " 0\nenvironment pair.environment\n"));
  ASSERT_TRUE(write_file_atomic(path("pair.environment"), "ignore 1 517 b\n"));
  ASSERT_EQ(run("--scene " + path("pair.scene") + " --out-dir " + path("out")), 0) << err_;
  auto never = test::read_eye_table(path("out/a-eyes.csv")).text("target");
  for (const std::string& t : never) EXPECT_NE(t, "b");
  ASSERT_TRUE(write_file_atomic(path("pair.environment"), "look 100 200 b\n"));
  ASSERT_EQ(run("--scene " + path("pair.scene") + " --out-dir " + path("out")), 0) << err_;
  const auto looked = test::read_eye_table(path("out/a-eyes.csv")).text("target");
  int on_b = 0;
  for (int i = 99; i < 200; ++i) on_b += looked[i] == "b";
  EXPECT_EQ(on_b, 101);
  // An unknown name in a scene lists what it may be.
  ASSERT_TRUE(write_file_atomic(path("pair.environment"), "look 100 200 c\n"));
  EXPECT_EQ(run("--scene " + path("pair.scene") + " --out-dir " + path("out")), 2);
  EXPECT_NE(err_.find("pair.environment:1: unknown name 'c' (expected an object of this file or a "
                      "character)"),
            std::string::npos)
      << err_;
}

}  // namespace
}  // namespace glance
