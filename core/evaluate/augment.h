#pragma once
// Runs the gaze over whole clips: every character of a scene through every frame of its own
// clip, with the one evaluator (gaze_evaluator.h). The results are what the output formats
// write (core/output): each character's gazed motion and its gaze track.

#include <memory>
#include <string>
#include <vector>

#include "core/evaluate/gaze_progress.h"
#include "core/gaze/gaze_params.h"
#include "core/gaze/gaze_track.h"
#include "core/io/environment.h"
#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"
#include "core/scene/scene.h"
#include "core/util/error.h"

namespace glance {

// One character's gaze over its whole clip.
struct CharacterGaze {
  GazeTrack track;                        // one entry per clip frame, world coordinates
  std::vector<std::string> target_names;  // names of GazeTrack::target (format_eye_csv)
};

// One character's result of augment_scene(): its gaze and a copy of its motion, gazed.
struct SceneCharacterGaze : CharacterGaze {
  std::string name;  // the character's name
  Motion motion;     // its clip with the gaze applied (AMC-writable)
};

// Runs every character over every frame of its own clip (frames in order, from a reset
// model), rewriting the rotation channels each model turns (thesis: the head bone's; natural:
// the neck chain's) of a copy of its motion; every other channel keeps its value, so the AMC
// writer reproduces it byte for byte. The scene is not changed; the characters run side by
// side, as SceneGazeRun::run() does. Fails as GazeEvaluator::create() does.
Expected<std::vector<SceneCharacterGaze>> augment_scene(const Scene& scene);

// The same, rewriting each character's motion in `scene` instead of copying it (no allocation
// beyond the evaluator and the tracks: the fast form for glance-cli and benchmarks). Character
// targets still come from the captured motions, read before any is rewritten. Fails as
// GazeEvaluator::create() does, with `scene` unchanged.
Expected<std::vector<CharacterGaze>> augment_scene_in_place(Scene& scene);

// augment_scene_in_place() in two steps, so that a scene's outputs can be made on other
// threads while the gaze runs (core/evaluate/gaze_progress.h): create() names every target,
// sizes every track and keeps the values as read that the gaze changes; run() then steps every
// character through its clip, publishing each character's frames as they are done.
// Characters run side by side on the machine's cores (parallel_for(), so a thread's
// ParallelForCap applies): a character's results are the same bits as a run of it alone.
class SceneGazeRun {
 public:
  // Fails as GazeEvaluator::create() does, with `scene` unchanged. `scene` must outlive the
  // run.
  static Expected<SceneGazeRun> create(Scene& scene);
  SceneGazeRun(SceneGazeRun&&) noexcept;
  SceneGazeRun& operator=(SceneGazeRun&&) noexcept;
  ~SceneGazeRun();

  // The results, complete once run() returns; a character's frames published to run()'s
  // progress are final already.
  const std::vector<CharacterGaze>& results() const { return results_; }
  std::vector<CharacterGaze>& results() { return results_; }
  // Each character's frame count, as GazeProgress takes them.
  std::vector<int> frame_counts() const;
  // Runs once. With `progress`, publishes every character's frames as they are done.
  void run(GazeProgress* progress = nullptr);

 private:
  struct Impl;
  explicit SceneGazeRun(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  std::vector<CharacterGaze> results_;
};

// One clip, as a one-character scene at the identity placement: `objects` (sampled at the
// clip's frames) and `params`; rewrites `motion` in place. Fails as GazeEvaluator::create()
// does (motion unchanged).
Expected<GazeTrack> augment_motion(const Skeleton& skeleton, const EnvironmentTrack& objects,
                                   const GazeParams& params, Motion& motion);

}  // namespace glance
