// The chain batch poser against compute_chain_pose(), to the bit: on every real clip, for the
// root-to-head chain and a limb, at every SIMD level this machine supports, in whole and
// partial blocks; a chain with translation and length dofs; chains it cannot pose.

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/kinematics/batch_pose.h"
#include "core/kinematics/pose.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Poses `chain` on frames first..first+count-1 in one run and checks each bone against
// compute_chain_pose() on that frame; returns the number of bones compared.
int expect_chain_bits(const Skeleton& s, const Motion& m, const std::vector<int>& chain,
                      ChainBatchPoser& poser, int first, int count) {
  poser.run(m, first, count);
  Pose want;
  want.resize(s.bone_count());
  int compared = 0;
  for (int i = 0; i < count; ++i) {
    compute_chain_pose(s, chain, m.frame(first + i), m.angle_scale(), want);
    const BonePose* got = poser.frame(i);
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const int b = chain[k];
      EXPECT_TRUE(same_bits(got[k].rotation, want.rotation[b]))
          << "frame " << first + i << " bone " << s.name(b);
      EXPECT_TRUE(same_bits(got[k].frame, want.frame[b])) << first + i << " " << s.name(b);
      EXPECT_TRUE(same_bits(got[k].start, want.start[b])) << first + i << " " << s.name(b);
      EXPECT_TRUE(same_bits(got[k].end, want.end[b])) << first + i << " " << s.name(b);
      ++compared;
    }
  }
  return compared;
}

class ChainBatchPoserClips : public ::testing::TestWithParam<test::Clip> {};

TEST_P(ChainBatchPoserClips, HasTheBitsOfComputeChainPose) {
  const test::Clip& clip = GetParam();
  const Skeleton s = load_asf(test::shared_path("mocap/" + clip.asf)).value();
  const Motion m = load_amc(test::shared_path("mocap/" + clip.amc), s).value();
  ASSERT_EQ(m.frame_count(), clip.frames);
  // The longest chain (to a hand or a foot) and the head's (what the gaze models pose), when
  // the skeleton names one.
  std::vector<std::vector<int>> chains(1);
  for (int b = 0; b < s.bone_count(); ++b)
    if (s.chain_to(b).size() > chains[0].size()) chains[0] = s.chain_to(b);
  if (s.find("head") >= 0) chains.push_back(s.chain_to(s.find("head")));
  for (const std::vector<int>& chain : chains) {
    ASSERT_GE(chain.size(), 2u);
    for (SimdLevel level : {SimdLevel::baseline, SimdLevel::avx2, SimdLevel::avx512}) {
      if (!simd_level_supported(level)) continue;
      ChainBatchPoser poser(s, chain);
      ASSERT_TRUE(poser.valid());
      poser.set_simd_level(level);
      int compared = 0;
      // Whole blocks of eight, the clip's last (partial) block, and blocks of 1 to 7 frames
      // from odd starts.
      for (int f = 0; f < m.frame_count(); f += ChainBatchPoser::kLanes)
        compared += expect_chain_bits(s, m, chain, poser, f,
                                      std::min(ChainBatchPoser::kLanes, m.frame_count() - f));
      for (int count = 1; count < ChainBatchPoser::kLanes; ++count)
        compared += expect_chain_bits(s, m, chain, poser, 3 * count, count);
      EXPECT_GT(compared, m.frame_count() * static_cast<int>(chain.size()));
      if (HasFailure()) return;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Clips, ChainBatchPoserClips, ::testing::ValuesIn(test::shared_clips()));

// pose_of() in any order: each frame's pose, whichever block it had to run.
TEST(ChainBatchPoser, PoseOfAnyFrameInAnyOrder) {
  const Skeleton s = load_asf(test::shared_path("mocap/07-walk.asf")).value();
  const Motion m = load_amc(test::shared_path("mocap/07_05-walk.amc"), s).value();
  const std::vector<int> chain = s.chain_to(s.find("head"));
  ChainBatchPoser poser(s, chain);
  Pose want;
  want.resize(s.bone_count());
  for (int f : {0, 1, 7, 8, 3, 516, 515, 100, 101, 99, 0}) {
    const BonePose* got = poser.pose_of(m, f);
    ASSERT_NE(got, nullptr) << f;
    compute_chain_pose(s, chain, m.frame(f), m.angle_scale(), want);
    for (std::size_t k = 0; k < chain.size(); ++k) {
      EXPECT_TRUE(same_bits(got[k].rotation, want.rotation[chain[k]])) << f;
      EXPECT_TRUE(same_bits(got[k].end, want.end[chain[k]])) << f;
    }
  }
  EXPECT_EQ(poser.pose_of(m, -1), nullptr);
  EXPECT_EQ(poser.pose_of(m, m.frame_count()), nullptr);
}

Skeleton parsed(const char* asf) {
  auto d = parse_asf(asf, "t.asf");
  EXPECT_TRUE(d) << d.error().str();
  auto s = build_skeleton(*d);
  EXPECT_TRUE(s) << s.error().str();
  return *s;
}

// root -> a (translation and length dofs, a turned axis) -> b (no dofs, another axis) -> c.
const char* kMoving =
    ":version 1.10\n:name t\n:units\n  angle deg\n:root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n"
    "  position 0 0 0\n  orientation 0 0 0\n:bonedata\n"
    "  begin\n    id 1\n    name a\n    direction 0 1 0\n    length 2\n    axis 0 0 30 XYZ\n"
    "    dof tx l rz\n  end\n"
    "  begin\n    id 2\n    name b\n    direction 1 0 0\n    length 1\n    axis 10 0 0 XYZ\n  end\n"
    "  begin\n    id 3\n    name c\n    direction 0 0 1\n    length 1.5\n    axis 0 20 0 XYZ\n"
    "    dof rx ry\n  end\n"
    ":hierarchy\n  begin\n    root a\n    a b\n    b c\n  end\n";

TEST(ChainBatchPoser, TranslationLengthAndNoDofBones) {
  const Skeleton s = parsed(kMoving);
  std::string amc = ":DEGREES\n";
  for (int f = 1; f <= 11; ++f)
    amc += std::to_string(f) + "\nroot " + std::to_string(f) + " 0 1 10 20 " +
           std::to_string(f * 7) + "\na 0." + std::to_string(f) + " 0.5 " + std::to_string(f * 11) +
           "\nc " + std::to_string(3 * f) + " -" + std::to_string(f) + "\n";
  auto m = parse_amc(amc, s, "t.amc");
  ASSERT_TRUE(m) << m.error().str();
  const std::vector<int> chain = s.chain_to(s.find("c"));
  ASSERT_EQ(chain.size(), 4u);
  ChainBatchPoser poser(s, chain);
  ASSERT_TRUE(poser.valid());
  EXPECT_EQ(expect_chain_bits(s, *m, chain, poser, 0, 8), 32);
  EXPECT_EQ(expect_chain_bits(s, *m, chain, poser, 8, 3), 12);
}

TEST(ChainBatchPoser, AChainMustStartAtTheRootWithEveryParentInIt) {
  const Skeleton s = parsed(kMoving);
  const int a = s.find("a"), b = s.find("b"), c = s.find("c");
  EXPECT_TRUE(ChainBatchPoser(s, {0, a, b}).valid());
  EXPECT_FALSE(ChainBatchPoser(s, {a, b, c}).valid());  // a's parent, the root, is missing
  EXPECT_FALSE(ChainBatchPoser(s, {0, a, c}).valid());  // c's parent b is missing
  EXPECT_FALSE(ChainBatchPoser(s, {0, a, b, 0}).valid());
}

}  // namespace
}  // namespace glance
