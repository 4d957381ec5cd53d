#pragma once
// The evaluation path the viewer and glance-cli render take (GazeEvaluator, then
// character_view / scene_views), wrapped for the scene-builder tests: each evaluator keeps its
// own copy of the scene configured with the parameters under test.

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/evaluate/gaze_evaluator.h"
#include "core/scene/scene.h"
#include "tests/core/evaluate/scene_test_support.h"
#include "ui/scene/frame_views.h"

namespace glance::test {

class ViewEvaluator {
 public:
  // Configures a copy of `scene` with `params` for every character and builds the evaluator;
  // gaze_error() says why when the model cannot run.
  void prepare(const Scene& scene, const GazeParams& params) {
    scene_ = std::make_unique<Scene>(configured(scene, params, scene.options));
    auto g = GazeEvaluator::create(*scene_);
    gaze_.reset();
    error_.clear();
    if (g)
      gaze_ = std::make_unique<GazeEvaluator>(std::move(*g));
    else
      error_ = g.error().str();
  }
  const std::string& gaze_error() const { return error_; }
  const Scene& scene() const { return *scene_; }

  // A lone clip's character at clip frame `frame` (clamped), with the objects present.
  void evaluate(const Scene&, int frame, scene::FrameView& view) {
    const int n = scene_->frame_count();
    frame = n > 0 ? std::clamp(frame, 0, n - 1) : 0;
    if (gaze_) gaze_->evaluate(frame);
    scene::character_view(*scene_, gaze_.get(), 0, frame, view);
    scene::object_views(*scene_, frame, std::span<const scene::FrameView>(&view, 1), view.objects);
  }
  // Every character of a scene at scene frame `frame`.
  void evaluate(const Scene&, int frame, std::vector<scene::FrameView>& views) {
    scene::scene_views(*scene_, gaze_.get(), frame, views);
  }

 private:
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<GazeEvaluator> gaze_;
  std::string error_;
};

}  // namespace glance::test
