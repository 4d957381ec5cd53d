#pragma once
// The actor's gaze shifts in a HeadSignal (head_signal.h), after Pejsa et al. 2016: a shift
// starts where the head's angular speed and acceleration on the torso rise significantly (both
// above their onset thresholds), its onset walked back to where the head was last settled
// (speed at or below the settle threshold, or a local minimum of speed); it ends when the head
// has settled again, or later while the torso carries the gaze on in the same direction (torso
// recruitment: the carried direction still turning away from the onset's, faster than the
// settle speed, with the head not starting anew). Its amplitude is the carried direction's
// change (head on torso plus the torso's own rotation), so that a torso turning with the head
// adds to the shift and one turning under a head that holds its target (the head counter-
// rotating on the torso) cancels it; a body turn with the head still on the torso starts none.
// Two shifts with a pause shorter than the minimum fixation between them are one shift. A shift
// smaller than the minimum amplitude or shorter than the minimum duration is dropped. Every
// threshold is a natural-model parameter (infer_*, natural_params.h).

#include <vector>

#include "core/gaze/infer/head_signal.h"
#include "core/gaze/natural/natural_params.h"

namespace glance {

// One detected shift; frames are clip frame indices.
struct GazeShift {
  int onset = 0;           // the head starts to move
  int peak = 0;            // its speed peaks
  int end = 0;             // it has settled
  double amplitude = 0.0;  // radians, the carried direction's change from onset to end
};

// The shifts of `signal`, in time order, into `out` (cleared first; allocates only to grow).
void detect_shifts(const HeadSignal& signal, const NaturalParams& params,
                   std::vector<GazeShift>& out);

// The angle between the signal's carried directions (head on torso and the torso's share) at
// frames a and b, radians.
double signal_angle(const HeadSignal& signal, int a, int b);

}  // namespace glance
