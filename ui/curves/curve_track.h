#pragma once
// One character's gaze over the whole scene timeline, as the curves panel and glance-cli plot
// show it: per scene frame, the turn added to the head, the head's heading and pitch in the
// world before and after the gaze, each eye relative to the head, the blink, and what it
// fixates, plus per target the spans of frames it is fixated. Computed by one run of the
// core's GazeEvaluator from frame 0 (so it is what augment writes), in flat arrays. No FLTK,
// no GL.

#include <atomic>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "core/gaze/gaze_params.h"
#include "core/scene/scene.h"
#include "core/util/error.h"

namespace glance::curves {

// Frames first..last, inclusive (scene frame indices, 0-based).
struct FrameSpan {
  int first = 0;
  int last = 0;
  bool operator==(const FrameSpan&) const = default;
};

// One target row: an environment object or another character.
struct TargetRow {
  std::string name;
  glm::vec4 color{1.0f};           // as the viewport draws it (scene::object_color, bones)
  bool character = false;          // another character's head, not an object
  std::vector<FrameSpan> fixated;  // the frames the gaze is fixated on it, in order
  // The environment's `look` and `ignore` directives naming it, in file order.
  std::vector<FrameSpan> look, ignore;
};

// One gaze shift the inference's detector (core/gaze/infer/shift_detector.h) finds in the
// captured head, in scene frames.
struct ShiftBand {
  FrameSpan frames;        // its onset to where the head has settled
  int peak = 0;            // the frame its speed peaks
  double amplitude = 0.0;  // degrees: the head's direction change on the torso
  std::string target;      // the inferred target it leads to (gaze3), empty when there is none
};

struct CurveTrack {
  int character = -1;   // which character of the scene
  std::string name;     // its name
  int frame_count = 0;  // scene frames
  double fps = 120.0;   // frames per second
  GazeModel model = GazeModel::thesis;
  // Degrees: the eye range. Each eye's yaw lies in [eye_yaw_min[e], eye_yaw_max[e]] and pitch in
  // [eye_pitch_min, eye_pitch_max]: the thesis' +-eye-limit box, or the natural model's
  // --omr-in/out/up/down (the left eye's outward side is positive yaw, the right eye's
  // negative); eye_limit is the largest of them, which scales the eye lanes.
  double eye_limit = 45.0;
  double eye_yaw_min[2] = {-45.0, -45.0}, eye_yaw_max[2] = {45.0, 45.0};
  double eye_pitch_min = -45.0, eye_pitch_max = 45.0;
  std::vector<int> frame_numbers;  // the AMC number of each scene frame
  // Degrees, one entry per scene frame.
  std::vector<double> added_yaw, added_pitch;  // the rotation the gaze adds to the head
  // The head's forward axis in the world: heading about +Y (0 along +Z, positive turning
  // toward +X, unwrapped so that it never jumps by a turn) and pitch above the ground plane.
  // [0] the captured head, [1] the head with the gaze applied.
  std::vector<double> world_yaw[2], world_pitch[2];
  std::vector<double> eye_yaw[2], eye_pitch[2];  // [0] left, [1] right, relative to the head
  std::vector<double> blink;                     // 0 open .. 1 closed (thesis: all 0)
  std::vector<int> target;                       // the fixated target per frame, -1 idle
  std::vector<TargetRow> targets;                // indexed like `target`
  // Where the gaze was inferred from the motion (the environment holds targets named gaze1,
  // gaze2, ...): what the inference saw, recomputed from the captured head with the current
  // parameters. The head's speed on the torso its detector thresholds (deg/s, per frame; empty
  // otherwise), that onset threshold (deg/s), and the shifts it finds, in time order.
  bool inferred = false;
  std::vector<double> shift_speed;
  double onset_velocity = 0.0;
  std::vector<ShiftBand> shifts;

  // Whether it holds frames.
  bool empty() const { return frame_count <= 0; }
  // The value range [lo, hi] of `values` over frames [first, last] (clamped); {0, 0} when empty.
  static void range(const std::vector<double>& values, int first, int last, double& lo, double& hi);
};

// What a long computation reports and obeys, from another thread.
struct CurveProgress {
  std::atomic<int> frames_done{0};     // frames computed so far
  std::atomic<bool> cancelled{false};  // set to stop early
};

// Runs character `character` of `scene` through every scene frame from a reset model and fills
// `out` (its arrays sized once per call). Fails as GazeEvaluator::create() does, or with
// "cancelled" when `progress` was cancelled (out is then incomplete). Characters out of range
// fail too.
Expected<void> compute_curve_track(const Scene& scene, int character, CurveTrack& out,
                                   CurveProgress* progress = nullptr);

// Frames where `target` holds `t`, as spans in order.
std::vector<FrameSpan> spans_of(const std::vector<int>& target, int t);

}  // namespace glance::curves
