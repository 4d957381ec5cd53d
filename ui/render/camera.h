#pragma once
// The viewer's orbit camera, pure math: orbit, pan, zoom, framing. Shared by the FLTK
// viewport and offscreen rendering so both frame a scene the same way.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "ui/render/picking.h"

namespace glance::render {

class OrbitCamera {
 public:
  glm::vec3 target{0.0f};
  float distance = 10.0f;
  float yaw = 0.6f;       // radians about world +Y; 0 looks along -Z
  float pitch = -0.25f;   // radians; negative looks down
  float fov_y = 0.7854f;  // 45 degrees
  float near_plane = 0.05f;
  float far_plane = 1000.0f;

  glm::vec3 eye_position() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;

  // The ray under a point of a width x height viewport, for picking: px, py from its top-left
  // corner (as FLTK gives the mouse; the pixel the mouse is on has its centre at +0.5), in the
  // same units as width and height. It inverts exactly the view() and projection() the renderer
  // draws with: it starts at the eye and has unit length. A viewport with no area gives the ray
  // through the view's centre.
  Ray ray_through_pixel(double px, double py, int width, int height) const;

  // Drags, in pixels of a viewport `height` pixels tall.
  void orbit(float dx_px, float dy_px);
  void pan(float dx_px, float dy_px, float height_px);
  // factor > 1 moves closer.
  void zoom(float factor);
  // Places the target at the box centre and backs off until the whole box fits.
  void frame(const glm::vec3& box_min, const glm::vec3& box_max, float aspect);
};

}  // namespace glance::render
