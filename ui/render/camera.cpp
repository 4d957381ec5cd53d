#include "ui/render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace glance::render {

namespace {

// Orbit speed: radians of yaw/pitch per pixel dragged (a 628-pixel drag turns half around).
constexpr float kRadiansPerPixel = 0.005f;
// Pitch stays short of straight up/down so the view never loses its up direction.
constexpr float kMaxPitch = 1.55f;
constexpr float kMinDistance = 1e-3f;
// frame() leaves this fraction of the half-view free around the box.
constexpr float kFrameMargin = 0.05f;

// Unit direction the camera looks along.
glm::vec3 forward(float yaw, float pitch) {
  return {-std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

// Unit vector to the right of the view (horizontal).
glm::vec3 right(float yaw) { return {std::cos(yaw), 0.0f, -std::sin(yaw)}; }

}  // namespace

glm::vec3 OrbitCamera::eye_position() const { return target - forward(yaw, pitch) * distance; }

glm::mat4 OrbitCamera::view() const {
  return glm::lookAt(eye_position(), target, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  return glm::perspective(fov_y, aspect > 0.0f ? aspect : 1.0f, near_plane, far_plane);
}

Ray OrbitCamera::ray_through_pixel(double px, double py, int width, int height) const {
  // The renderer's own matrices (float aspect included), inverted in double: a ray computed
  // from the camera's parameters instead would drift from what is drawn by float rounding.
  double x_ndc = 0.0;
  double y_ndc = 0.0;
  float aspect = 1.0f;
  if (width > 0 && height > 0) {
    aspect = float(width) / float(height);
    x_ndc = 2.0 * px / width - 1.0;
    y_ndc = 1.0 - 2.0 * py / height;  // GL's window y grows upward, FLTK's downward
  }
  const glm::dmat4 view_to_world = glm::inverse(glm::dmat4(view()));
  const glm::dmat4 clip_to_view = glm::inverse(glm::dmat4(projection(aspect)));
  const auto unproject = [&](double z_ndc) {
    const glm::dvec4 p = clip_to_view * glm::dvec4(x_ndc, y_ndc, z_ndc, 1.0);
    return glm::dvec3(p) / p.w;
  };
  // The near- and far-plane points under the pixel both lie on the line through the eye.
  const glm::dvec3 along = unproject(1.0) - unproject(-1.0);
  Ray ray;
  ray.origin = glm::dvec3(view_to_world[3]);
  ray.dir = glm::normalize(glm::dvec3(view_to_world * glm::dvec4(along, 0.0)));
  return ray;
}

void OrbitCamera::orbit(float dx_px, float dy_px) {
  // Dragging right turns the scene right (the camera moves left); dragging down tips it toward
  // the viewer (the camera rises and looks down more).
  yaw -= dx_px * kRadiansPerPixel;
  pitch = std::clamp(pitch - dy_px * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(float dx_px, float dy_px, float height_px) {
  if (height_px <= 0.0f) return;
  // World units per pixel at the target's depth, so the point under the cursor follows it.
  const float per_pixel = 2.0f * distance * std::tan(fov_y / 2.0f) / height_px;
  const glm::vec3 f = forward(yaw, pitch);
  const glm::vec3 r = right(yaw);
  const glm::vec3 up = glm::cross(r, f);
  target += (-r * dx_px + up * dy_px) * per_pixel;
}

void OrbitCamera::zoom(float factor) {
  if (!(factor > 0.0f)) return;
  distance = std::max(distance / factor, kMinDistance);
}

void OrbitCamera::frame(const glm::vec3& box_min, const glm::vec3& box_max, float aspect) {
  if (!(aspect > 0.0f)) aspect = 1.0f;
  target = (box_min + box_max) * 0.5f;
  const glm::vec3 f = forward(yaw, pitch);
  const glm::vec3 r = right(yaw);
  const glm::vec3 up = glm::cross(r, f);
  const float tan_y = std::tan(fov_y / 2.0f) * (1.0f - kFrameMargin);
  const float tan_x = std::tan(fov_y / 2.0f) * aspect * (1.0f - kFrameMargin);
  // A corner at offset c from the target, at depth d + dot(c, f) from a camera d away, is inside
  // when |dot(c, r)| <= depth * tan_x and |dot(c, up)| <= depth * tan_y, and in front of the
  // near plane: solve each for d and take the largest.
  float needed = kMinDistance;
  float deepest = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? box_max.x : box_min.x, (i & 2) ? box_max.y : box_min.y,
                           (i & 4) ? box_max.z : box_min.z);
    const glm::vec3 c = corner - target;
    const float depth = glm::dot(c, f);
    needed = std::max(needed, std::abs(glm::dot(c, r)) / tan_x - depth);
    needed = std::max(needed, std::abs(glm::dot(c, up)) / tan_y - depth);
    needed = std::max(needed, near_plane * 1.5f - depth);
    deepest = std::max(deepest, depth);
  }
  distance = needed;
  // Keep the far side of the box in front of the far plane.
  far_plane = std::max(far_plane, (distance + deepest) * 1.5f);
}

}  // namespace glance::render
