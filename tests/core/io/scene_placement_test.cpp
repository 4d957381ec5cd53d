// Scene placement by hand: world = Ry(heading) * local + offset.

#include <gtest/gtest.h>

#include <cmath>

#include "core/scene/scene_placement.h"

namespace glance {
namespace {

void expect_vec(const glm::dvec3& got, const glm::dvec3& want, double tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

TEST(ScenePlacement, QuarterTurnMapsForwardToPlusXExactly) {
  const ScenePlacement p = make_placement({10.0, 2.0, -5.0}, 90.0);
  // A CMU character faces local +Z with its left on +X: heading 90 faces it along world +X,
  // its left along world -Z.
  EXPECT_EQ(p.dir_to_world({0.0, 0.0, 1.0}), glm::dvec3(1.0, 0.0, 0.0));
  EXPECT_EQ(p.dir_to_world({1.0, 0.0, 0.0}), glm::dvec3(0.0, 0.0, -1.0));
  EXPECT_EQ(p.dir_to_world({0.0, 1.0, 0.0}), glm::dvec3(0.0, 1.0, 0.0));
  EXPECT_EQ(p.to_world({0.0, 0.0, 1.0}), glm::dvec3(11.0, 2.0, -5.0));
  EXPECT_EQ(p.to_world({3.0, 4.0, 0.0}), glm::dvec3(10.0, 6.0, -8.0));
  EXPECT_EQ(p.to_local({11.0, 2.0, -5.0}), glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_EQ(p.dir_to_local({0.0, 0.0, -1.0}), glm::dvec3(1.0, 0.0, 0.0));
  EXPECT_EQ(p.heading_deg, 90.0);
  EXPECT_EQ(p.offset, glm::dvec3(10.0, 2.0, -5.0));
}

TEST(ScenePlacement, HugeHeadingsTurnByWhatIsLeftOfWholeTurns) {
  for (const double h : {1e308, -1.7976931348623157e308, 3.3e300}) {
    const ScenePlacement p = make_placement(glm::dvec3(0.0), h);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) EXPECT_TRUE(std::isfinite(p.rotation[c][r])) << h;
  }
  const ScenePlacement p = make_placement(glm::dvec3(0.0), 370.5);
  const ScenePlacement q = make_placement(glm::dvec3(0.0), 10.5);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(p.rotation[c][r], q.rotation[c][r], 1e-15);
}

TEST(ScenePlacement, OtherHeadingsByHand) {
  EXPECT_EQ(make_placement({}, 0.0).to_world({1.0, 2.0, 3.0}), glm::dvec3(1.0, 2.0, 3.0));
  EXPECT_EQ(make_placement({}, 180.0).to_world({1.0, 2.0, 3.0}), glm::dvec3(-1.0, 2.0, -3.0));
  EXPECT_EQ(make_placement({}, -90.0).to_world({0.0, 0.0, 1.0}), glm::dvec3(-1.0, 0.0, 0.0));
  EXPECT_EQ(make_placement({}, 450.0).to_world({0.0, 0.0, 1.0}), glm::dvec3(1.0, 0.0, 0.0));
  EXPECT_EQ(make_placement({}, -270.0).to_world({0.0, 0.0, 1.0}), glm::dvec3(1.0, 0.0, 0.0));
  // 30 degrees: +Z to (sin 30, 0, cos 30), +X to (cos 30, 0, -sin 30).
  const ScenePlacement p = make_placement({1.0, 0.0, 0.0}, 30.0);
  const double c = std::sqrt(3.0) / 2.0;
  expect_vec(p.to_world({0.0, 0.0, 2.0}), {2.0, 0.0, 2.0 * c}, 1e-15);
  expect_vec(p.dir_to_world({1.0, 0.0, 0.0}), {c, 0.0, -0.5}, 1e-15);
  // The inverse undoes it.
  const glm::dvec3 q(3.5, -1.25, 7.0);
  expect_vec(p.to_local(p.to_world(q)), q, 1e-14);
  expect_vec(p.dir_to_local(p.dir_to_world(q)), q, 1e-14);
}

}  // namespace
}  // namespace glance
