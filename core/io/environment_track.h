#pragma once
// Samples an Environment at a clip's frames: the flat runtime form the gaze models read.

#include <vector>

#include "core/io/environment.h"

namespace glance {

// Samples every object at each clip frame (`frame_numbers`: the AMC number of each clip frame).
// An object is present from its first to its last listed frame (inclusive); in between, position
// and radius are interpolated linearly between the surrounding keys. Velocity is the change of
// position over time at `fps` frames per second, measured on the clip frames where the object is
// present: a central difference (p[f+1] - p[f-1]) / (t[f+1] - t[f-1]) inside, a one-sided
// difference at its first and last present frame, zero when it is present on one frame only.
// t is the AMC frame number / fps, so gaps in the numbering are honoured. Never fails.
EnvironmentTrack sample_environment(const Environment& env, const std::vector<int>& frame_numbers,
                                    double fps);

// A track with no objects for `frame_count` frames (the "no --env" case).
EnvironmentTrack empty_environment_track(int frame_count);

}  // namespace glance
