#pragma once
// Samples an Environment at a clip's frames: the flat runtime form the gaze models read.

#include <vector>

#include "core/io/environment.h"

namespace glance {

// Samples every object at each clip frame (`frame_numbers`: the AMC number of each clip frame).
// An object with one key is static: present on every frame at that key, velocity zero. One
// with more is present from its first to its last listed frame (inclusive); in between,
// position and radius are interpolated linearly between the surrounding keys. Velocity is the
// change of position over time at `fps` frames per second, measured on the clip frames where
// the object is present: a central difference (p[f+1] - p[f-1]) / (t[f+1] - t[f-1]) inside, a
// one-sided difference at its first and last present frame, zero when it is present on one
// frame only.
// t is the AMC frame number / fps, so gaps in the numbering are honoured. Never fails.
// Objects carried by a bone need the skeletons: they get their row (names included) but are
// left absent here; sample_scene_environment() (core/scene) fills them.
EnvironmentTrack sample_environment(const Environment& env, const std::vector<int>& frame_numbers,
                                    double fps);

// Samples keyed object `o` of `env` into its row of `track`, which sample_environment() sized
// for `env` (no allocation); an attached object's row is cleared (absent).
void sample_environment_object(const Environment& env, int o, const std::vector<int>& frame_numbers,
                               double fps, EnvironmentTrack& track);

// Fills the velocity of object `o` from its positions and presence, as described above.
void fill_object_velocity(EnvironmentTrack& track, int o, const std::vector<int>& frame_numbers,
                          double fps);

// A track with no objects for `frame_count` frames (the "no --env" case).
EnvironmentTrack empty_environment_track(int frame_count);

}  // namespace glance
