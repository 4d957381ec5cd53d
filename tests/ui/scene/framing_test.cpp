// Camera framing and the copy grid, shared by the viewer and glance-cli render.

#include <gtest/gtest.h>

#include "ui/scene/framing.h"

namespace glance::scene {
namespace {

TEST(Framing, CopiesStandInASquareGridOneHeightApart) {
  // Four copies of a character 10 tall: two columns 11 apart, centred; the second row behind.
  EXPECT_EQ(copy_offset(0, 4, 10.0), glm::dvec3(-5.5, 0.0, 0.0));
  EXPECT_EQ(copy_offset(1, 4, 10.0), glm::dvec3(5.5, 0.0, 0.0));
  EXPECT_EQ(copy_offset(2, 4, 10.0), glm::dvec3(-5.5, 0.0, -11.0));
  EXPECT_EQ(copy_offset(3, 4, 10.0), glm::dvec3(5.5, 0.0, -11.0));
  // Five copies: three columns.
  EXPECT_EQ(copy_offset(4, 5, 10.0), glm::dvec3(0.0, 0.0, -11.0));
  EXPECT_EQ(copy_offset(0, 1, 10.0), glm::dvec3(0.0));
}

FrameView stick(glm::dvec3 base, double height) {
  FrameView v;
  v.pose.resize(1);
  v.pose.start[0] = base;
  v.pose.end[0] = base + glm::dvec3(0.0, height, 0.0);
  return v;
}

TEST(Framing, SeveralViewsAreAllFramedAndCopiesRepeatTheFirstView) {
  const FrameView a = stick({0, 0, 0}, 10), b = stick({100, 0, 0}, 10);
  glm::vec3 lo, hi;
  ASSERT_TRUE(frame_bounds(a, 0.0, lo, hi));
  EXPECT_EQ(lo, glm::vec3(0.0f));
  EXPECT_EQ(hi, glm::vec3(0.0f, 10.0f, 0.0f));

  const FrameView both[] = {a, b};
  const render::OrbitCamera one = default_camera(a, 1.5f);
  const render::OrbitCamera two = default_camera(both, {}, 1.5f);
  // The same angle, backed off and centred between the two.
  EXPECT_FLOAT_EQ(two.yaw, one.yaw);
  EXPECT_FLOAT_EQ(two.pitch, one.pitch);
  EXPECT_GT(two.distance, one.distance * 3.0f);
  EXPECT_NEAR(two.target.x, 50.0f, 1e-3f);

  // Copies: the first view at every offset frames the same box as the two views.
  const glm::dvec3 offsets[] = {{0, 0, 0}, {100, 0, 0}};
  const render::OrbitCamera copies =
      default_camera(std::span<const FrameView>(&a, 1), offsets, 1.5f);
  EXPECT_NEAR(copies.distance, two.distance, 1e-3f);
  EXPECT_NEAR(copies.target.x, two.target.x, 1e-3f);
}

}  // namespace
}  // namespace glance::scene
