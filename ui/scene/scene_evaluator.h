#pragma once
// Evaluates one frame of a multi-character scene (a .scene file) into one FrameView per
// character, in world coordinates: the core SceneGaze steps every character's gaze model
// (characters are each other's targets), forward kinematics runs in each character's ASF
// space and the placement moves the result into the world.

#include <memory>
#include <string>
#include <vector>

#include "core/augment/scene_augment.h"
#include "core/gaze/gaze_params.h"
#include "ui/scene/frame_view.h"
#include "ui/scene/scene.h"

namespace glance::scene {

class SceneEvaluator {
 public:
  // Builds the SceneGaze for `scene.world` (which must stay in place until the next
  // prepare()) with `params` for every character; allocates. Without gaze (gaze_error()
  // says why) the characters still move.
  void prepare(const Scene& scene, const GazeParams& params);
  // The same with `params[c]` for character c (one per character); `options` say whether
  // the characters are each other's targets.
  void prepare(const Scene& scene, const std::vector<GazeParams>& params,
               const SceneGazeOptions& options = {});
  // Evaluates scene frame `frame` (clamped) into `views`, resized to one per character;
  // objects go into views[0] only. Frames in order cost one step; a stateful model steps
  // the frames a forward jump skips and replays from frame 0 after a backward one, as
  // augment_scene() runs it.
  void evaluate(const Scene& scene, int frame, std::vector<FrameView>& views);

  const std::string& gaze_error() const { return gaze_error_; }

 private:
  std::unique_ptr<SceneGaze> gaze_;
  std::string gaze_error_;
  bool stateful_ = false;
  int last_frame_ = -2;
};

}  // namespace glance::scene
