#pragma once
// Runs a gaze model over a whole clip: Skeleton + Motion + environment + parameters in, the
// Motion with its head channels rewritten and the per-frame GazeTrack out.

#include "core/gaze/gaze_params.h"
#include "core/gaze/gaze_track.h"
#include "core/io/environment.h"
#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"
#include "core/util/error.h"

namespace glance {

// Steps params.model over every frame of `motion` in order (reset() first), rewriting the
// rotation channels the model turns (thesis: the head bone's; natural: the neck chain's) of
// `motion.values` in place; frames the model leaves idle, and
// every other channel, keep their values, so format_amc() reproduces them byte for byte.
// Buffers are sized once before the loop; the loop allocates nothing. Fails (motion unchanged)
// when the parameters are invalid, the model is not implemented, the head frame cannot be
// derived from `skeleton`, or `objects` was sampled for another number of frames.
Expected<GazeTrack> augment_motion(const Skeleton& skeleton, const EnvironmentTrack& objects,
                                   const GazeParams& params, Motion& motion);

}  // namespace glance
