// Forward kinematics against poses worked out by hand.

#include <cstring>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/kinematics/batch_pose.h"
#include "core/kinematics/fast_sincos.h"
#include "core/kinematics/pose.h"
#include "core/util/portable_math.h"

namespace glance {
namespace {

constexpr double kTol = 1e-12;

// root -> upper (along +Y, length 2, axis Rz(90)) -> lower (along +X, length 1).
const char* kArm =
    ":version 1.10\n:name arm\n:units\n  mass 1.0\n  length 1.0\n  angle deg\n"
    ":root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n"
    ":bonedata\n"
    "  begin\n    id 1\n    name upper\n    direction 0 1 0\n    length 2\n    axis 0 0 90 XYZ\n"
    "    dof rx\n  end\n"
    "  begin\n    id 2\n    name lower\n    direction 1 0 0\n    length 1\n    axis 0 0 0 XYZ\n"
    "    dof rz ry\n  end\n"
    ":hierarchy\n  begin\n    root upper\n    upper lower\n  end\n";

Skeleton arm() {
  auto d = parse_asf(kArm, "arm.asf");
  EXPECT_TRUE(d) << d.error().str();
  auto s = build_skeleton(*d);
  EXPECT_TRUE(s) << s.error().str();
  return *s;
}

void expect_vec(const glm::dvec3& a, const glm::dvec3& b) {
  EXPECT_NEAR(a.x, b.x, kTol);
  EXPECT_NEAR(a.y, b.y, kTol);
  EXPECT_NEAR(a.z, b.z, kTol);
}

TEST(Pose, NeutralPoseFollowsDirections) {
  Skeleton s = arm();
  Pose p;
  p.resize(s.bone_count());
  std::vector<double> ch(s.channel_count(), 0.0);
  ch[0] = 10;  // root tx
  compute_pose(s, ch.data(), M_PI / 180, p);
  expect_vec(p.end[0], {10, 0, 0});
  expect_vec(p.end[1], {10, 2, 0});
  expect_vec(p.end[2], {11, 2, 0});
}

TEST(Pose, RotationAboutTheBonesOwnAxisFrame) {
  Skeleton s = arm();
  Pose p;
  p.resize(s.bone_count());
  std::vector<double> ch(s.channel_count(), 0.0);
  // upper rx = 90 deg in its axis frame C = Rz(90): the local x axis is world +Y, so the
  // world rotation is 90 deg about +Y: R = C Rx C^-1 = Ry(90). +Y stays, +X goes to -Z.
  ch[6] = 90;
  compute_pose(s, ch.data(), M_PI / 180, p);
  expect_vec(p.end[1], {0, 2, 0});
  expect_vec(p.end[2], {0, 2, -1});
  // lower rz = 90 then ry = 0: R_lower = Ry(90) * Rz(90); Rz(90) takes +X to +Y.
  ch[7] = 90;
  compute_pose(s, ch.data(), M_PI / 180, p);
  expect_vec(p.end[2], {0, 3, 0});
  // Dof order rz ry: M = Ry * Rz (rz applied first). With rz = 90, ry = 90:
  // Rz takes +X to +Y, Ry leaves +Y: lower ends at +Y whatever the parent does about Y.
  ch[6] = 0;
  ch[8] = 90;
  compute_pose(s, ch.data(), M_PI / 180, p);
  expect_vec(p.end[2], {0, 3, 0});
  // rz = 0, ry = 90: +X goes to -Z.
  ch[7] = 0;
  compute_pose(s, ch.data(), M_PI / 180, p);
  expect_vec(p.end[2], {0, 2, -1});
}

TEST(Pose, RootRotationAndRadians) {
  Skeleton s = arm();
  Pose p;
  p.resize(s.bone_count());
  std::vector<double> ch(s.channel_count(), 0.0);
  ch[5] = M_PI / 2;  // root rz, already radians: +Y goes to -X
  compute_pose(s, ch.data(), 1.0, p);
  expect_vec(p.end[1], {-2, 0, 0});
  expect_vec(p.end[2], {-2, 1, 0});
  // World rotation of every bone is the root's here.
  for (int b = 0; b < 3; ++b) expect_vec(p.rotation[b] * glm::dvec3(0, 1, 0), {-1, 0, 0});
}

// Every `step`-th frame of a clip posed whole and as the root-to-head chain: the chain's bones
// agree to rounding, and to the bit (the chain takes its sines and cosines on the spot, two
// angles of a bone in one paired pass, the full pose from one table), so both models' captured
// head is the one the exports and the viewer pose.
void expect_chain_pose_equals_full_pose(const std::string& asf, const std::string& amc, int step) {
  auto s = load_asf(std::string(GLANCE_SHARED_DIR) + "/mocap/" + asf);
  ASSERT_TRUE(s);
  auto m = load_amc(std::string(GLANCE_SHARED_DIR) + "/mocap/" + amc, *s);
  ASSERT_TRUE(m);
  Pose full, chain;
  full.resize(s->bone_count());
  chain.resize(s->bone_count());
  const std::vector<int> to_head = s->chain_to(s->find("head"));
  ASSERT_EQ(to_head.size(), 7u);  // root lowerback upperback thorax lowerneck upperneck head
  int differing = 0;
  for (int f = 0; f < m->frame_count(); f += step) {
    compute_pose(*s, m->frame(f), m->angle_scale(), full);
    compute_chain_pose(*s, to_head, m->frame(f), m->angle_scale(), chain);
    for (int b : to_head) {
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(glm::length(full.rotation[b][c] - chain.rotation[b][c]), 0, 1e-12);
      EXPECT_NEAR(glm::length(full.end[b] - chain.end[b]), 0, 1e-10);
      differing += std::memcmp(&full.rotation[b], &chain.rotation[b], sizeof(glm::dmat3)) != 0 ||
                   std::memcmp(&full.frame[b], &chain.frame[b], sizeof(glm::dmat3)) != 0 ||
                   std::memcmp(&full.end[b], &chain.end[b], sizeof(glm::dvec3)) != 0;
    }
  }
  EXPECT_EQ(differing, 0) << amc;
}

TEST(Pose, ChainPoseEqualsFullPoseOnTheChain) {
  expect_chain_pose_equals_full_pose("131-dance.asf", "131_04-dance.amc", 97);
}

TEST(Pose, ChainPoseHasTheBitsOfTheFullPose) {
  expect_chain_pose_equals_full_pose("135-martialArts.asf", "135_06-martialArts.amc", 1);
}

TEST(FastSincos, TwoAnglesInOnePassHaveTheBitsOfTwoCalls) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-4000.0, 4000.0);
  int differing = 0;
  for (int i = 0; i < 100000; ++i) {
    // Motion angles, and now and then one past the fast range (the portable fallback).
    const double a = i % 1000 == 0 ? 3e5 : u(rng), b = i % 777 == 0 ? -2e6 : u(rng);
    double sa, ca, sb, cb, s0, c0, s1, c1;
    fast_sincos2(a, b, sa, ca, sb, cb);
    fast_sincos(a, s0, c0);
    fast_sincos(b, s1, c1);
    differing += std::memcmp(&sa, &s0, 8) != 0 || std::memcmp(&ca, &c0, 8) != 0 ||
                 std::memcmp(&sb, &s1, 8) != 0 || std::memcmp(&cb, &c1, 8) != 0;
  }
  EXPECT_EQ(differing, 0);
}

