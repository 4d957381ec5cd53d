#pragma once
// Evaluates one frame of a scene with given gaze parameters into a FrameView: forward
// kinematics of the captured and of the gaze-modified motion, the gaze result and the
// objects present. The one place the viewer calls the gaze model per frame.

#include <memory>
#include <string>
#include <vector>

#include "core/gaze/gaze_params.h"
#include "core/gaze/gaze_solver.h"
#include "core/gaze/head_frame.h"
#include "ui/scene/frame_view.h"
#include "ui/scene/scene.h"

namespace glance::scene {

class FrameEvaluator {
 public:
  FrameEvaluator() = default;
  // Not movable: the solver keeps a reference to the head frame inside.
  FrameEvaluator(const FrameEvaluator&) = delete;
  FrameEvaluator& operator=(const FrameEvaluator&) = delete;

  // Builds the gaze model for `scene` (which must stay in place until the next prepare())
  // and `params`, and sizes every buffer; call after a load and after the parameters
  // change (allocates). Without a usable head the frames still evaluate, without gaze;
  // gaze_error() then says why.
  void prepare(const Scene& scene, const GazeParams& params);
  // Evaluates clip frame `frame` (0-based, clamped) into `out`, whose buffers are reused:
  // allocates nothing once `out` has been filled once for this scene. Frames in order cost
  // one model step each; a stateful model steps the frames skipped by a forward jump and is
  // replayed from frame 0 after a backward one, so every frame shows what augment_motion()
  // computes for it.
  void evaluate(const Scene& scene, int frame, FrameView& out);

  // Why there is no gaze ("" when the model runs).
  const std::string& gaze_error() const { return gaze_error_; }

 private:
  HeadFrame head_;
  std::unique_ptr<GazeSolver> solver_;
  std::string gaze_error_;
  int last_frame_ = -2;           // for stateful models: reset on any jump
  bool stateful_ = false;         // the model carries state between frames
  std::vector<double> channels_;  // the modified frame
  std::vector<double> replay_;    // scratch frame for replays
};

}  // namespace glance::scene
