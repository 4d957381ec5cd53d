// An inferred fixation ends where the captured body has carried its target out of the eyes'
// range: after a head shift on the torso, the whole body spins with the head still on it (no
// shift the detector sees), and the fixation's target must stop existing on the last frame both
// eyes could still point at it, not stay to the next shift or the clip's end.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/gaze/head_frame.h"
#include "core/gaze/infer/inferred_gaze.h"
#include "core/gaze/natural/eye_range.h"
#include "core/io/asf_reader.h"
#include "core/kinematics/pose.h"
#include "tests/core/gaze/gaze_test_support.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

using test::kDeg;

// Minimum-jerk progress of a movement from 0 to 1 over u in [0, 1].
double min_jerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
}

// The rotation channel of `bone` about `axis` (0 x, 1 y, 2 z).
int rotation_channel(const Skeleton& s, const std::string& bone, int axis) {
  const BoneChannels& ch = s.channels(s.find(bone));
  for (int r = 0; r < ch.rot_count; ++r)
    if (ch.rot_axis[r] == axis) return ch.rot_channel[r];
  ADD_FAILURE() << bone << " has no rotation about axis " << axis;
  return 0;
}

// The yaw and pitch (radians) of the fixation's target seen from the eye midpoint in the
// captured head's frame at frame i.
void target_in_head(const Skeleton& s, const HeadFrame& h, const Motion& m, const glm::dvec3& p,
                    int i, double& yaw, double& pitch) {
  Pose pose;
  pose.resize(s.bone_count());
  compute_chain_pose(s, h.chain, m.frame(i), m.angle_scale(), pose);
  const glm::dmat3& r = pose.rotation[h.bone];
  const glm::dvec3 d = glm::transpose(r) * (p - (pose.start[h.bone] + r * h.eye_mid_offset));
  const double l = glm::dot(d, h.left), u = glm::dot(d, h.up), f = glm::dot(d, h.forward);
  yaw = std::atan2(l, f);
  pitch = std::atan2(u, std::sqrt(l * l + f * f));
}

bool both_eyes_reach(const EyeRange& range, double yaw, double pitch) {
  for (int e = 0; e < 2; ++e) {
    double y = yaw, p = pitch;
    if (range.clamp(e, 1.0, y, p)) return false;
  }
  return true;
}

TEST(InferredFixationEnd, TheBodyCarryingTheTargetOutOfTheEyesRangeEndsTheFixation) {
  auto skeleton = load_asf(test::shared_path("mocap/07-walk.asf"));
  ASSERT_TRUE(skeleton) << skeleton.error().str();
  const Skeleton& s = *skeleton;
  GazeParams params;
  params.model = GazeModel::natural;
  params.natural.keep_head = 1.0;
  const double fps = params.fps;
  // 1 s still, the head turns 30 deg left on the torso in 0.3 s, 0.5 s still, then the body
  // spins the other way at 120 deg/s for 2 s with the head still on it, then rests.
  const int n = static_cast<int>(5.0 * fps);
  const int head_yaw = rotation_channel(s, "head", 1), root_yaw = rotation_channel(s, "root", 1);
  std::vector<std::vector<double>> frames(n, std::vector<double>(s.channel_count(), 0.0));
  for (int f = 0; f < n; ++f) {
    const double t = f / fps;
    frames[f][head_yaw] = 30.0 * min_jerk((t - 1.0) / 0.3);
    frames[f][root_yaw] = -120.0 * std::clamp(t - 1.8, 0.0, 2.0);
  }
  const Motion m = test::make_motion(s, frames);

  auto g = infer_gaze(s, m, params, EnvironmentTrack{});
  ASSERT_TRUE(g) << g.error().str();
  ASSERT_EQ(g->fixations.size(), 1u) << "one shift: the spin under a still head is none";
  const InferredFixation& f = g->fixations[0];
  EXPECT_NEAR(f.shift.onset / fps, 1.0, 0.1);
  // The target is straight ahead of the head at the shift's end; the spin carries it away. The
  // fixation lasts to the last frame both eyes reach it, which the spin passes well before the
  // clip's end.
  auto head = build_head_frame(s, params);
  ASSERT_TRUE(head) << head.error().str();
  const EyeRange range = EyeRange::from(params.natural);
  double yaw, pitch;
  ASSERT_LT(f.last, n - 1) << "the fixation lasts to the clip's end";
  target_in_head(s, *head, m, f.target.position, f.last, yaw, pitch);
  EXPECT_TRUE(both_eyes_reach(range, yaw, pitch)) << yaw / kDeg;
  target_in_head(s, *head, m, f.target.position, f.last + 1, yaw, pitch);
  EXPECT_FALSE(both_eyes_reach(range, yaw, pitch)) << yaw / kDeg;
  // The spin turns the head right, so the target leaves on the left, the left eye's outward
  // side: once the body has turned omr_out, 0.375 s into the spin.
  EXPECT_NEAR(f.last / fps, 1.8 + params.natural.omr_out / 120.0, 0.05);

  // The environment written for the animator has the target over those frames alone.
  Environment env;
  std::vector<int> numbers(n);
  for (int i = 0; i < n; ++i) numbers[i] = i + 1;
  ASSERT_TRUE(add_inferred_targets(env, *g, numbers, ""));
  ASSERT_EQ(env.objects.size(), 1u);
  ASSERT_EQ(env.objects[0].keys.size(), 2u);
  EXPECT_EQ(env.objects[0].keys[1].frame, f.last + 1);
}

}  // namespace
}  // namespace glance
