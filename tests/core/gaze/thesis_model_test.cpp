// The thesis model on hand-built skeletons: the head's change is exactly yaw k*thetaH then
// pitch k*thetaV, k = 1 aims the forward axis at the target, the eyes pass through the
// fixation point or sit at their limit, idle frames leave the head alone.

#include <gtest/gtest.h>

#include <vector>

#include "core/gaze/thesis_model.h"
#include "tests/core/gaze/gaze_test_support.h"

namespace glance {
namespace {

using test::kDeg;

// One object; the view EnvironmentFrame points into this struct.
struct OneObject {
  glm::dvec3 position{0.0}, velocity{0.0};
  double radius = 1.0;
  std::uint8_t present = 1;
  EnvironmentFrame view() const { return {1, &position, &radius, &velocity, &present}; }
};

struct Rig {
  Skeleton skeleton;
  HeadFrame head;
  std::vector<double> channels;  // one frame: a non-trivial posture
  double scale = kDeg;
};

Rig make_rig(const std::string& asf, double scale = kDeg) {
  Rig r{test::make_skeleton(asf), {}, {}, scale};
  auto h = build_head_frame(r.skeleton, GazeParams{});
  EXPECT_TRUE(h) << h.error().str();
  r.head = *h;
  const Skeleton& s = r.skeleton;
  r.channels.assign(s.channel_count(), 0.0);
  const double root[] = {1.0, 2.0, 3.0, 5.0, -10.0, 15.0};
  for (int i = 0; i < 6; ++i) r.channels[i] = root[i];
  auto set = [&](const char* bone, double a, double b, double c) {
    const BoneChannels& bc = s.channels(s.find(bone));
    const double v[] = {a, b, c};
    for (int i = 0; i < bc.rot_count; ++i) r.channels[bc.rot_channel[i]] = v[i] * kDeg / scale;
  };
  set("spine", 10, 5, -5);
  set("neck", -5, 15, 10);
  set(s.name(r.head.bone).c_str(), 7, -12, 4);
  return r;
}

// Where the test places targets: world points relative to the captured head.
std::vector<glm::dvec3> targets_around(const Rig& r) {
  const test::BonePose p = test::bone_pose(r.skeleton, r.head.bone, r.channels.data(), r.scale);
  const glm::dvec3 mid = p.start + p.rotation * r.head.eye_mid_offset;
  std::vector<glm::dvec3> out;
  const double az[] = {0, 35, -60, 90, -95, 10};
  const double el[] = {0, 20, -25, 5, 40, -55};
  const double dist[] = {12, 6, 30, 9, 15, 4};
  for (int i = 0; i < 6; ++i) {
    const double a = az[i] * kDeg, e = el[i] * kDeg;
    const glm::dvec3 local =
        dist[i] * (std::cos(e) * std::sin(a) * r.head.left + std::sin(e) * r.head.up +
                   std::cos(e) * std::cos(a) * r.head.forward);
    out.push_back(mid + p.rotation * local);
  }
  return out;
}

void expect_head_change_is_yaw_then_pitch(const std::string& asf, double scale) {
  Rig r = make_rig(asf, scale);
  const HeadFrame& h = r.head;
  const test::BonePose before = test::bone_pose(r.skeleton, h.bone, r.channels.data(), r.scale);
  for (const glm::dvec3& target : targets_around(r)) {
    OneObject obj;
    obj.position = target;
    // k = 1: the forward axis through the turned eye midpoint hits the target.
    GazeParams p1;
    p1.k = 1.0;
    ThesisSolver full(r.skeleton, h, p1, r.scale);
    std::vector<double> c1 = r.channels;
    GazeFrame g1;
    full.step(c1.data(), obj.view(), g1);
    ASSERT_EQ(g1.state, GazeState::fixated);
    const test::BonePose after1 = test::bone_pose(r.skeleton, h.bone, c1.data(), r.scale);
    const glm::dvec3 mid1 = after1.start + after1.rotation * h.eye_mid_offset;
    EXPECT_LT(test::angle_between(after1.rotation * h.forward, target - mid1), 1e-4 * kDeg);
    // thetaH, thetaV read back from the k = 1 turn, independently of the model's code.
    const glm::dmat3 d1 = glm::transpose(before.rotation) * after1.rotation;
    const glm::dvec3 f1 = d1 * h.forward;
    const double theta_h = std::atan2(glm::dot(f1, h.left), glm::dot(f1, h.forward));
    const double theta_v = std::asin(glm::dot(f1, h.up));
    EXPECT_NEAR(g1.head_yaw, theta_h, 1e-9);
    EXPECT_NEAR(g1.head_pitch, theta_v, 1e-9);

    for (double k : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      GazeParams p;
      p.k = k;
      ThesisSolver solver(r.skeleton, h, p, r.scale);
      std::vector<double> c = r.channels;
      GazeFrame g;
      solver.step(c.data(), obj.view(), g);
      const test::BonePose after = test::bone_pose(r.skeleton, h.bone, c.data(), r.scale);
      const glm::dmat3 delta = glm::transpose(before.rotation) * after.rotation;
      const glm::dmat3 expected =
          test::axis_angle(h.up, k * theta_h) * test::axis_angle(h.left, -k * theta_v);
      EXPECT_LT(test::rotation_distance(delta, expected), 0.01 * kDeg) << "k " << k;
      EXPECT_NEAR(g.head_yaw, k * theta_h, 1e-12);
      EXPECT_NEAR(g.head_pitch, k * theta_v, 1e-12);
      // No roll: the turned left axis stays in the captured head's horizontal plane.
      EXPECT_NEAR(glm::dot(delta * h.left, h.up), 0.0, 1e-9);
      // The pivot (the head bone's start) does not move.
      EXPECT_NEAR(glm::length(after.start - before.start), 0.0, 1e-9);
      if (k == 0.0) {
        EXPECT_EQ(c, r.channels);
      }  // bit for bit
    }
  }
}

TEST(ThesisModel, HeadChangeIsYawThenPitchTimesK) {
  expect_head_change_is_yaw_then_pitch(test::test_asf(), kDeg);
}

TEST(ThesisModel, HeadChangeHoldsForAnyAxisFrameAndDofOrder) {
  expect_head_change_is_yaw_then_pitch(test::test_asf("20 -10 35 XYZ", "rz rx ry"), kDeg);
  expect_head_change_is_yaw_then_pitch(test::test_asf("-40 25 70 ZXY", "ry rz rx"), kDeg);
}

TEST(ThesisModel, HeadChangeInRadians) {
  expect_head_change_is_yaw_then_pitch(test::test_asf("0 0 0 XYZ", "rx ry rz", "head", "rad"), 1.0);
}

TEST(ThesisModel, EyesPassThroughTheFixationPointOrSitAtTheirLimit) {
  Rig r = make_rig(test::test_asf("20 -10 35 XYZ", "rz rx ry"));
  const HeadFrame& h = r.head;
  int clamped = 0, free = 0;
  for (double k : {0.0, 0.3, 1.0}) {
    GazeParams p;
    p.k = k;
    p.eye_limit = 30.0;
    ThesisSolver solver(r.skeleton, h, p, r.scale);
    for (const glm::dvec3& target : targets_around(r)) {
      OneObject obj;
      obj.position = target;
      std::vector<double> c = r.channels;
      GazeFrame g;
      solver.step(c.data(), obj.view(), g);
      ASSERT_EQ(g.state, GazeState::fixated);
      EXPECT_EQ(g.fix, target);
      const test::BonePose after = test::bone_pose(r.skeleton, h.bone, c.data(), r.scale);
      for (int e = 0; e < 2; ++e) {
        // Rigidly attached: the centre is the fixed offset in the turned head.
        const glm::dvec3 centre = after.start + after.rotation * h.eye_offset[e];
        EXPECT_LT(glm::length(g.eye_centre[e] - centre), 1e-9);
        EXPECT_NEAR(glm::length(g.eye_dir[e]), 1.0, 1e-12);
        const glm::dvec3 local = glm::transpose(after.rotation) * g.eye_dir[e];
        const double yaw = std::atan2(glm::dot(local, h.left), glm::dot(local, h.forward));
        const double pitch = std::asin(glm::dot(local, h.up));
        EXPECT_NEAR(yaw, g.eye_yaw[e], 1e-9);
        EXPECT_NEAR(pitch, g.eye_pitch[e], 1e-9);
        const double limit = 30.0 * kDeg;
        const bool at_limit = std::abs(g.eye_yaw[e]) == limit || std::abs(g.eye_pitch[e]) == limit;
        if (at_limit) {
          ++clamped;
          EXPECT_LE(std::abs(g.eye_yaw[e]), limit);
          EXPECT_LE(std::abs(g.eye_pitch[e]), limit);
          // Clamped because the target really lies beyond the limit.
          const glm::dvec3 want = glm::transpose(after.rotation) * (target - centre);
          const double wy = std::atan2(glm::dot(want, h.left), glm::dot(want, h.forward));
          const double wp = std::atan2(
              glm::dot(want, h.up), std::hypot(glm::dot(want, h.left), glm::dot(want, h.forward)));
          EXPECT_TRUE(std::abs(wy) > limit || std::abs(wp) > limit);
          if (std::abs(wy) > limit) {
            EXPECT_EQ(std::abs(g.eye_yaw[e]), limit);
          }
          if (std::abs(wp) > limit) {
            EXPECT_EQ(std::abs(g.eye_pitch[e]), limit);
          }
        } else {
          ++free;
          EXPECT_LT(test::angle_between(g.eye_dir[e], target - centre), 0.1 * kDeg);
          EXPECT_LT(test::angle_between(g.eye_dir[e], target - centre), 1e-9);
        }
      }
    }
  }
  EXPECT_GT(clamped, 4);  // both regimes are exercised
  EXPECT_GT(free, 10);
}

TEST(ThesisModel, IdleLeavesTheHeadUntouchedAndLooksStraightAhead) {
  Rig r = make_rig(test::test_asf());
  const HeadFrame& h = r.head;
  const test::BonePose before = test::bone_pose(r.skeleton, h.bone, r.channels.data(), r.scale);
  const glm::dvec3 mid = before.start + before.rotation * h.eye_mid_offset;
  ThesisSolver solver(r.skeleton, h, GazeParams{}, r.scale);
  OneObject behind;  // straight behind the head: never chosen, however big
  behind.position = mid - 10.0 * (before.rotation * h.forward);
  behind.radius = 100.0;
  OneObject absent;
  absent.position = mid + 10.0 * (before.rotation * h.forward);
  absent.present = 0;
  for (const OneObject* o : {&behind, &absent}) {
    std::vector<double> c = r.channels;
    GazeFrame g;
    g.head_yaw = 1.0;  // stale values must be overwritten
    solver.step(c.data(), o->view(), g);
    EXPECT_EQ(g.state, GazeState::idle);
    EXPECT_EQ(g.target, -1);
    EXPECT_EQ(c, r.channels);
    EXPECT_EQ(g.head_yaw, 0.0);
    EXPECT_EQ(g.head_pitch, 0.0);
    const glm::dvec3 fwd = before.rotation * h.forward;
    EXPECT_LT(glm::length(g.fix - (mid + 30.0 * h.length * fwd)), 1e-12);
    for (int e = 0; e < 2; ++e) {
      EXPECT_EQ(g.eye_yaw[e], 0.0);
      EXPECT_EQ(g.eye_pitch[e], 0.0);
      EXPECT_LT(glm::length(g.eye_dir[e] - fwd), 1e-15);
      EXPECT_LT(glm::length(g.eye_centre[e] - (before.start + before.rotation * h.eye_offset[e])),
                1e-12);
    }
  }
}

TEST(ThesisModel, ObjectCirclingTheHeadEntersAndLeavesTheView) {
  Rig r = make_rig(test::test_asf());
  const HeadFrame& h = r.head;
  const test::BonePose p = test::bone_pose(r.skeleton, h.bone, r.channels.data(), r.scale);
  const glm::dvec3 mid = p.start + p.rotation * h.eye_mid_offset;
  ThesisSolver solver(r.skeleton, h, GazeParams{}, r.scale);
  int fixated = 0, idle = 0;
  for (int i = 0; i < 360; ++i) {
    const double az = (-179.5 + i) * kDeg;  // azimuth about the head's up, from forward
    OneObject obj;
    obj.position = mid + p.rotation * (8.0 * (std::sin(az) * h.left + std::cos(az) * h.forward));
    std::vector<double> c = r.channels;
    GazeFrame g;
    solver.step(c.data(), obj.view(), g);
    const bool in_view = std::abs(az) <= 100.0 * kDeg;
    EXPECT_EQ(g.state == GazeState::fixated, in_view) << "azimuth " << az / kDeg;
    (in_view ? fixated : idle)++;
    if (in_view) {
      EXPECT_NEAR(g.head_yaw, 0.5 * az, 6.0 * kDeg);
    }  // near k * azimuth
  }
  EXPECT_EQ(fixated, 200);
  EXPECT_EQ(idle, 160);
}

TEST(ThesisModel, TwoDofHeadIsBestEffortAndEyesStillFindTheTarget) {
  Rig r = make_rig(test::test_asf("0 0 0 XYZ", "ry rx"));
  const HeadFrame& h = r.head;
  GazeParams p;
  p.k = 0.5;
  p.eye_limit = 90.0;
  ThesisSolver solver(r.skeleton, h, p, r.scale);
  for (const glm::dvec3& target : targets_around(r)) {
    OneObject obj;
    obj.position = target;
    std::vector<double> c = r.channels;
    GazeFrame g;
    solver.step(c.data(), obj.view(), g);
    ASSERT_EQ(g.state, GazeState::fixated);
    const test::BonePose after = test::bone_pose(r.skeleton, h.bone, c.data(), r.scale);
    for (int e = 0; e < 2; ++e) {
      const glm::dvec3 centre = after.start + after.rotation * h.eye_offset[e];
      EXPECT_LT(glm::length(g.eye_centre[e] - centre), 1e-9);
      EXPECT_LT(test::angle_between(g.eye_dir[e], target - centre), 0.1 * kDeg);
    }
  }
}

TEST(ThesisModel, HeadAnglesReduceToTheDirectionWhenTheEyesSitAtTheJoint) {
  HeadFrame h;
  h.length = 1.0;  // eye midpoint at the pivot
  double th = 0, tv = 0;
  thesis_head_angles(h, {3.0, 4.0, 3.0}, th, tv);  // left 3, up 4, forward 3
  EXPECT_NEAR(th, std::atan2(3.0, 3.0), 1e-15);
  EXPECT_NEAR(tv, std::atan2(4.0, std::sqrt(18.0)), 1e-15);
}

}  // namespace
}  // namespace glance
