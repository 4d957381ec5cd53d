#pragma once
// Runs a gaze model for every character of a scene (issue 5). Each character keeps its own
// solver, working in its own ASF space exactly as augment_motion() does for one clip: the
// scene's environment is moved into that space (the inverse of the character's placement), and
// with SceneGazeOptions::character_targets the other characters' heads are added to it as
// attention targets. Results come back in the scene's world coordinates.
//
// Targets of character c, in this order (the index GazeFrame::target and GazeTrack::target
// use, named by SceneGaze::target_names(c)): the environment's objects in file order, then,
// when character_targets is on, every other character in scene order (c itself is never one),
// named after the character. A character target is the eye midpoint of that character's head
// (HeadFrame::eye_mid_offset, from its own parameters) at the same scene frame, by forward
// kinematics of its captured motion (not the gazed one, so that no character depends on
// another's result and each runs alone); it is a sphere of radius one head-bone length of that
// character, present on every scene frame, with the velocity of its path.
//
// Coordinates of the results: fix, eye_centre and eye_dir of every GazeFrame (and so the eye
// CSV's positions) are scene world coordinates, ScenePlacement::to_world of the character's own
// values; head and eye angles are relative to the character's head and do not depend on the
// placement; the gazed channels stay in the character's ASF space, as in its AMC file.
//
// Timeline: scene.h. A character whose clip is shorter than the scene holds its last captured
// frame; the environment it sees goes on (its AMC frame numbers continue one per frame).

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/gaze/gaze_frame.h"
#include "core/gaze/gaze_params.h"
#include "core/gaze/gaze_track.h"
#include "core/gaze/head_frame.h"
#include "core/io/environment.h"
#include "core/io/scene.h"
#include "core/motion/motion.h"
#include "core/util/error.h"

namespace glance {

// What a scene run does beyond each character's gaze parameters.
struct SceneGazeOptions {
  bool character_targets = true;  // other characters' heads are attention targets
};

// The per-frame form, for the viewer: one solver per character, stepped frame by frame.
class SceneGaze {
 public:
  // Builds, with `params[c]` for character c, every character's head frame, solver and target
  // buffers, the environment sampled in the world and every head's world path (all the
  // allocation happens here). Keeps references into `scene`, which must outlive
  // the SceneGaze and keep its characters in place. Fails, naming the character, when the
  // parameter count is not the character count, a character's parameters are invalid, its model
  // is not implemented, its head frame cannot be derived, or its clip has no frames.
  static Expected<SceneGaze> create(const Scene& scene, const std::vector<GazeParams>& params,
                                    const SceneGazeOptions& options = {});
  // The same parameters for every character.
  static Expected<SceneGaze> create(const Scene& scene, const GazeParams& params,
                                    const SceneGazeOptions& options = {});

  SceneGaze(SceneGaze&&) noexcept;
  SceneGaze& operator=(SceneGaze&&) noexcept;
  ~SceneGaze();

  int character_count() const { return static_cast<int>(characters_.size()); }
  // The scene's frame count (its longest clip).
  int frame_count() const { return frame_count_; }
  // The clip frame character c shows at scene frame `frame`: min(frame, its frame count - 1).
  int clip_frame(int c, int frame) const;

  // Forgets every solver's state (call before frame 0 and after a jump: stateful models must
  // then be stepped in order).
  void reset();
  // Steps every character at scene frame `frame` (0 <= frame < frame_count()): copies its
  // channels of clip_frame(c, frame) from the scene's motion into channels(c), lets its model
  // rewrite the head there (the neck chain too, natural model), and fills gaze(c) in world
  // coordinates. Allocates nothing.
  void step(int frame);
  // Steps character c alone at scene frame `frame` on `channels`, which the caller filled with
  // its captured values of clip_frame(c, frame); `out` in world coordinates. Characters are
  // independent, so each may be stepped through its frames on its own (augment_scene() does).
  // Allocates nothing.
  void step_character(int c, int frame, double* channels, GazeFrame& out);

  // Character c's result of the last step(): world coordinates.
  const GazeFrame& gaze(int c) const;
  // Character c's channel values after the last step() (its ASF space; gaze applied).
  const double* channels(int c) const;
  // Character c's targets as its model saw them at the last step (or step_character()), in
  // its own ASF space, objects as listed above.
  const EnvironmentFrame& targets(int c) const;
  // The names of character c's targets (indexed by GazeFrame::target).
  const std::vector<std::string>& target_names(int c) const;
  // Character c's head frame and parameters.
  const HeadFrame& head(int c) const;
  const GazeParams& params(int c) const;

 private:
  struct Character;
  SceneGaze() = default;

  const Scene* scene_ = nullptr;
  int frame_count_ = 0;
  std::vector<std::unique_ptr<Character>> characters_;
  // The environment in the world, sampled once per distinct (frame numbers, fps) of the
  // characters (usually once for the whole scene): frame_count() frames.
  std::vector<EnvironmentTrack> worlds_;
  // Per character (when character_targets): its eye midpoint in the world at every scene
  // frame, and the path's change per frame (central difference; times fps gives a velocity).
  std::vector<std::vector<glm::dvec3>> head_path_, head_step_;
};

// One character's result of augment_scene().
struct SceneCharacterGaze {
  std::string name;                       // the character's name
  Motion motion;                          // its clip with the gaze applied (AMC-writable)
  GazeTrack track;                        // one entry per clip frame, world coordinates
  std::vector<std::string> target_names;  // names of GazeTrack::target (format_eye_csv)
};

// One character's result of augment_scene_in_place(): the gaze without a copy of the motion.
struct SceneCharacterTrack {
  GazeTrack track;                        // one entry per clip frame, world coordinates
  std::vector<std::string> target_names;  // names of GazeTrack::target (format_eye_csv)
};

// Batch: runs every character over every frame of its own clip (reset() first, frames in
// order), with `params[c]` for character c; one result per character, in scene order. The
// scene is not changed. Fails as SceneGaze::create() does (nothing is returned then).
Expected<std::vector<SceneCharacterGaze>> augment_scene(const Scene& scene,
                                                        const std::vector<GazeParams>& params,
                                                        const SceneGazeOptions& options = {});
// The same parameters for every character.
Expected<std::vector<SceneCharacterGaze>> augment_scene(const Scene& scene,
                                                        const GazeParams& params,
                                                        const SceneGazeOptions& options = {});

// Batch, rewriting each character's motion in `scene` instead of copying it (no allocation
// beyond SceneGaze::create() and the tracks: the fast form for glance-cli and benchmarks).
// Character targets still come from the captured motions, read before any is rewritten. Fails
// as SceneGaze::create() does, with `scene` unchanged.
Expected<std::vector<SceneCharacterTrack>> augment_scene_in_place(
    Scene& scene, const std::vector<GazeParams>& params, const SceneGazeOptions& options = {});
// The same parameters for every character.
Expected<std::vector<SceneCharacterTrack>> augment_scene_in_place(
    Scene& scene, const GazeParams& params, const SceneGazeOptions& options = {});

}  // namespace glance
