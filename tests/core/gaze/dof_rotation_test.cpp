// Writing a rotation back into a bone's dofs: exact for every Euler order, nearest solution,
// angle units, and best effort for bones with fewer dofs.

#include <gtest/gtest.h>

#include <random>

#include "core/gaze/dof_rotation.h"
#include "tests/core/gaze/gaze_test_support.h"

namespace glance {
namespace {

TEST(DofRotation, AxisRotationIsRightHanded) {
  const glm::dmat3 rz = rotation_about_axis(2, M_PI / 2);
  const glm::dvec3 y = rz * glm::dvec3(1, 0, 0);
  EXPECT_NEAR(y.x, 0.0, 1e-15);
  EXPECT_NEAR(y.y, 1.0, 1e-15);
  for (int a = 0; a < 3; ++a) {
    glm::dvec3 axis(0.0);
    axis[a] = 1.0;
    EXPECT_LT(test::rotation_distance(rotation_about_axis(a, 0.7), test::axis_angle(axis, 0.7)),
              1e-14);
  }
}

TEST(DofRotation, EveryEulerOrderRoundTripsThroughForwardKinematics) {
  const char* orders[] = {"rx ry rz", "rx rz ry", "ry rx rz", "ry rz rx", "rz rx ry", "rz ry rx"};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-80.0, 80.0);
  for (const char* order : orders) {
    Skeleton s = test::make_skeleton(test::test_asf("15 -30 45 XYZ", order));
    const int head = s.find("head");
    std::vector<double> ch(s.channel_count(), 0.0);
    for (int trial = 0; trial < 50; ++trial) {
      for (double& v : ch) v = angle(rng);
      const glm::dmat3 m = bone_motion_rotation(s, head, ch.data(), test::kDeg);
      // Perturb the stored values, then write m back: the originals must come back.
      std::vector<double> out = ch;
      const BoneChannels& bc = s.channels(head);
      for (int i = 0; i < 3; ++i) out[bc.rot_channel[i]] += 3.0 * (i + 1);
      ASSERT_TRUE(write_bone_rotation(s, head, m, test::kDeg, out.data()));
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(out[bc.rot_channel[i]], ch[bc.rot_channel[i]], 1e-9) << order;
      for (int c = 0; c < s.channel_count(); ++c) {
        if (s.channel_bone(c) != head) {
          EXPECT_EQ(out[c], ch[c]);
        }
      }
    }
  }
}

TEST(DofRotation, KeepsTheSolutionNearestTheOldValuesAndUnwraps) {
  Skeleton s = test::make_skeleton(test::test_asf());
  const int head = s.find("head");
  const BoneChannels& bc = s.channels(head);
  std::vector<double> ch(s.channel_count(), 0.0);
  // (170, 10, -175) and its twin (-10, 170, 5) give the same matrix; old values near the first.
  ch[bc.rot_channel[0]] = 170.0;
  ch[bc.rot_channel[1]] = 10.0;
  ch[bc.rot_channel[2]] = -175.0;
  const glm::dmat3 m = bone_motion_rotation(s, head, ch.data(), test::kDeg);
  std::vector<double> out = ch;
  out[bc.rot_channel[0]] = 179.0;
  out[bc.rot_channel[2]] = 179.0;  // -175 is 6 degrees away across the wrap: 185 comes back
  ASSERT_TRUE(write_bone_rotation(s, head, m, test::kDeg, out.data()));
  EXPECT_NEAR(out[bc.rot_channel[0]], 170.0, 1e-9);
  EXPECT_NEAR(out[bc.rot_channel[1]], 10.0, 1e-9);
  EXPECT_NEAR(out[bc.rot_channel[2]], 185.0, 1e-9);
}

TEST(DofRotation, RadiansAreWrittenInRadians) {
  Skeleton s = test::make_skeleton(test::test_asf("0 0 0 XYZ", "rz rx ry", "head", "rad"));
  const int head = s.find("head");
  std::vector<double> ch(s.channel_count(), 0.0);
  const glm::dmat3 m = rotation_about_axis(1, 0.3) * rotation_about_axis(0, -0.2) *
                       rotation_about_axis(2, 0.1);  // rz applied first, then rx, then ry
  ASSERT_TRUE(write_bone_rotation(s, head, m, 1.0, ch.data()));
  const BoneChannels& bc = s.channels(head);
  EXPECT_NEAR(ch[bc.rot_channel[0]], 0.1, 1e-12);
  EXPECT_NEAR(ch[bc.rot_channel[1]], -0.2, 1e-12);
  EXPECT_NEAR(ch[bc.rot_channel[2]], 0.3, 1e-12);
}

TEST(DofRotation, TwoDofBoneIsFittedAndReportsWhatItCannotReach) {
  Skeleton s = test::make_skeleton(test::test_asf("0 0 0 XYZ", "ry rx"));
  const int head = s.find("head");
  const BoneChannels& bc = s.channels(head);
  ASSERT_EQ(bc.rot_count, 2);
  std::vector<double> ch(s.channel_count(), 0.0);
  // Representable: ry 25 then rx -40.
  const glm::dmat3 m =
      rotation_about_axis(0, -40 * test::kDeg) * rotation_about_axis(1, 25 * test::kDeg);
  EXPECT_TRUE(write_bone_rotation(s, head, m, test::kDeg, ch.data()));
  EXPECT_NEAR(ch[bc.rot_channel[0]], 25.0, 1e-6);
  EXPECT_NEAR(ch[bc.rot_channel[1]], -40.0, 1e-6);
  // A pure roll about z cannot be taken by ry, rx: false, and the fit stays finite.
  std::fill(ch.begin(), ch.end(), 0.0);
  EXPECT_FALSE(write_bone_rotation(s, head, rotation_about_axis(2, 0.5), test::kDeg, ch.data()));
  EXPECT_TRUE(std::isfinite(ch[bc.rot_channel[0]]) && std::isfinite(ch[bc.rot_channel[1]]));
}

TEST(DofRotation, GimbalLockFallsBackToTheFit) {
  Skeleton s = test::make_skeleton(test::test_asf());
  const int head = s.find("head");
  std::vector<double> ch(s.channel_count(), 0.0);
  const BoneChannels& bc = s.channels(head);
  ch[bc.rot_channel[0]] = 20.0;
  ch[bc.rot_channel[1]] = 90.0;  // middle angle at 90: x and z rotations share an axis
  ch[bc.rot_channel[2]] = 10.0;
  const glm::dmat3 m = bone_motion_rotation(s, head, ch.data(), test::kDeg);
  std::vector<double> out(s.channel_count(), 0.0);
  write_bone_rotation(s, head, m, test::kDeg, out.data());
  EXPECT_LT(test::rotation_distance(bone_motion_rotation(s, head, out.data(), test::kDeg), m),
            1e-5);
}

}  // namespace
}  // namespace glance
