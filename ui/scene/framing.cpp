#include "ui/scene/framing.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace glance::scene {

bool frame_bounds(const FrameView& view, double objects_within, glm::vec3& lo, glm::vec3& hi) {
  bool any = false;
  glm::dvec3 a{0.0}, b{0.0};
  auto add = [&](const glm::dvec3& p, double r) {
    a = any ? glm::min(a, p - glm::dvec3(r)) : p - glm::dvec3(r);
    b = any ? glm::max(b, p + glm::dvec3(r)) : p + glm::dvec3(r);
    any = true;
  };
  for (size_t i = 0; i < view.pose.end.size(); ++i) {
    add(view.pose.start[i], 0.0);
    add(view.pose.end[i], 0.0);
  }
  if (objects_within > 0.0) {
    const glm::dvec3 char_lo = a, char_hi = b;
    const bool have_character = any;
    for (const ObjectView& o : view.objects) {
      // Distance from the object's surface to the character's box.
      const glm::dvec3 nearest = glm::clamp(o.center, char_lo, char_hi);
      if (!have_character || glm::distance(nearest, o.center) - o.radius <= objects_within)
        add(o.center, o.radius);
    }
  }
  lo = glm::vec3(a);
  hi = glm::vec3(b);
  return any;
}

render::OrbitCamera default_camera(const FrameView& view, float aspect) {
  render::OrbitCamera cam;
  glm::vec3 lo, hi;
  // Objects within one character height are part of the shot; far ones would shrink it.
  glm::vec3 clo, chi;
  const double height = frame_bounds(view, 0.0, clo, chi) ? double(chi.y - clo.y) : 1.0;
  if (!frame_bounds(view, std::max(height, 1e-9), lo, hi)) return cam;
  // Face the character: yaw 0 looks along -Z, so a character facing +Z is seen from the
  // front; a quarter turn off-axis shows the head's turn and the eyes together.
  if (view.gaze.valid) {
    const glm::dvec3 f = view.gaze.captured_forward;
    if (std::abs(f.x) + std::abs(f.z) > 1e-6)
      cam.yaw = static_cast<float>(std::atan2(f.x, f.z)) + 0.55f;
  }
  cam.pitch = -0.22f;
  cam.frame(lo, hi, aspect);
  return cam;
}

bool frame_all(std::span<const FrameView> views, std::span<const glm::dvec3> offsets, float aspect,
               render::OrbitCamera& camera) {
  glm::vec3 lo{0.0f}, hi{0.0f};
  bool any = false;
  const std::size_t count = std::max(views.size(), offsets.size());
  for (std::size_t c = 0; c < count && !views.empty(); ++c) {
    glm::vec3 a, b;
    if (!frame_bounds(views[c % views.size()], 0.0, a, b)) continue;
    const glm::vec3 off(c < offsets.size() ? offsets[c] : glm::dvec3(0.0));
    lo = any ? glm::min(lo, a + off) : a + off;
    hi = any ? glm::max(hi, b + off) : b + off;
    any = true;
  }
  if (any) camera.frame(lo, hi, aspect);
  return any;
}

render::OrbitCamera default_camera(std::span<const FrameView> views,
                                   std::span<const glm::dvec3> offsets, float aspect) {
  if (views.empty()) return {};
  render::OrbitCamera camera = default_camera(views.front(), aspect);
  if (std::max(views.size(), offsets.size()) > 1) frame_all(views, offsets, aspect, camera);
  return camera;
}

glm::dvec3 copy_offset(int c, int copies, double height) {
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(copies))));
  const double gap = 1.1 * height;
  return {(c % cols - (cols - 1) * 0.5) * gap, 0.0, -(c / cols) * gap};
}

}  // namespace glance::scene
