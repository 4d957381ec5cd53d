// augment_motion on real clips (../shared/mocap) with environments built here: only head lines
// change, idle frames keep the head, fixated frames turn it by exactly yaw k*thetaH then pitch
// k*thetaV, k = 1 aims at the target, and the eyes find it from the turned head.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/evaluate/augment.h"
#include "core/gaze/head_frame.h"
#include "core/io/amc_reader.h"
#include "core/io/amc_writer.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_reader.h"
#include "core/io/environment_track.h"
#include "core/io/file_io.h"
#include "tests/core/evaluate/augment_test_support.h"
#include "tests/core/gaze/gaze_test_support.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

using test::kDeg;

struct ClipCase {
  const char* asf;
  const char* amc;
};
void PrintTo(const ClipCase& c, std::ostream* os) { *os << c.amc << " on " << c.asf; }

class AugmentClip : public ::testing::TestWithParam<ClipCase> {};

TEST_P(AugmentClip, OnlyHeadLinesChangeAndTheModelHoldsOnEveryFrame) {
  const ClipCase& cc = GetParam();
  auto skeleton = load_asf(test::shared_path(std::string("mocap/") + cc.asf));
  ASSERT_TRUE(skeleton) << skeleton.error().str();
  auto source = read_file(test::shared_path(std::string("mocap/") + cc.amc));
  ASSERT_TRUE(source);
  auto original = parse_amc(*source, *skeleton, cc.amc);
  ASSERT_TRUE(original) << original.error().str();
  const Skeleton& s = *skeleton;
  auto head = build_head_frame(s, GazeParams{});
  ASSERT_TRUE(head);
  const HeadFrame& h = *head;

  auto env = parse_environment(test::orbit_environment(s, *original, h), "orbit.environment");
  ASSERT_TRUE(env) << env.error().str();
  const EnvironmentTrack objects = sample_environment(*env, original->frame_numbers, 120.0);

  GazeParams p_half, p_full;
  p_half.k = 0.5;
  p_full.k = 1.0;
  Motion half = *original, full = *original;
  auto track_half = augment_motion(s, objects, p_half, half);
  ASSERT_TRUE(track_half) << track_half.error().str();
  auto track_full = augment_motion(s, objects, p_full, full);
  ASSERT_TRUE(track_full);

  // Written and read back: what a user gets from the files.
  const std::string written = format_amc(half, s);
  auto reread = parse_amc(written, s, "out.amc");
  ASSERT_TRUE(reread) << reread.error().str();
  auto reread_full = parse_amc(format_amc(full, s), s, "out_full.amc");
  ASSERT_TRUE(reread_full);

  // Line by line: only lines of the head bone differ.
  const std::vector<std::string> a = test::split_lines(*source), b = test::split_lines(written);
  ASSERT_EQ(a.size(), b.size());
  int changed = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i] == b[i]) continue;
    ++changed;
    EXPECT_TRUE(test::is_bone_line(a[i], s.name(h.bone))) << "line " << i + 1 << ": " << a[i];
  }

  const double scale = original->angle_scale();
  const int hb = h.bone;
  int fixated = 0, idle = 0, clamped = 0;
  for (int f = 0; f < original->frame_count(); ++f) {
    const GazeFrame g = track_half->get(f), g1 = track_full->get(f);
    const test::BonePose before = test::bone_pose(s, hb, original->frame(f), scale);
    const test::BonePose after = test::bone_pose(s, hb, reread->frame(f), scale);
    ASSERT_EQ(g.state, g1.state);  // attention reads the captured pose: k cannot change it
    ASSERT_EQ(g.target, g1.target);
    if (g.state == GazeState::idle) {
      ++idle;
      const BoneChannels& bc = s.channels(hb);
      for (int c = 0; c < bc.count; ++c)
        ASSERT_EQ(reread->frame(f)[bc.first + c], original->frame(f)[bc.first + c]) << f;
      continue;
    }
    ++fixated;
    const glm::dvec3 target = objects.frame(f).position[g.target];
    EXPECT_EQ(g.fix, target);
    // Head: captured^-1 * modified is yaw then pitch, and half of the k = 1 turn.
    const glm::dmat3 delta = glm::transpose(before.rotation) * after.rotation;
    const glm::dmat3 expected =
        test::axis_angle(h.up, g.head_yaw) * test::axis_angle(h.left, -g.head_pitch);
    EXPECT_LT(test::rotation_distance(delta, expected), 0.01 * kDeg) << "frame " << f;
    EXPECT_NEAR(g.head_yaw, 0.5 * g1.head_yaw, 1e-12);
    EXPECT_NEAR(g.head_pitch, 0.5 * g1.head_pitch, 1e-12);
    const test::BonePose after1 = test::bone_pose(s, hb, reread_full->frame(f), scale);
    const glm::dvec3 mid1 = after1.start + after1.rotation * h.eye_mid_offset;
    EXPECT_LT(test::angle_between(after1.rotation * h.forward, target - mid1), 0.01 * kDeg)
        << "frame " << f;
    // Eyes: rigid in the turned head, through the target unless clamped.
    for (int e = 0; e < 2; ++e) {
      const glm::dvec3 centre = after.start + after.rotation * h.eye_offset[e];
      EXPECT_LT(glm::length(g.eye_centre[e] - centre), 1e-6 * h.length) << "frame " << f;
      const double limit = 45.0 * kDeg;
      if (std::abs(g.eye_yaw[e]) == limit || std::abs(g.eye_pitch[e]) == limit) {
        ++clamped;
        continue;
      }
      EXPECT_LT(test::angle_between(g.eye_dir[e], target - centre), 0.1 * kDeg) << "frame " << f;
    }
  }
  // The scene exercises both states and the clamp; every fixated frame changed its head line.
  EXPECT_GT(fixated, original->frame_count() / 5);
  EXPECT_GT(idle, original->frame_count() / 10);
  EXPECT_GT(clamped, 0);
  EXPECT_EQ(changed, fixated);
}

