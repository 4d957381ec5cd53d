#pragma once
// The current frame, evaluated for the viewer: the core GazeEvaluator run over the document's
// scene and turned into one FrameView per character (or per side-by-side copy of a lone
// clip's character, each with its own evaluator at its own frame). Rebuilt when the document's
// revision changes; re-evaluated when the frame does. No FLTK, no GL.

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/evaluate/gaze_evaluator.h"
#include "core/scene/scene.h"
#include "ui/scene/frame_view.h"
#include "ui/scene/scene_draw.h"

namespace glance::ui {

class FrameCache {
 public:
  FrameCache() = default;
  FrameCache(const FrameCache&) = delete;
  FrameCache& operator=(const FrameCache&) = delete;

  // Side-by-side copies of a lone clip's character (benchmarks, crowd previews), at least 1;
  // a .scene shows its characters instead.
  void set_copies(int n);
  int requested_copies() const { return requested_copies_; }

  // Rebuilds the evaluators for `scene` (which must stay in place until the next prepare()):
  // after a load and whenever what the gaze depends on changed. Allocates. Without a usable
  // model the characters still move; gaze_error() then says why.
  void prepare(const Scene& scene);
  // The scene's objects moved or changed size (the same objects, in place): the next
  // evaluate() runs the gaze again (a stateful model from frame 0) without rebuilding.
  void objects_changed();
  // Evaluates scene frame `frame` unless it is the one already shown; `force` evaluates it
  // again anyway (benchmarks). Allocates nothing once the views have been filled once.
  void evaluate(int frame, bool force = false);

  // How many views there are: the scene's characters, or the copies (at least 1).
  int count() const { return static_cast<int>(views_.size()); }
  const scene::FrameView& view(int i) const { return views_[static_cast<std::size_t>(i)]; }
  const std::vector<scene::FrameView>& views() const { return views_; }
  // Where view i stands beside the others: a copy's place in the grid; zero for a scene's
  // characters, whom the scene places itself.
  glm::dvec3 offset(int i) const;
  const std::vector<glm::dvec3>& offsets() const { return offsets_; }
  // Sizes derived from the first character's skeleton.
  const scene::DrawScale& draw_scale() const { return scale_; }
  // Why there is no gaze ("" when the model runs).
  const std::string& gaze_error() const { return gaze_error_; }

 private:
  const Scene* scene_ = nullptr;
  int requested_copies_ = 1;
  std::vector<std::unique_ptr<GazeEvaluator>> gaze_;  // one per copy, or one for a scene
  std::vector<scene::FrameView> views_ = std::vector<scene::FrameView>(1);
  std::vector<glm::dvec3> offsets_;
  scene::DrawScale scale_;
  std::string gaze_error_;
  int shown_frame_ = -1;
};

}  // namespace glance::ui