TEST(FastSincos, MatchesLibmAcrossMotionAngles) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-4000.0, 4000.0);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    double x = i < 1000 ? (i - 500) * (M_PI / 4) : u(rng);
    double s, c;
    fast_sincos(x, s, c);
    worst = std::max({worst, std::fabs(s - std::sin(x)), std::fabs(c - std::cos(x))});
  }
  EXPECT_LT(worst, 4e-16 * 4000);
  double s[4], c[4];
  double x[4] = {0.0, 90.0, 1e10, -180.0};  // 1e10 degrees: beyond the reduction's range
  fast_sincos_batch(x, M_PI / 180, 4, s, c);
  EXPECT_NEAR(s[1], 1.0, 1e-15);
  EXPECT_NEAR(c[3], -1.0, 1e-15);
  // The portable fallback, which the branch-free core would miss by far this far out.
  EXPECT_EQ(s[2], pmath::sin(1e10 * (M_PI / 180)));
  EXPECT_EQ(c[2], pmath::cos(1e10 * (M_PI / 180)));
}

}  // namespace
}  // namespace glance

namespace glance {
namespace {

void expect_same_poses(const Skeleton& s, const Motion& m) {
  BatchPoser batch(s);
  std::vector<Pose> got(37);
  for (Pose& p : got) p.resize(s.bone_count());
  Pose want;
  want.resize(s.bone_count());
  for (int first = 0; first < m.frame_count(); first += 37) {
    int count = std::min(37, m.frame_count() - first);
    batch.run(m, first, count, got.data());
    for (int i = 0; i < count; ++i) {
      compute_pose(s, m.frame(first + i), m.angle_scale(), want);
      for (int b = 0; b < s.bone_count(); ++b) {
        ASSERT_NEAR(glm::length(got[i].end[b] - want.end[b]), 0.0, 1e-9)
            << "frame " << first + i << " bone " << b;
        ASSERT_NEAR(glm::length(got[i].start[b] - want.start[b]), 0.0, 1e-9);
        for (int c = 0; c < 3; ++c) {
          ASSERT_NEAR(glm::length(got[i].rotation[b][c] - want.rotation[b][c]), 0.0, 1e-12);
          ASSERT_NEAR(glm::length(got[i].frame[b][c] - want.frame[b][c]), 0.0, 1e-12);
        }
      }
    }
  }
}

TEST(BatchPoser, EqualsComputePoseOnRealClips) {
  for (auto [asf, amc] : {std::pair{"131-dance.asf", "Dance_LinearEuler_15.amc"},
                          {"nonCMU-tabs.asf", "nonCMU-tabs.amc"},
                          {"09-run.asf", "09_06-run.amc"}}) {
    auto s = load_asf(std::string(GLANCE_SHARED_DIR) + "/mocap/" + asf);
    ASSERT_TRUE(s);
    auto m = load_amc(std::string(GLANCE_SHARED_DIR) + "/mocap/" + amc, *s);
    ASSERT_TRUE(m);
    expect_same_poses(*s, *m);
  }
}

TEST(BatchPoser, TranslationAndLengthDofs) {
  const char* asf =
      ":version 1.10\n:name t\n:units\n  angle deg\n:root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n"
      "  position 0 0 0\n  orientation 0 0 0\n:bonedata\n  begin\n    id 1\n    name a\n    "
      "direction 0 1 0\n"
      "    length 2\n    axis 0 0 30 XYZ\n    dof tx l rz\n  end\n  begin\n    id 2\n    name b\n  "
      "  direction 1 0 0\n"
      "    length 1\n    axis 10 0 0 XYZ\n  end\n:hierarchy\n  begin\n    root a\n    a b\n  end\n";
  auto d = parse_asf(asf, "t.asf");
  ASSERT_TRUE(d) << d.error().str();
  auto s = build_skeleton(*d);
  ASSERT_TRUE(s);
  std::string amc = ":DEGREES\n";
  for (int f = 1; f <= 9; ++f)
    amc += std::to_string(f) + "\nroot " + std::to_string(f) + " 0 1 10 20 " +
           std::to_string(f * 7) + "\na 0." + std::to_string(f) + " 0.5 " + std::to_string(f * 11) +
           "\n";
  auto m = parse_amc(amc, *s, "t.amc");
  ASSERT_TRUE(m) << m.error().str();
  expect_same_poses(*s, *m);
  // Hand check, frame 1 without root rotation: a starts at root + C * (0.1, 0, 0).
  Pose p;
  p.resize(s->bone_count());
  std::vector<double> ch = {0, 0, 0, 0, 0, 0, 0.5, 1.0, 0.0};  // root; a: tx 0.5, l 1, rz 0
  compute_pose(*s, ch.data(), M_PI / 180, p);
  expect_vec(p.start[1], {0.5 * std::cos(M_PI / 6), 0.5 * std::sin(M_PI / 6), 0});
  expect_vec(p.end[1] - p.start[1], {0, 3, 0});  // length 2 + l 1
}

}  // namespace
}  // namespace glance
