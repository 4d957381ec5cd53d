// Visual attention (eq. 2.1): the field of view, the weight terms and the winner.

#include <gtest/gtest.h>

#include <vector>

#include "core/gaze/attention.h"
#include "tests/core/gaze/gaze_test_support.h"

namespace glance {
namespace {

// A head at the origin looking along +Z (up +Y, left +X), head length 1.
HeadFrame identity_head() {
  HeadFrame h;
  h.length = 1.0;
  return h;
}

glm::dvec3 direction(double azimuth_deg, double elevation_deg) {
  const double a = azimuth_deg * test::kDeg, e = elevation_deg * test::kDeg;
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

struct Objects {
  std::vector<glm::dvec3> position, velocity;
  std::vector<double> radius;
  std::vector<std::uint8_t> present;
  void add(const glm::dvec3& p, double r, const glm::dvec3& v = glm::dvec3(0.0)) {
    position.push_back(p);
    radius.push_back(r);
    velocity.push_back(v);
    present.push_back(1);
  }
  EnvironmentFrame view() const {
    return {static_cast<int>(position.size()), position.data(), radius.data(), velocity.data(),
            present.data()};
  }
};

TEST(Attention, FieldOfViewBoundaries) {
  const HeadFrame h = identity_head();
  const AttentionSettings a = make_attention_settings(GazeParams{}, 1.0);  // +-100, +-60
  EXPECT_TRUE(in_field_of_view(a, h, direction(0, 0)));
  EXPECT_TRUE(in_field_of_view(a, h, 5.0 * direction(99.9, 0)));
  EXPECT_TRUE(in_field_of_view(a, h, 5.0 * direction(-99.9, 0)));
  EXPECT_FALSE(in_field_of_view(a, h, 5.0 * direction(100.1, 0)));
  EXPECT_FALSE(in_field_of_view(a, h, 5.0 * direction(-100.1, 0)));
  EXPECT_FALSE(in_field_of_view(a, h, direction(180, 0)));  // behind
  EXPECT_FALSE(in_field_of_view(a, h, direction(150, 10)));
  EXPECT_TRUE(in_field_of_view(a, h, direction(30, 59.9)));
  EXPECT_TRUE(in_field_of_view(a, h, direction(-30, -59.9)));
  EXPECT_FALSE(in_field_of_view(a, h, direction(30, 60.1)));
  EXPECT_FALSE(in_field_of_view(a, h, direction(0, -60.1)));
  EXPECT_FALSE(in_field_of_view(a, h, {0, 1, 0}));  // straight above: elevation 90
  GazeParams wide;
  wide.fov_h = 180;
  wide.fov_v = 90;
  const AttentionSettings w = make_attention_settings(wide, 1.0);
  EXPECT_TRUE(in_field_of_view(w, h, direction(179, 0)));
  EXPECT_TRUE(in_field_of_view(w, h, {0, 1, 0}));
}

TEST(Attention, WeightTermsFollowTheDocumentedScales) {
  GazeParams p;
  p.k1 = 2.0;
  p.k2 = 3.0;
  p.k3 = 5.0;
  const AttentionSettings a = make_attention_settings(p, 2.0);  // head length 2
  // refs: size 2, distance 20, speed 20 (world units).
  EXPECT_DOUBLE_EQ(a.size_ref, 2.0);
  EXPECT_DOUBLE_EQ(a.dist_ref, 20.0);
  EXPECT_DOUBLE_EQ(a.speed_ref, 20.0);
  // r = 2 -> m = 0.5; dist = 60 -> d = 0.25; speed = 20 -> v = 0.5.
  EXPECT_DOUBLE_EQ(attention_weight(a, 2.0, 60.0, 20.0), 2.0 * 0.5 + 3.0 * 0.25 + 5.0 * 0.5);
  EXPECT_DOUBLE_EQ(attention_weight(a, 0.0, 0.0, 0.0), 3.0);  // at the eyes: d = 1
}

TEST(Attention, EachTermAloneChoosesItsExtreme) {
  const HeadFrame h = identity_head();
  Objects o;
  o.add(10.0 * direction(20, 5), 0.5, {1, 0, 0});     // 0: near, small, slow
  o.add(40.0 * direction(-30, 0), 3.0, {0, 0.5, 0});  // 1: far, big, slowest
  o.add(25.0 * direction(60, -10), 1.0, {0, 9, 0});   // 2: middle, fast
  o.add(5.0 * direction(180, 0), 9.0, {99, 0, 0});    // 3: behind: nearest, biggest, fastest
  GazeParams p;
  p.k1 = 1, p.k2 = 0, p.k3 = 0;
  EXPECT_EQ(choose_target(make_attention_settings(p, 1.0), h, glm::dmat3(1.0), {0, 0, 0}, o.view()),
            1);
  p.k1 = 0, p.k2 = 1, p.k3 = 0;
  EXPECT_EQ(choose_target(make_attention_settings(p, 1.0), h, glm::dmat3(1.0), {0, 0, 0}, o.view()),
            0);
  p.k1 = 0, p.k2 = 0, p.k3 = 1;
  EXPECT_EQ(choose_target(make_attention_settings(p, 1.0), h, glm::dmat3(1.0), {0, 0, 0}, o.view()),
            2);
  // Turn the head around (180 degrees about up): now only object 3 is in view.
  const glm::dmat3 turned = test::axis_angle({0, 1, 0}, M_PI);
  p.k1 = 1, p.k2 = 1, p.k3 = 1;
  EXPECT_EQ(choose_target(make_attention_settings(p, 1.0), h, turned, {0, 0, 0}, o.view()), 3);
}

TEST(Attention, AbsentOrOutOfViewObjectsLeaveTheCharacterIdle) {
  const HeadFrame h = identity_head();
  Objects o;
  o.add(10.0 * direction(0, 0), 1.0);
  o.add(10.0 * direction(120, 0), 5.0);
  o.present[0] = 0;
  const AttentionSettings a = make_attention_settings(GazeParams{}, 1.0);
  EXPECT_EQ(choose_target(a, h, glm::dmat3(1.0), {0, 0, 0}, o.view()), -1);
  o.present[0] = 1;
  EXPECT_EQ(choose_target(a, h, glm::dmat3(1.0), {0, 0, 0}, o.view()), 0);
  // Measured from the eye midpoint, not the origin: from (0, 0, 20) object 0 is behind.
  EXPECT_EQ(choose_target(a, h, glm::dmat3(1.0), {0, 0, 20}, o.view()), -1);
}

TEST(Attention, TiesGoToTheFirstObject) {
  const HeadFrame h = identity_head();
  Objects o;
  o.add(10.0 * direction(10, 0), 1.0);
  o.add(10.0 * direction(-10, 0), 1.0);
  EXPECT_EQ(choose_target(make_attention_settings(GazeParams{}, 1.0), h, glm::dmat3(1.0), {0, 0, 0},
                          o.view()),
            0);
}

}  // namespace
}  // namespace glance
