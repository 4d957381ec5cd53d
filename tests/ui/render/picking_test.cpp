#include "ui/render/picking.h"

#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "ui/render/camera.h"

namespace glance::render {
namespace {

constexpr double kExact = 1e-12;

void expect_near(const glm::dvec3& actual, const glm::dvec3& expected, double tol = kExact) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
  EXPECT_NEAR(actual.z, expected.z, tol);
}

void expect_hit(std::optional<double> t, double expected, double tol = kExact) {
  ASSERT_TRUE(t.has_value()) << "expected a hit at t = " << expected;
  EXPECT_NEAR(*t, expected, tol);
}

void expect_miss(std::optional<double> t) {
  EXPECT_FALSE(t.has_value()) << "expected no hit, got t = " << *t;
}

Ray ray(glm::dvec3 origin, glm::dvec3 dir) { return {origin, dir}; }

TEST(Ray, AtWalksAlongTheDirection) {
  const Ray r = ray({1.0, 2.0, 3.0}, {0.0, 0.0, -2.0});
  expect_near(r.at(0.0), {1.0, 2.0, 3.0});
  expect_near(r.at(1.5), {1.0, 2.0, 0.0});
  expect_near(r.at(-1.0), {1.0, 2.0, 5.0});
}

TEST(RaySphere, AlongAnAxisHitsTheNearSideExactly) {
  EXPECT_EQ(ray_sphere(ray({0, 0, 5}, {0, 0, -1}), {0, 0, 0}, 1.0), 4.0);
  EXPECT_EQ(ray_sphere(ray({-7, 0, 0}, {1, 0, 0}), {0, 0, 0}, 1.0), 6.0);
  EXPECT_EQ(ray_sphere(ray({3, -2, 11}, {0, 0, -1}), {3, -2, 1}, 0.5), 9.5);
  // t counts lengths of dir, so a direction twice as long halves it.
  EXPECT_EQ(ray_sphere(ray({0, 0, 5}, {0, 0, -2}), {0, 0, 0}, 1.0), 2.0);
}

TEST(RaySphere, ObliqueHitLandsOnTheSurface) {
  const Ray r = ray({0, 0, 0}, glm::normalize(glm::dvec3(1, 1, 1)));
  const std::optional<double> t = ray_sphere(r, {10, 10, 10}, std::sqrt(3.0));
  expect_hit(t, 9.0 * std::sqrt(3.0));
  expect_near(r.at(*t), {9, 9, 9});
}

TEST(RaySphere, TangentHitsAndJustOutsideMisses) {
  expect_hit(ray_sphere(ray({1, 0, 5}, {0, 0, -1}), {0, 0, 0}, 1.0), 5.0);
  expect_miss(ray_sphere(ray({1.000001, 0, 5}, {0, 0, -1}), {0, 0, 0}, 1.0));
  expect_miss(ray_sphere(ray({0, -1.000001, 5}, {0, 0, -1}), {0, 0, 0}, 1.0));
  expect_miss(ray_sphere(ray({0, 3, 5}, {0, 0, -1}), {0, 0, 0}, 1.0));
}

TEST(RaySphere, StartingInsideHitsTheFarSide) {
  expect_hit(ray_sphere(ray({0, 0, 0.25}, {0, 0, -1}), {0, 0, 0}, 1.0), 1.25);
  expect_hit(ray_sphere(ray({0, 0, 0.25}, {0, 0, 1}), {0, 0, 0}, 1.0), 0.75);
  expect_hit(ray_sphere(ray({2, 0, 0}, {0, 1, 0}), {2, 0, 0}, 3.0), 3.0);
}

TEST(RaySphere, SphereBehindTheOriginMisses) {
  expect_miss(ray_sphere(ray({0, 0, -5}, {0, 0, -1}), {0, 0, 0}, 1.0));
  expect_miss(ray_sphere(ray({0, 0, 1.5}, {0, 0, 1}), {0, 0, 0}, 1.0));
}

TEST(RaySphere, SmallJointFarAwayKeepsItsDepth) {
  // A 1 cm joint 10 km away, grazed 9 mm off centre: the hit is sqrt(r^2 - 0.009^2) before the
  // centre's depth, which naive b^2 - ac loses to cancellation.
  const std::optional<double> t = ray_sphere(ray({0, 0, 0}, {0, 0, -1}), {0.009, 0, -1e4}, 0.01);
  expect_hit(t, 1e4 - std::sqrt(0.01 * 0.01 - 0.009 * 0.009), 1e-9);
}

TEST(RaySphere, DegenerateInputsMiss) {
  expect_miss(ray_sphere(ray({0, 0, 0.5}, {0, 0, 0}), {0, 0, 0}, 1.0));
  expect_miss(ray_sphere(ray({0, 0, 5}, {0, 0, -1}), {0, 0, 0}, -1.0));
}

// A bone from (0,0,0) to (0,2,0), radius 0.5.
constexpr glm::dvec3 kBoneA{0, 0, 0};
constexpr glm::dvec3 kBoneB{0, 2, 0};
constexpr double kBoneR = 0.5;

std::optional<double> bone(glm::dvec3 origin, glm::dvec3 dir) {
  return ray_capsule(ray(origin, dir), kBoneA, kBoneB, kBoneR);
}

TEST(RayCapsule, SideHitsTheCylinder) {
  expect_hit(bone({5, 1, 0}, {-1, 0, 0}), 4.5);
  expect_hit(bone({0, 1.5, -5}, {0, 0, 1}), 4.5);
  expect_hit(bone({0, 0.1, 7}, {0, 0, -1}), 6.5);
  // Off the axis: 0.3 across, so the surface is 0.4 in front of the axis.
  expect_hit(bone({0.3, 1, 5}, {0, 0, -1}), 4.6);
}

TEST(RayCapsule, CapsAreHemispheres) {
  // Straight down onto b's cap, on the axis and 0.3 off it: a flat cap would give 3 for the
  // second, a hemisphere 2.6.
  expect_hit(bone({0, 5, 0}, {0, -1, 0}), 2.5);
  expect_hit(bone({0.3, 5, 0}, {0, -1, 0}), 2.6);
  // Straight up onto a's cap.
  expect_hit(bone({0, -5, 0}, {0, 1, 0}), 4.5);
  expect_hit(bone({0, -5, 0.3}, {0, 1, 0}), 4.6);
  // From the side past each end, where only the caps reach.
  expect_hit(bone({5, 2.3, 0}, {-1, 0, 0}), 4.6);
  expect_hit(bone({0, -0.3, -5}, {0, 0, 1}), 4.6);
}

TEST(RayCapsule, JustOutsideTheRadiusMisses) {
  expect_miss(bone({5, 1, 0.500001}, {-1, 0, 0}));
  expect_miss(bone({-0.500001, 1, 5}, {0, 0, -1}));
  expect_miss(bone({5, 2.500001, 0}, {-1, 0, 0}));
  expect_miss(bone({5, -0.500001, 0}, {-1, 0, 0}));
  // Past b's end but inside the cylinder's radius: the hemisphere is narrower there.
  expect_miss(bone({0.3, 2.41, 5}, {0, 0, -1}));
  expect_hit(bone({0.3, 2.39, 5}, {0, 0, -1}), 5.0 - std::sqrt(0.25 - 0.09 - 0.39 * 0.39), 1e-9);
}

TEST(RayCapsule, MissesJustOutsideTheCapsRim) {
  // Beside the rim of each cap, 0.49 from the axis and 0.15 past the end: inside a cylinder run
  // on past the end, outside the hemisphere (0.15^2 + 0.49^2 > 0.5^2).
  expect_miss(bone({5, 2.15, 0.49}, {-1, 0, 0}));
  expect_miss(bone({5, -0.15, 0.49}, {-1, 0, 0}));
  // The same places crossed at a slant: they pass 0.49 from the axis at 0.15 past each end.
  expect_miss(bone({5, 1.65, 0.49}, {-1, 0.1, 0}));
  expect_miss(bone({5, 0.35, 0.49}, {-1, -0.1, 0}));
  // 0.05 past the end is inside (0.05^2 + 0.49^2 < 0.5^2).
  expect_hit(bone({5, 2.05, 0.49}, {-1, 0, 0}), 5.0 - std::sqrt(0.25 - 0.05 * 0.05 - 0.49 * 0.49),
             1e-9);
  expect_hit(bone({5, -0.05, 0.49}, {-1, 0, 0}), 5.0 - std::sqrt(0.25 - 0.05 * 0.05 - 0.49 * 0.49),
             1e-9);
}

TEST(RayCapsule, ObliqueRaysEnterWhereAimed) {
  // A ray aimed at a surface point E from outside, along a direction that enters there, first
  // meets the (convex) capsule at E: t is the distance it started from E.
  struct Aim {
    glm::dvec3 surface;
    glm::dvec3 outward;  // the surface normal at E
    glm::dvec3 back;     // from E back to the ray's origin; must lean outward
  };
  const glm::dvec3 side_normal{0.6, 0.0, 0.8};
  const glm::dvec3 cap_b_normal = glm::normalize(glm::dvec3(0.3, 0.8, -0.2));
  const glm::dvec3 cap_a_normal = glm::normalize(glm::dvec3(-0.5, -0.4, 0.7));
  const Aim aims[] = {
      {glm::dvec3(0, 1.2, 0) + 0.5 * side_normal, side_normal, {2.0, 1.0, 1.5}},
      {glm::dvec3(0, 0.3, 0) + 0.5 * side_normal, side_normal, {1.0, -3.0, 0.5}},
      {kBoneB + 0.5 * cap_b_normal, cap_b_normal, {0.5, 1.0, -1.5}},
      {kBoneA + 0.5 * cap_a_normal, cap_a_normal, {-1.0, 0.5, 2.0}},
  };
  for (const Aim& aim : aims) {
    const glm::dvec3 back = glm::normalize(aim.back);
    ASSERT_GT(glm::dot(back, aim.outward), 0.1);
    expect_hit(bone(aim.surface + 5.0 * back, -back), 5.0, 1e-9);
    // Started inside, just behind E, the ray leaves through E.
    expect_hit(bone(aim.surface - 0.01 * back, back), 0.01, 1e-9);
  }
  // Oblique to the axis in its own plane: enters the side at (0.5, 1.5).
  expect_hit(bone({5, 6, 0}, glm::normalize(glm::dvec3(-1, -1, 0))), 4.5 * std::sqrt(2.0));
  expect_hit(bone({0, 1, 0}, glm::normalize(glm::dvec3(1, 1, 0))), 0.5 * std::sqrt(2.0));
}

TEST(RayCapsule, ParallelToTheAxis) {
  // Outside the radius: never closer than 0.5.
  expect_miss(bone({0.500001, -5, 0}, {0, 1, 0}));
  expect_miss(bone({0, 5, 0.500001}, {0, -1, 0}));
  // Inside the cylinder, running along it: leaves through b's cap at y = 2.4.
  expect_hit(bone({0.3, 1, 0}, {0, 1, 0}), 1.4);
  expect_hit(bone({0, 1, 0.3}, {0, -1, 0}), 1.4);
  // Along the surface line itself, a tangent: enters a's cap at its equator.
  expect_hit(bone({0.5, -5, 0}, {0, 1, 0}), 5.0);
}

TEST(RayCapsule, InsideHitsTheFarSideAndBehindMisses) {
  expect_hit(bone({0, 1, 0}, {1, 0, 0}), 0.5);
  expect_hit(bone({0.1, 1, 0}, {-1, 0, 0}), 0.6);
  expect_miss(bone({5, 1, 0}, {1, 0, 0}));
  expect_miss(bone({0, 3, 0}, {0, 1, 0}));
}

TEST(RayCapsule, TiltedBone) {
  // A bone along the xy diagonal: the ray down -z through its midpoint meets it 0.5 above.
  const glm::dvec3 a{0, 0, 0};
  const glm::dvec3 b{2, 2, 0};
  expect_hit(ray_capsule(ray({1, 1, 5}, {0, 0, -1}), a, b, 0.5), 4.5);
  // 0.35 sqrt 2 = 0.49497 off the axis, crosswise.
  const double off = 0.35 * std::sqrt(2.0);
  expect_hit(ray_capsule(ray({1.35, 0.65, 5}, {0, 0, -1}), a, b, 0.5),
             5.0 - std::sqrt(0.25 - off * off), 1e-9);
  expect_miss(ray_capsule(ray({1.36, 0.64, 5}, {0, 0, -1}), a, b, 0.5));
  // Beyond b along the axis: the cap.
  const glm::dvec3 past_b = b + glm::normalize(b - a) * 0.3;
  expect_hit(ray_capsule(ray(past_b + glm::dvec3(0, 0, 5), {0, 0, -1}), a, b, 0.5),
             5.0 - std::sqrt(0.25 - 0.09), 1e-9);
}

TEST(RayCapsule, DegenerateBoneIsASphere) {
  const glm::dvec3 c{1, 1, 1};
  expect_hit(ray_capsule(ray({1, 1, 5}, {0, 0, -1}), c, c, 0.5), 3.5);
  expect_hit(ray_capsule(ray({1.3, 1, 5}, {0, 0, -1}), c, c, 0.5), 3.6);
  expect_miss(ray_capsule(ray({1.500001, 1, 5}, {0, 0, -1}), c, c, 0.5));
  expect_hit(ray_capsule(ray({1, 1, 1}, {0, 1, 0}), c, c, 0.5), 0.5);
}

TEST(RayCapsule, DegenerateInputsMiss) {
  expect_miss(bone({0, 1, 0}, {0, 0, 0}));
  expect_miss(ray_capsule(ray({5, 1, 0}, {-1, 0, 0}), kBoneA, kBoneB, -0.5));
}

TEST(RayGround, HitsTheGroundPlane) {
  expect_hit(ray_ground(ray({2, 5, 3}, {0, -1, 0})), 5.0);
  expect_hit(ray_ground(ray({2, 5, 3}, {0, -1, 0}), 1.5), 3.5);
  expect_hit(ray_ground(ray({2, 5, 3}, {0, -1, 0}), -2.0), 7.0);
  // From below it is hit too: the ground is a plane, not a floor.
  expect_hit(ray_ground(ray({0, -2, 0}, {0, 1, 0})), 2.0);
  const Ray oblique = ray({0, 4, 0}, glm::normalize(glm::dvec3(1, -1, 0)));
  const std::optional<double> t = ray_ground(oblique);
  expect_hit(t, 4.0 * std::sqrt(2.0));
  expect_near(oblique.at(*t), {4, 0, 0});
}

TEST(RayGround, OtherUpDirections) {
  expect_hit(ray_ground(ray({0, 0, 10}, {0, 0, -1}), 2.0, {0, 0, 1}), 8.0);
  expect_hit(ray_ground(ray({1, 0, 0}, {1, 0, 0}), -3.0, {-1, 0, 0}), 2.0);
}

TEST(RayGround, ParallelAndBehindMiss) {
  expect_miss(ray_ground(ray({0, 5, 0}, {1, 0, 0})));
  expect_miss(ray_ground(ray({0, 0, 0}, {1, 0, 1})));  // in the plane
  expect_miss(ray_ground(ray({0, 5, 0}, {0, 1, 0})));
  expect_miss(ray_ground(ray({0, 5, 0}, {0.3, 0.1, 0})));
  expect_miss(ray_ground(ray({0, 5, 0}, {0, -1, 0}), 6.0));
  expect_miss(ray_ground(ray({0, 5, 0}, {0, -1, 0}), 0.0, {0, 0, 0}));
}

TEST(RayPlane, HitsThePlaneThroughThePoint) {
  const std::optional<glm::dvec3> p = ray_plane(ray({5, 5, 10}, {0, 0, -1}), {1, 2, 3}, {0, 0, 1});
  ASSERT_TRUE(p.has_value());
  expect_near(*p, {5, 5, 3});
  // The plane x + y = 4, met along +x.
  const std::optional<glm::dvec3> q = ray_plane(ray({0, 0, 0}, {1, 0, 0}), {2, 2, 0}, {1, 1, 0});
  ASSERT_TRUE(q.has_value());
  expect_near(*q, {4, 0, 0});
  // The normal's sign does not matter.
  const std::optional<glm::dvec3> r = ray_plane(ray({0, 0, 0}, {0, 2, 1}), {0, 0, 7}, {0, 0, -3});
  ASSERT_TRUE(r.has_value());
  expect_near(*r, {0, 14, 7});
}

TEST(RayPlane, ParallelBehindAndZeroNormalMiss) {
  EXPECT_FALSE(ray_plane(ray({0, 0, 0}, {1, 0, 0}), {0, 0, 3}, {0, 0, 1}).has_value());
  EXPECT_FALSE(ray_plane(ray({0, 0, 3}, {1, 0, 0}), {0, 0, 3}, {0, 0, 1}).has_value());
  EXPECT_FALSE(ray_plane(ray({0, 0, 0}, {0, 0, -1}), {0, 0, 3}, {0, 0, 1}).has_value());
  EXPECT_FALSE(ray_plane(ray({0, 0, 0}, {0, 0, 1}), {0, 0, 3}, {0, 0, 0}).has_value());
}

// --- The camera's pick ray against what the renderer draws ---

// The matrix Renderer::draw draws with: projection at the aspect it computes, times view.
glm::dmat4 renderer_view_projection(const OrbitCamera& camera, int width, int height) {
  return glm::dmat4(camera.projection(float(width) / float(height))) * glm::dmat4(camera.view());
}

// The window pixel (top-left origin) a world point lands on, and its NDC depth.
glm::dvec3 to_pixel(const glm::dmat4& view_projection, glm::dvec3 world, int width, int height) {
  const glm::dvec4 clip = view_projection * glm::dvec4(world, 1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {(ndc.x + 1.0) * 0.5 * width, (1.0 - ndc.y) * 0.5 * height, ndc.z};
}

std::vector<OrbitCamera> cameras() {
  std::vector<OrbitCamera> out(3);
  out[1].target = {4.0f, -1.0f, 2.0f};
  out[1].distance = 7.0f;
  out[1].yaw = -2.3f;
  out[1].pitch = 0.4f;
  out[1].fov_y = 1.1f;
  out[2].target = {-30.0f, 1.5f, 120.0f};
  out[2].distance = 250.0f;
  out[2].yaw = 3.0f;
  out[2].pitch = -1.4f;
  out[2].fov_y = 0.3f;
  out[2].near_plane = 0.5f;
  out[2].far_plane = 5000.0f;
  return out;
}

struct Viewport {
  int width;
  int height;
};
constexpr Viewport kViewports[] = {{640, 480}, {1280, 720}, {300, 900}, {1, 1}, {1917, 1033}};

double distance_to_line(const Ray& r, glm::dvec3 p) {
  const glm::dvec3 d = glm::normalize(r.dir);
  const glm::dvec3 off = p - r.origin;
  return glm::length(off - glm::dot(off, d) * d);
}

TEST(OrbitCameraPicking, CentrePixelPointsAtTheTarget) {
  for (const OrbitCamera& camera : cameras()) {
    const glm::dvec3 eye(camera.eye_position());
    const glm::dvec3 target(camera.target);
    for (const Viewport& v : kViewports) {
      const Ray r = camera.ray_through_pixel(v.width / 2.0, v.height / 2.0, v.width, v.height);
      // eye_position() is float; the ray comes from the float view matrix, so they agree to
      // float rounding of the eye's coordinates.
      const double float_tol = 1e-6 * (glm::length(eye) + camera.distance);
      expect_near(r.origin, eye, float_tol);
      EXPECT_NEAR(glm::length(r.dir), 1.0, 1e-12);
      expect_near(r.dir, glm::normalize(target - eye), 1e-6);
      EXPECT_LT(distance_to_line(r, target), float_tol);
      EXPECT_NEAR(glm::dot(target - r.origin, r.dir), camera.distance, float_tol);
    }
  }
}

TEST(OrbitCameraPicking, EdgePixelsOpenByTheFieldOfView) {
  for (const OrbitCamera& camera : cameras()) {
    const int w = 1280;
    const int h = 720;
    const Ray centre = camera.ray_through_pixel(w / 2.0, h / 2.0, w, h);
    const Ray top = camera.ray_through_pixel(w / 2.0, 0.0, w, h);
    const Ray left = camera.ray_through_pixel(0.0, h / 2.0, w, h);
    const double half_fov = camera.fov_y / 2.0;
    EXPECT_NEAR(std::acos(glm::dot(centre.dir, top.dir)), half_fov, 1e-6);
    EXPECT_NEAR(std::acos(glm::dot(centre.dir, left.dir)), std::atan(std::tan(half_fov) * w / h),
                1e-6);
    // The top edge is up on screen and the left edge is left: FLTK's y grows downward.
    const glm::dvec3 up(glm::transpose(glm::dmat4(camera.view()))[1]);
    const glm::dvec3 right(glm::transpose(glm::dmat4(camera.view()))[0]);
    EXPECT_GT(glm::dot(top.dir, up), 0.1);
    EXPECT_LT(glm::dot(left.dir, right), -0.1);
  }
}

TEST(OrbitCameraPicking, RayReprojectsOntoItsPixel) {
  for (const OrbitCamera& camera : cameras()) {
    for (const Viewport& v : kViewports) {
      const glm::dmat4 vp = renderer_view_projection(camera, v.width, v.height);
      const glm::dvec2 pixels[] = {{0.5, 0.5},
                                   {v.width - 0.5, v.height - 0.5},
                                   {v.width - 0.5, 0.5},
                                   {0.5, v.height - 0.5},
                                   {v.width * 0.3 + 0.5, v.height * 0.8 + 0.5},
                                   {0.0, 0.0},
                                   {v.width * 0.71, v.height * 0.12}};
      const glm::dvec3 forward = glm::normalize(glm::dvec3(camera.target - camera.eye_position()));
      for (const glm::dvec2& px : pixels) {
        const Ray r = camera.ray_through_pixel(px.x, px.y, v.width, v.height);
        EXPECT_NEAR(glm::length(r.dir), 1.0, 1e-12);
        // View depths from just past the near plane to just short of the far plane.
        for (const double depth :
             {camera.near_plane * 1.01, 1.0, double(camera.distance), camera.far_plane * 0.99}) {
          const double t = depth / glm::dot(r.dir, forward);
          const glm::dvec3 back = to_pixel(vp, r.at(t), v.width, v.height);
          EXPECT_NEAR(back.x, px.x, 1e-6) << v.width << "x" << v.height << " t " << t;
          EXPECT_NEAR(back.y, px.y, 1e-6) << v.width << "x" << v.height << " t " << t;
          EXPECT_GT(back.z, -1.0);
          EXPECT_LT(back.z, 1.0);
        }
      }
    }
  }
}

TEST(OrbitCameraPicking, ProjectedPointLiesOnItsPixelsRay) {
  const glm::dvec3 points[] = {{0.3, 0.2, -0.1}, {1.3, 0.7, -2.1},    {-3.0, 2.0, 5.0},
                               {4.5, -0.5, 2.5}, {-30.0, 0.0, 100.0}, {-10.0, 5.0, 140.0}};
  int tested = 0;
  for (const OrbitCamera& camera : cameras()) {
    for (const Viewport& v : kViewports) {
      const glm::dmat4 vp = renderer_view_projection(camera, v.width, v.height);
      for (const glm::dvec3& p : points) {
        const glm::dvec3 px = to_pixel(vp, p, v.width, v.height);
        if (!(px.z > -1.0 && px.z < 1.0)) continue;  // outside the depth range: not drawn
        ++tested;
        const Ray r = camera.ray_through_pixel(px.x, px.y, v.width, v.height);
        const double depth = glm::dot(p - r.origin, r.dir);
        EXPECT_GT(depth, 0.0);
        EXPECT_LT(distance_to_line(r, p), 1e-9 * glm::length(p - r.origin))
            << v.width << "x" << v.height;
      }
    }
  }
  EXPECT_GE(tested, 60);
}

TEST(OrbitCameraPicking, ViewportWithoutAreaGivesTheCentreRay) {
  const OrbitCamera camera = cameras()[1];
  const Ray centre = camera.ray_through_pixel(320.0, 240.0, 640, 480);
  for (const Viewport v : {Viewport{0, 0}, Viewport{0, 480}, Viewport{640, -1}}) {
    const Ray r = camera.ray_through_pixel(17.0, 3.0, v.width, v.height);
    expect_near(r.origin, centre.origin);
    expect_near(r.dir, centre.dir, 1e-9);
  }
}

}  // namespace
}  // namespace glance::render
