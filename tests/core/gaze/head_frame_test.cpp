// The head's frame from the skeleton: bone, axes and eyes, on hand-built and real skeletons.

#include <gtest/gtest.h>

#include "core/gaze/head_frame.h"
#include "core/io/asf_reader.h"
#include "tests/core/gaze/gaze_test_support.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

void expect_vec(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(HeadFrame, CmuSkeletonFacesPlusZWithLeftPlusX) {
  for (const char* asf : {"07-walk.asf", "131-dance.asf", "135-martialArts.asf", "09-run.asf"}) {
    auto s = load_asf(test::shared_path(std::string("mocap/") + asf));
    ASSERT_TRUE(s) << s.error().str();
    auto h = build_head_frame(*s, GazeParams{});
    ASSERT_TRUE(h) << h.error().str();
    EXPECT_EQ(s->name(h->bone), "head") << asf;
    expect_vec(h->forward, {0, 0, 1});
    expect_vec(h->up, {0, 1, 0});
    expect_vec(h->left, {1, 0, 0});
    EXPECT_EQ(h->left_bone, "lclavicle");
    EXPECT_EQ(h->right_bone, "rclavicle");
    // Chain: root, lowerback, upperback, thorax, lowerneck, upperneck, head.
    ASSERT_EQ(h->chain.size(), 7u);
    EXPECT_EQ(h->chain.front(), 0);
    EXPECT_EQ(s->name(h->chain[5]), "upperneck");
    EXPECT_EQ(h->length, s->length(h->bone));
  }
}

TEST(HeadFrame, NonCmuSkeletonUsesLeftRightShoulders) {
  auto s = load_asf(test::shared_path("mocap/nonCMU-tabs.asf"));
  ASSERT_TRUE(s) << s.error().str();
  auto h = build_head_frame(*s, GazeParams{});
  ASSERT_TRUE(h) << h.error().str();
  EXPECT_EQ(s->name(h->bone), "Head");
  EXPECT_EQ(h->left_bone, "LeftShoulder");
  EXPECT_EQ(h->right_bone, "RightShoulder");
  // Head direction (-18.5, 116.2, -38.8) is 20 degrees off +Y: snapped onto +Y.
  expect_vec(h->up, {0, 1, 0});
  expect_vec(h->left, {1, 0, 0});
  expect_vec(h->forward, {0, 0, 1});
  EXPECT_DOUBLE_EQ(h->length, 123.9);
}

TEST(HeadFrame, EyesSitAtTheDocumentedFractionsOfTheHeadLength) {
  Skeleton s = test::make_skeleton(test::test_asf());
  GazeParams p;
  p.eye_up = 0.5;
  p.eye_forward = 0.25;
  p.eye_half_spacing = 0.125;
  auto h = build_head_frame(s, p);
  ASSERT_TRUE(h) << h.error().str();
  EXPECT_EQ(s.name(h->bone), "head");
  expect_vec(h->eye_mid_offset, {0.0, 0.5, 0.25});
  expect_vec(h->eye_offset[0], {0.125, 0.5, 0.25});   // left eye: +X
  expect_vec(h->eye_offset[1], {-0.125, 0.5, 0.25});  // right eye
}

TEST(HeadFrame, AxesAreTheHeadsLocalFrameWhateverItsAxis) {
  // The head's axis frame C does not change the local frame of its world rotation R.
  Skeleton s = test::make_skeleton(test::test_asf("30 -45 60 ZYX"));
  auto h = build_head_frame(s, GazeParams{});
  ASSERT_TRUE(h);
  expect_vec(h->forward, {0, 0, 1});
  expect_vec(h->up, {0, 1, 0});
}

TEST(HeadFrame, TiltedHeadBeyondSnappingKeepsItsDerivedUp) {
  // Head bone 45 degrees toward +Z: up = (0, 1, 1)/sqrt 2, forward = cross(left, up).
  Skeleton s = test::make_skeleton(test::test_asf("0 0 0 XYZ", "rx ry rz", "head", "deg", "0 1 1"));
  auto h = build_head_frame(s, GazeParams{});
  ASSERT_TRUE(h);
  const double r = std::sqrt(0.5);
  expect_vec(h->up, {0, r, r});
  expect_vec(h->left, {1, 0, 0});
  expect_vec(h->forward, {0, -r, r});
}

TEST(HeadFrame, HeadFoundAtTheEndOfTheNeckChain) {
  Skeleton s = test::make_skeleton(test::test_asf("0 0 0 XYZ", "rx ry rz", "skull"));
  EXPECT_EQ(s.name(find_head_bone(s)), "skull");
}

TEST(HeadFrame, OverridesReplaceDerivedAxes) {
  Skeleton s = test::make_skeleton(test::test_asf());
  GazeParams p;
  p.forward_axis = {1, 0, 0};  // look along +X instead
  auto h = build_head_frame(s, p);
  ASSERT_TRUE(h);
  expect_vec(h->forward, {1, 0, 0});
  expect_vec(h->up, {0, 1, 0});
  expect_vec(h->left, {0, 0, -1});  // left = up x forward
  EXPECT_EQ(h->left_bone, "");
  p.up_axis = {0, 0, 2};
  p.forward_axis = {0, 1, 0};
  h = build_head_frame(s, p);
  ASSERT_TRUE(h);
  expect_vec(h->up, {0, 0, 1});
  expect_vec(h->forward, {0, 1, 0});
  expect_vec(h->left, {-1, 0, 0});
  p.forward_axis = {0, 0, 1};  // parallel to up
  EXPECT_FALSE(build_head_frame(s, p));
}

TEST(HeadFrame, FailsWithoutHeadOrLeftRightPair) {
  std::string no_pair = test::test_asf();
  for (auto* from : {"lclavicle", "rclavicle"}) {
    std::string to = std::string("arm_") + (from[0] == 'l' ? "a" : "b");
    for (size_t at; (at = no_pair.find(from)) != std::string::npos;)
      no_pair.replace(at, std::string(from).size(), to);
  }
  Skeleton s = test::make_skeleton(no_pair);
  auto h = build_head_frame(s, GazeParams{});
  ASSERT_FALSE(h);
  EXPECT_NE(h.error().message.find("left/right"), std::string::npos);
  GazeParams p;
  p.forward_axis = {0, 0, 1};
  EXPECT_TRUE(build_head_frame(s, p));  // the override makes the pair unnecessary

  std::string no_head = test::test_asf("0 0 0 XYZ", "rx ry rz", "skull");
  for (size_t at; (at = no_head.find("neck")) != std::string::npos;) no_head.replace(at, 4, "mid");
  Skeleton s2 = test::make_skeleton(no_head);
  EXPECT_EQ(find_head_bone(s2), -1);
  auto h2 = build_head_frame(s2, GazeParams{});
  ASSERT_FALSE(h2);
  EXPECT_NE(h2.error().message.find("no head bone"), std::string::npos);
}

}  // namespace
}  // namespace glance
