#pragma once
// The one evaluator: steps every character's gaze model over a scene, frame by frame. The
// viewer, glance-cli render and glance-cli augment (clip and scene) all run the gaze through it.
//
// Each character keeps its own solver, working in its own ASF space: the scene's objects are
// moved into that space (the inverse of the character's placement), and with
// SceneOptions::character_targets the other characters' heads are added as attention targets.
// Results come back in the scene's world coordinates.
//
// Targets of character c, in this order (the index GazeFrame::target and GazeTrack::target
// use, named by target_names(c)): the environment's objects in file order, then, when
// character_targets is on, every other character in scene order (c itself is never one),
// named after the character. A character target is the eye midpoint of that character's head
// (HeadFrame::eye_mid_offset, from its own parameters) at the same scene frame, by forward
// kinematics of its captured motion (not the gazed one, so that no character depends on
// another's result and each runs alone); it is a sphere of radius one head-bone length of that
// character, present on every scene frame, with the velocity of its path.
//
// Directives of the environment (look / ignore / priority, environment.h) apply to the targets
// they name, objects or characters alike, through EnvironmentFrame's priority, ignored and look
// fields; AMC frame ranges are matched against the scene's frame numbers.
//
// Coordinates of the results: fix, eye_centre and eye_dir of every GazeFrame (and so the eye
// CSV's positions) are scene world coordinates; head and eye angles are relative to the
// character's head; the gazed channels stay in the character's ASF space, as in its AMC file.
//
// Timeline: scene.h. A character whose clip is shorter than the scene holds its last captured
// frame; the objects it sees go on.

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/gaze/gaze_frame.h"
#include "core/gaze/gaze_params.h"
#include "core/gaze/head_frame.h"
#include "core/kinematics/pose.h"
#include "core/scene/scene.h"
#include "core/util/error.h"

namespace glance {

class GazeSolver;

class GazeEvaluator {
 public:
  // Builds every character's head frame, solver and target buffers from its own parameters
  // (with the scene's frame rate) and every head's world path (all the allocation happens
  // here). Keeps references into `scene`, which must outlive the evaluator and keep its
  // characters, motions and objects in place. Fails when a character's parameters are invalid,
  // its model is not implemented or its head frame cannot be derived; in a .scene the error
  // names the scene file and the character's line, and a character whose clip has no frames
  // fails too.
  static Expected<GazeEvaluator> create(const Scene& scene);

  GazeEvaluator(GazeEvaluator&&) noexcept;
  GazeEvaluator& operator=(GazeEvaluator&&) noexcept;
  ~GazeEvaluator();

  int character_count() const { return static_cast<int>(characters_.size()); }
  // The scene's frame count (its longest clip).
  int frame_count() const { return frame_count_; }
  // The clip frame character c shows at scene frame `frame`: min(frame, its frame count - 1).
  int clip_frame(int c, int frame) const;

  // Evaluates scene frame `frame` (clamped to the scene) for every character, so that gaze(c)
  // and channels(c) are what a run from frame 0 computes for it: frames in order cost one step
  // each. A stateful model keeps a copy of its state every kCheckpointFrames frames it passes
  // (GazeSolver::clone): a jump back, or forward over frames passed before, steps from the
  // nearest copy at most kCheckpointFrames - 1 frames; a jump beyond the frames passed steps
  // those it skips. Allocates nothing in order; a seek copies one state, passing a checkpoint
  // frame the first time keeps one, and a long seek of several characters starts threads
  // (kSideBySideFrames).
  void evaluate(int frame);
  static constexpr int kCheckpointFrames = 256;
  // A seek that steps at least this many frames of a scene of several characters steps each
  // character through them on its own core (the same states and checkpoints, bit for bit).
  static constexpr int kSideBySideFrames = 16;
  // The scene frame of the last evaluate(), or -1.
  int frame() const { return last_frame_; }

  // Forgets every solver's state and the checkpoints (before stepping a character through its
  // frames by hand; after the objects moved).
  void reset();
  // Whether evaluate() keeps checkpoints (off by default: augment and other runs in order
  // never seek, and stepping them allocates nothing). The viewer turns it on; then passing a
  // checkpoint frame the first time copies every solver's state (an allocation every
  // kCheckpointFrames frames, once).
  void keep_checkpoints(bool on);
  // How many checkpoints evaluate() keeps now (tests).
  int checkpoint_count() const { return static_cast<int>(checkpoints_.size()); }
  // Steps character c alone at scene frame `frame` on `channels`, which the caller filled with
  // its captured values of clip_frame(c, frame); `out` in world coordinates. Characters are
  // independent, so each may be stepped through its frames on its own (augment does).
  // Allocates nothing.
  void step_character(int c, int frame, double* channels, GazeFrame& out) {
    step_character(c, frame, channels, nullptr, out);
  }
  // The same, with the captured head chain of those values already posed (`captured`: see
  // GazeSolver::step_posed; null: the model poses it). Bit for bit the same result.
  void step_character(int c, int frame, double* channels, const BonePose* captured, GazeFrame& out);

  // Character c's result of the last evaluate(): world coordinates.
  const GazeFrame& gaze(int c) const;
  // Character c's channel values after the last evaluate() (its ASF space; gaze applied).
  const double* channels(int c) const;
  // Character c's targets as its model saw them at the last step, in its own ASF space.
  const EnvironmentFrame& targets(int c) const;
  // The names of character c's targets (indexed by GazeFrame::target).
  const std::vector<std::string>& target_names(int c) const;
  // Character c's head frame and parameters.
  const HeadFrame& head(int c) const;
  const GazeParams& params(int c) const;

 private:
  struct Character;
  GazeEvaluator() = default;
  // Steps character c at scene frame `frame` from its captured values (none without frames).
  void step_captured(int c, int frame);
  // Steps every character at scene frame `frame` from its captured values.
  void step_all(int frame);
  // Brings the stateful solvers to the state before scene frame `frame` from the nearest
  // state known: the last frame evaluated, a checkpoint, or frame 0.
  void seek(int frame);
  // Whether stepping `frame` keeps a checkpoint first, `kept` checkpoints being kept so far:
  // when it is the next checkpoint frame.
  bool checkpoint_due(int frame, std::size_t kept) const;
  // step_all(), first keeping a checkpoint when `frame` is the next checkpoint frame.
  void advance(int frame);

  const Scene* scene_ = nullptr;
  int frame_count_ = 0;
  bool stateful_ = false;  // some model carries state between frames
  int last_frame_ = -1;
  std::vector<std::unique_ptr<Character>> characters_;
  // checkpoints_[k]: every character's solver state before scene frame k * kCheckpointFrames,
  // one copy per character in character order; always the frames 0, K, 2K, ... passed so far.
  std::vector<std::vector<std::unique_ptr<GazeSolver>>> checkpoints_;
  bool checkpointable_ = false;  // every solver can be copied
  bool keep_checkpoints_ = false;
  // Per character (when character_targets): its eye midpoint in the world at every scene
  // frame, and the path's change per frame (central difference; times fps gives a velocity).
  std::vector<std::vector<glm::dvec3>> head_path_, head_step_;
};

}  // namespace glance
