#include "ui/render/camera.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace glance::render {
namespace {

constexpr float kTol = 1e-4f;
// The orbit rate camera.cpp documents: radians per pixel dragged.
constexpr float kRadiansPerPixel = 0.005f;

void expect_near(const glm::vec3& actual, const glm::vec3& expected, float tol = kTol) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
  EXPECT_NEAR(actual.z, expected.z, tol);
}

TEST(OrbitCamera, EyePositionFollowsYawAndPitchConventions) {
  OrbitCamera camera;
  camera.target = {1.0f, 2.0f, 3.0f};
  camera.distance = 10.0f;
  // yaw 0 looks along -Z, so the eye sits on +Z of the target.
  camera.yaw = 0.0f;
  camera.pitch = 0.0f;
  expect_near(camera.eye_position(), {1.0f, 2.0f, 13.0f});
  // yaw +90 degrees about +Y turns the view direction -Z into -X: the eye is on +X.
  camera.yaw = 1.5707963f;
  expect_near(camera.eye_position(), {11.0f, 2.0f, 3.0f});
  // pitch -30 degrees looks down: the eye is 10 sin 30 = 5 above, 10 cos 30 = 8.660 back.
  camera.yaw = 0.0f;
  camera.pitch = -0.5235988f;
  expect_near(camera.eye_position(), {1.0f, 7.0f, 3.0f + 8.660254f});
}

TEST(OrbitCamera, ViewMapsTargetToTheScreenCentreAtDistance) {
  OrbitCamera camera;
  camera.target = {4.0f, -1.0f, 2.0f};
  camera.distance = 7.0f;
  const glm::vec4 in_view = camera.view() * glm::vec4(camera.target, 1.0f);
  expect_near(glm::vec3(in_view), {0.0f, 0.0f, -7.0f});
  // The world up direction stays up on screen.
  const glm::vec4 above = camera.view() * glm::vec4(camera.target + glm::vec3(0, 1, 0), 1.0f);
  EXPECT_GT(above.y, 0.5f);
}

TEST(OrbitCamera, OrbitTurnsByTheDocumentedRateAndClampsPitch) {
  OrbitCamera camera;
  camera.yaw = 0.6f;
  camera.pitch = -0.25f;
  camera.orbit(100.0f, 20.0f);
  EXPECT_NEAR(camera.yaw, 0.6f - 100.0f * kRadiansPerPixel, kTol);
  EXPECT_NEAR(camera.pitch, -0.25f - 20.0f * kRadiansPerPixel, kTol);
  // Orbiting keeps the distance to the target.
  EXPECT_NEAR(glm::length(camera.eye_position() - camera.target), camera.distance, kTol);
  camera.orbit(0.0f, 100000.0f);
  EXPECT_GT(camera.pitch, -1.5708f);
  camera.orbit(0.0f, -100000.0f);
  EXPECT_LT(camera.pitch, 1.5708f);
}

TEST(OrbitCamera, ZoomDividesTheDistance) {
  OrbitCamera camera;
  camera.target = {0.0f, 1.0f, 0.0f};
  camera.yaw = 0.0f;
  camera.pitch = 0.0f;
  camera.distance = 10.0f;
  camera.zoom(2.0f);
  EXPECT_NEAR(camera.distance, 5.0f, kTol);
  expect_near(camera.eye_position(), {0.0f, 1.0f, 5.0f});
  camera.zoom(0.5f);
  EXPECT_NEAR(camera.distance, 10.0f, kTol);
  camera.zoom(0.0f);  // ignored
  camera.zoom(-3.0f);
  EXPECT_NEAR(camera.distance, 10.0f, kTol);
}

TEST(OrbitCamera, PanMovesTheTargetWithTheCursor) {
  OrbitCamera camera;
  camera.target = {0.0f, 0.0f, 0.0f};
  camera.yaw = 0.0f;
  camera.pitch = 0.0f;
  camera.distance = 10.0f;
  camera.fov_y = 1.5707963f;  // tan(45 deg) = 1: the view is 20 units tall at the target
  // 100 of 200 pixels is 10 world units. Dragging right moves the scene right, so the target
  // goes left (-X for yaw 0); dragging down moves the scene down, so the target goes up.
  camera.pan(100.0f, 0.0f, 200.0f);
  expect_near(camera.target, {-10.0f, 0.0f, 0.0f});
  camera.pan(0.0f, 50.0f, 200.0f);
  expect_near(camera.target, {-10.0f, 5.0f, 0.0f});
  camera.pan(10.0f, 10.0f, 0.0f);  // no viewport: ignored
  expect_near(camera.target, {-10.0f, 5.0f, 0.0f});
}

// Every corner of the box projects inside the clip volume.
void expect_box_in_frustum(const OrbitCamera& camera, const glm::vec3& lo, const glm::vec3& hi,
                           float aspect, float* widest) {
  const glm::mat4 clip = camera.projection(aspect) * camera.view();
  *widest = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 c((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    const glm::vec4 p = clip * glm::vec4(c, 1.0f);
    ASSERT_GT(p.w, 0.0f) << "corner " << i << " behind the camera";
    const glm::vec3 ndc = glm::vec3(p) / p.w;
    EXPECT_LE(std::abs(ndc.x), 1.0f) << "corner " << i;
    EXPECT_LE(std::abs(ndc.y), 1.0f) << "corner " << i;
    EXPECT_LE(std::abs(ndc.z), 1.0f) << "corner " << i;
    *widest = std::max({*widest, std::abs(ndc.x), std::abs(ndc.y)});
  }
}

TEST(OrbitCamera, FrameFitsTheBoxTightlyForAnyAspectAndAngle) {
  const glm::vec3 lo{-5.0f, 0.0f, 10.0f};
  const glm::vec3 hi{3.0f, 35.0f, 14.0f};  // a tall figure, away from the origin
  for (float aspect : {16.0f / 9.0f, 1.0f, 0.5f}) {
    for (float yaw : {0.0f, 0.6f, 2.5f, -1.2f}) {
      for (float pitch : {-0.25f, 0.0f, -1.2f, 0.8f}) {
        OrbitCamera camera;
        camera.yaw = yaw;
        camera.pitch = pitch;
        camera.frame(lo, hi, aspect);
        expect_near(camera.target, (lo + hi) * 0.5f);
        float widest = 0.0f;
        expect_box_in_frustum(camera, lo, hi, aspect, &widest);
        // Tight: some corner touches the 5% margin frame() leaves (|ndc| = 0.95).
        EXPECT_GT(widest, 0.94f) << "aspect " << aspect << " yaw " << yaw << " pitch " << pitch;
      }
    }
  }
}

TEST(OrbitCamera, FrameKeepsAHugeBoxInFrontOfTheFarPlane) {
  OrbitCamera camera;
  camera.far_plane = 100.0f;
  const glm::vec3 lo{-2000.0f, 0.0f, -2000.0f};
  const glm::vec3 hi{2000.0f, 100.0f, 2000.0f};
  camera.frame(lo, hi, 1.5f);
  float widest = 0.0f;
  expect_box_in_frustum(camera, lo, hi, 1.5f, &widest);
  EXPECT_GT(camera.far_plane, 100.0f);
}

}  // namespace
}  // namespace glance::render
