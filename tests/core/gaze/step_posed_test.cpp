// GazeSolver::step_posed (the captured head chain posed eight frames at a time, as a whole-clip
// run does) gives every model's step() result to the bit: the rewritten channels and the gaze
// of every frame, on real clips with moving objects.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/gaze/solver_factory.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_track.h"
#include "core/kinematics/batch_pose.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Six objects circling the character at different radii, heights and speeds (so that both
// models shift, turn the torso and lose targets behind).
EnvironmentTrack circling(const Motion& m) {
  Environment env;
  for (int o = 0; o < 6; ++o) {
    EnvironmentObject obj;
    obj.name = "o";
    obj.name += std::to_string(o);
    for (int f = 0; f < m.frame_count(); f += 10) {
      const double a = 0.015 * (1 + o) * f + o;
      obj.keys.push_back({m.frame_numbers[f],
                          {(20 + 5 * o) * std::sin(a), 12.0 + 3 * o, (20 + 5 * o) * std::cos(a)},
                          0.5 + 0.4 * o});
    }
    env.objects.push_back(obj);
  }
  return sample_environment(env, m.frame_numbers, 120.0);
}

void expect_posed_equals_step(const std::string& asf, const std::string& amc, GazeModel model) {
  const Skeleton s = load_asf(test::shared_path("mocap/" + asf)).value();
  const Motion m = load_amc(test::shared_path("mocap/" + amc), s).value();
  const EnvironmentTrack objects = circling(m);
  GazeParams params;
  params.model = model;
  const HeadFrame head = build_head_frame(s, params).value();
  auto plain = make_gaze_solver(s, head, params, m.angle_scale());
  auto posed = make_gaze_solver(s, head, params, m.angle_scale());
  ASSERT_TRUE(plain && posed);
  (*plain)->reset();
  (*posed)->reset();
  ChainBatchPoser captured(s, head.chain);
  ASSERT_TRUE(captured.valid());
  const int cc = m.channel_count;
  std::vector<double> a(cc), b(cc);
  int turned = 0;
  for (int f = 0; f < m.frame_count(); ++f) {
    std::memcpy(a.data(), m.frame(f), sizeof(double) * cc);
    std::memcpy(b.data(), m.frame(f), sizeof(double) * cc);
    GazeFrame ga, gb;
    (*plain)->step(a.data(), objects.frame(f), ga);
    (*posed)->step_posed(b.data(), captured.pose_of(m, f), objects.frame(f), gb);
    ASSERT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * cc), 0) << amc << " frame " << f;
    ASSERT_EQ(ga.state, gb.state) << f;
    ASSERT_EQ(ga.target, gb.target) << f;
    ASSERT_TRUE(same_bits(ga.fix, gb.fix)) << f;
    ASSERT_TRUE(same_bits(ga.head_yaw, gb.head_yaw) && same_bits(ga.head_pitch, gb.head_pitch));
    for (int e = 0; e < 2; ++e) {
      ASSERT_TRUE(same_bits(ga.eye_yaw[e], gb.eye_yaw[e])) << f;
      ASSERT_TRUE(same_bits(ga.eye_pitch[e], gb.eye_pitch[e])) << f;
      ASSERT_TRUE(same_bits(ga.eye_centre[e], gb.eye_centre[e])) << f;
      ASSERT_TRUE(same_bits(ga.eye_dir[e], gb.eye_dir[e])) << f;
      ASSERT_TRUE(same_bits(ga.lid[e], gb.lid[e])) << f;
    }
    ASSERT_TRUE(same_bits(ga.blink, gb.blink) && same_bits(ga.eye_range_scale, gb.eye_range_scale));
    turned += std::memcmp(a.data(), m.frame(f), sizeof(double) * cc) != 0;
  }
  // The models did turn the head on many frames (the comparison covers turned channels).
  EXPECT_GT(turned, m.frame_count() / 4) << amc;
}

TEST(StepPosed, ThesisHasTheBitsOfStep) {
  expect_posed_equals_step("135-martialArts.asf", "135_06-martialArts.amc", GazeModel::thesis);
  expect_posed_equals_step("nonCMU-tabs.asf", "nonCMU-tabs.amc", GazeModel::thesis);
}

TEST(StepPosed, NaturalHasTheBitsOfStep) {
  expect_posed_equals_step("135-martialArts.asf", "135_06-martialArts.amc", GazeModel::natural);
  expect_posed_equals_step("131-dance.asf", "131_04-dance.amc", GazeModel::natural);
  expect_posed_equals_step("nonCMU-tabs.asf", "nonCMU-tabs.amc", GazeModel::natural);
}

}  // namespace
}  // namespace glance
