#pragma once
// The interface every gaze model implements, so that augment, the viewer and the benchmark run
// any model the same way. A solver belongs to one character (skeleton + head frame) and may keep
// state between frames (the thesis model keeps none; a "natural" model with saccades and head
// lag would); frames must then be stepped in order after reset().

#include <memory>

#include "core/gaze/gaze_frame.h"
#include "core/io/environment.h"
#include "core/kinematics/pose.h"

namespace glance {

class GazeSolver {
 public:
  virtual ~GazeSolver() = default;
  // Forgets any state carried between frames (call before frame 0 or after a jump).
  virtual void reset() = 0;
  // Runs the model on one frame. `channels` holds the frame's captured AMC values; the solver
  // rewrites the rotation channels it turns in place (the head bone's for the thesis model, the
  // neck chain's -- lowerneck, upperneck, head -- for the natural one) and leaves every other value
  // alone. Allocates nothing.
  void step(double* channels, const EnvironmentFrame& objects, GazeFrame& out) {
    step_posed(channels, nullptr, objects, out);
  }
  // The same, with the captured head chain already posed when `captured` is not null:
  // `captured[k]` is the pose of bone HeadFrame::chain[k] on `channels`, as compute_chain_pose()
  // makes it (to the bit), so that a whole-clip run poses that chain eight frames at a time
  // (ChainBatchPoser). Null: the model poses it. The same result either way, bit for bit.
  virtual void step_posed(double* channels, const BonePose* captured,
                          const EnvironmentFrame& objects, GazeFrame& out) = 0;
  // A copy carrying this solver's state between frames, stepping on exactly as this one would:
  // the viewer keeps copies along a long clip, so that a seek steps from the nearest one
  // instead of from frame 0. Null for a model that cannot be copied (seeks then replay).
  // Allocates.
  virtual std::unique_ptr<GazeSolver> clone() const { return nullptr; }
};

}  // namespace glance