TEST_P(AugmentClip, NoEnvironmentOrZeroKLeavesTheFileByteIdentical) {
  const ClipCase& cc = GetParam();
  auto skeleton = load_asf(test::shared_path(std::string("mocap/") + cc.asf));
  ASSERT_TRUE(skeleton);
  auto source = read_file(test::shared_path(std::string("mocap/") + cc.amc));
  ASSERT_TRUE(source);
  auto motion = parse_amc(*source, *skeleton, cc.amc);
  ASSERT_TRUE(motion);
  auto none = augment_motion(*skeleton, empty_environment_track(motion->frame_count()),
                             GazeParams{}, *motion);
  ASSERT_TRUE(none) << none.error().str();
  EXPECT_TRUE(format_amc(*motion, *skeleton) == *source);
  for (int f = 0; f < motion->frame_count(); ++f) ASSERT_EQ(none->state[f], GazeState::idle);

  auto head = build_head_frame(*skeleton, GazeParams{});
  ASSERT_TRUE(head);
  auto env = parse_environment(test::orbit_environment(*skeleton, *motion, *head), "e");
  ASSERT_TRUE(env);
  GazeParams still;
  still.k = 0.0;
  auto zero = augment_motion(*skeleton, sample_environment(*env, motion->frame_numbers, 120.0),
                             still, *motion);
  ASSERT_TRUE(zero);
  EXPECT_TRUE(format_amc(*motion, *skeleton) == *source);
  int fixated = 0;
  for (int f = 0; f < motion->frame_count(); ++f) fixated += zero->state[f] == GazeState::fixated;
  EXPECT_GT(fixated, 0);  // the eyes moved, the head did not
}

INSTANTIATE_TEST_SUITE_P(SharedClips, AugmentClip,
                         ::testing::Values(ClipCase{"07-walk.asf", "07_05-walk.amc"},
                                           ClipCase{"131-dance.asf", "Dance_LinearEuler_15.amc"},
                                           ClipCase{"nonCMU-tabs.asf", "nonCMU-tabs.amc"},
                                           ClipCase{"12-crlf.asf", "02_01-crlf.amc"}),
                         [](const auto& info) {
                           std::string n = info.param.amc;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Augment, RejectsMismatchedEnvironmentAndBadParameters) {
  auto skeleton = load_asf(test::shared_path("mocap/07-walk.asf"));
  ASSERT_TRUE(skeleton);
  auto motion = load_amc(test::shared_path("mocap/07_05-walk.amc"), *skeleton);
  ASSERT_TRUE(motion);
  auto wrong = augment_motion(*skeleton, empty_environment_track(3), GazeParams{}, *motion);
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().message.find("517"), std::string::npos);
  GazeParams bad;
  bad.k = 1.5;
  auto e = augment_motion(*skeleton, empty_environment_track(motion->frame_count()), bad, *motion);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("--k"), std::string::npos);
}

}  // namespace
}  // namespace glance
