#pragma once
// What the mouse points at in the viewer: the environment's objects (spheres), the characters'
// bones (capsules a little thicker than drawn, so thin bones can be hit) and the ground, from a
// ray through the viewport (OrbitCamera::ray_through_pixel). No FLTK, no GL.

#include <glm/vec3.hpp>

#include "core/scene/scene_environment.h"
#include "ui/app/frame_cache.h"
#include "ui/render/picking.h"

namespace glance::ui {

struct PickHit {
  enum class Kind { none, object, bone, ground };
  Kind kind = Kind::none;
  int object = -1;  // kind object: its index in the environment
  SceneBone bone;   // kind bone: whose bone
  double t = 0.0;   // along the ray
  glm::dvec3 point{0.0};
};

// What should be picked.
struct PickWhat {
  bool objects = true;
  bool bones = true;
  bool ground = true;
};

// The nearest thing the ray meets on the frame the cache shows (objects as drawn, bones of
// every character as drawn, the ground plane y = 0 last: it is hit only where nothing else is).
PickHit pick(const FrameCache& frames, const render::Ray& ray, PickWhat what = {});

}  // namespace glance::ui
