#pragma once
// Where the camera starts and how side-by-side copies stand: the viewer and glance-cli render
// frame a shot the same way from here.

#include <span>

#include <glm/vec3.hpp>

#include "ui/render/camera.h"
#include "ui/scene/frame_view.h"

namespace glance::scene {

// Axis-aligned box around the character of `view` and, when `objects_within` > 0, the
// environment objects whose surface lies within that distance of the character's box.
// False when there is nothing to frame.
bool frame_bounds(const FrameView& view, double objects_within, glm::vec3& lo, glm::vec3& hi);

// The camera the viewer starts with and glance-cli render uses for one character: the
// character of `view` and the objects within one character height of it, seen from the
// front-left, slightly above.
render::OrbitCamera default_camera(const FrameView& view, float aspect);

// The same for several views: the first view's angle, backed off to frame every view, each
// shifted by its entry of `offsets` (none when `offsets` is shorter). With more offsets than
// views the views repeat: side-by-side copies of one character are framed from its first view.
render::OrbitCamera default_camera(std::span<const FrameView> views,
                                   std::span<const glm::dvec3> offsets, float aspect);

// Frames every view (shifted and repeated as above) with `camera`'s angle; false when there is
// nothing to frame.
bool frame_all(std::span<const FrameView> views, std::span<const glm::dvec3> offsets, float aspect,
               render::OrbitCamera& camera);

// Where copy c of `copies` side-by-side copies of a character `height` tall stands: a square
// grid on the ground, about one character height apart, centred on the first row.
glm::dvec3 copy_offset(int c, int copies, double height);

}  // namespace glance::scene
