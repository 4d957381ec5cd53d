#pragma once
// How the viewer looks at the scene: the orbit camera, the layer toggles and following the
// character. No FLTK; the viewport reads it and its mouse handling changes the camera.

#include <glm/vec3.hpp>

#include "ui/app/frame_cache.h"
#include "ui/render/camera.h"
#include "ui/scene/scene_draw.h"

namespace glance::ui {

class ViewState {
 public:
  scene::Layers layers;
  bool follow = false;  // keep the camera target on the character while playing
  render::OrbitCamera camera;

  // Frames the first character of `frames` for a viewport of this aspect ratio.
  void frame_character(const FrameCache& frames, float aspect);
  // Frames the head and eyes closely (the character's eyes are small at full-body zoom).
  void frame_head(const FrameCache& frames, float aspect);
  // Frames every view (all characters, or all copies).
  void frame_all(const FrameCache& frames, float aspect);
  // The default view (also glance-cli render's).
  void reset_camera(const FrameCache& frames, float aspect);
  // Moves the camera target with the character when following.
  void update_follow(const FrameCache& frames);

 private:
  void anchor(const FrameCache& frames);
  glm::dvec3 follow_anchor_{0.0};
};

}  // namespace glance::ui
