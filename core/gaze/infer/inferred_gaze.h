#pragma once
// Gaze inferred from a character's captured motion, with no environment set up: the shifts of
// its head (shift_detector.h), and after each one a fixation on a target placed along the
// head's forward ray (target_placement.h). The targets become environment objects named gaze1,
// gaze2, ... in time order, each static and present over its fixation's frames only, so that an
// animator can move or delete them like any object and the natural model gazes at them.

#include <string>
#include <vector>

#include "core/gaze/infer/head_signal.h"
#include "core/gaze/infer/shift_detector.h"
#include "core/gaze/infer/target_placement.h"
#include "core/io/environment.h"
#include "core/scene/scene.h"
#include "core/util/error.h"

namespace glance {

// One inferred fixation. Frames are clip frame indices of the character.
struct InferredFixation {
  std::string name;  // gaze1, gaze2, ...
  GazeShift shift;   // the head's shift into it
  // The frames the target exists and is looked at: from the eyes' saccade onset (head_latency
  // before the head's onset, as the eyes lead the head) to the frame before the next
  // fixation's first frame, or the clip's last frame; earlier where, after the shift, the
  // captured body carries the head so far from the target that both eyes can no longer point
  // at it (the last frame they can; never shorter than infer_min_fixation).
  int first = 0;
  int last = 0;
  PlacedTarget target;     // world (scene) coordinates
  double radius = 0.0;     // one head length
  std::string snapped_to;  // the environment object it snapped to, or empty
};

struct InferredGaze {
  HeadSignal signal;                        // the head signal the shifts were found in
  std::vector<InferredFixation> fixations;  // in time order
  GroundPlane ground;                       // in the character's ASF space
};

// The name of the n-th inferred target (1-based): "gaze<n>".
std::string inferred_target_name(int n);

// Infers the gaze of one clip from its captured motion with `params` (the natural model's
// infer_* thresholds and infer_snap, its head_latency, params.fps); snap candidates are
// `objects` (in the skeleton's ASF space, at the clip's frames; may be empty). Target positions
// come back in ASF space. Fails when the head frame cannot be derived or the clip is empty.
Expected<InferredGaze> infer_gaze(const Skeleton& skeleton, const Motion& motion,
                                  const GazeParams& params, const EnvironmentTrack& objects);

// The same for character c of `scene` (its objects sampled), target positions in the world.
// Fails as infer_gaze() does, or when the character has no captured motion.
Expected<InferredGaze> infer_character_gaze(const Scene& scene, int c);

// Adds each fixation of `gaze` to `env` as an object: two keys at the AMC frame numbers of its
// first and last frames (`frame_numbers`, index = clip frame), same position, radius as
// inferred; and a `look <first> <last> <name> [<who>]` directive over the same frames, so that
// the gaze goes to it on its first frame whatever the model's dwell or blinks (`who`: in a
// .scene, the character whose gaze it is, so that the line directs no one else's; empty for a
// lone clip). Fails, changing nothing, when `env` already has an object of one of those names
// (message with the object's line).
Expected<void> add_inferred_targets(Environment& env, const InferredGaze& gaze,
                                    const std::vector<int>& frame_numbers, const std::string& who);

}  // namespace glance
