#include "ui/app/view_state.h"

#include "ui/scene/framing.h"

namespace glance::ui {

namespace {

// The views that frame the shot: every character of a scene; a clip's copies are framed from
// the first one's view at each copy's place.
std::span<const scene::FrameView> shown_views(const FrameCache& frames) {
  const std::size_t shown = frames.offsets().empty() ? frames.views().size() : 1;
  return {frames.views().data(), shown};
}

}  // namespace

void ViewState::anchor(const FrameCache& frames) {
  const scene::FrameView& v = frames.view(0);
  follow_anchor_ = v.pose.start.empty() ? glm::dvec3(0.0) : v.pose.start[0];
}

void ViewState::frame_character(const FrameCache& frames, float aspect) {
  glm::vec3 lo, hi;
  if (scene::frame_bounds(frames.view(0), 0.0, lo, hi)) camera.frame(lo, hi, aspect);
  follow_anchor_ = glm::dvec3(camera.target);
}

void ViewState::frame_head(const FrameCache& frames, float aspect) {
  const scene::GazeView& g = frames.view(0).gaze;
  if (!g.valid) return frame_character(frames, aspect);
  const glm::vec3 c(g.head_origin), r(static_cast<float>(0.12 * frames.draw_scale().height));
  camera.frame(c - r, c + r, aspect);
  anchor(frames);
}

void ViewState::frame_all(const FrameCache& frames, float aspect) {
  scene::frame_all(shown_views(frames), frames.offsets(), aspect, camera);
}

void ViewState::reset_camera(const FrameCache& frames, float aspect) {
  camera = scene::default_camera(shown_views(frames), frames.offsets(), aspect);
  anchor(frames);
}

void ViewState::update_follow(const FrameCache& frames) {
  if (!follow) return;
  const scene::FrameView& v = frames.view(0);
  if (v.pose.start.empty()) return;
  const glm::dvec3 root = v.pose.start[0];
  // Keep the target's offset from the root; only the horizontal motion is followed, so a
  // jump does not bob the whole view.
  glm::dvec3 d = root - follow_anchor_;
  d.y = 0.0;
  camera.target += glm::vec3(d);
  follow_anchor_ = root;
}

}  // namespace glance::ui
