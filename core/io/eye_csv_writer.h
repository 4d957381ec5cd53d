#pragma once
// Writes a GazeTrack as the eye CSV: one header line, then one row per clip frame.
//   frame,state,target,fix_x,fix_y,fix_z,head_yaw,head_pitch,l_yaw,l_pitch,r_yaw,r_pitch,
//   l_x,l_y,l_z,l_dx,l_dy,l_dz,r_x,r_y,r_z,r_dx,r_dy,r_dz
// frame: the AMC frame number; state: idle | fixated; target: the object's name or '-';
// angles in degrees (yaw positive toward the character's left, pitch positive upward);
// positions in world ASF units; every number fixed-point with 6 decimals ("-0.000000" is
// written as "0.000000"). Lines end in '\n'. Later models append columns, never reorder these.

#include <string>
#include <vector>

#include "core/gaze/gaze_params.h"
#include "core/gaze/gaze_track.h"
#include "core/io/file_io.h"

namespace glance {

// The header line, without its line ending.
extern const char* const kEyeCsvHeader;

// Formats `track`; `frame_numbers` are the clip's AMC frame numbers (one per track frame) and
// `names` the environment's object names (indexed by GazeTrack::target). Names holding a comma,
// quote or line break are quoted as RFC 4180 says. `with_blink` (the natural model) appends the
// columns "blink", "lid_l" and "lid_r": GazeTrack::blink and each upper lid's closure
// (GazeTrack::lid), 0 open .. 1 closed, 6 decimals like the others.
std::string format_eye_csv(const GazeTrack& track, const std::vector<int>& frame_numbers,
                           const std::vector<std::string>& names, bool with_blink = false);
// The same text as a file content made a few thousand rows at a time as it is written (a
// long clip's eye file is never all in memory); `track`, `frame_numbers` and `names` must
// outlive it.
// With `ready`, each stretch of rows is made once ready() says its frames are final, a few
// hundred rows at a time (the file follows a gaze run closely).
FileContent eye_csv_content(const GazeTrack& track, const std::vector<int>& frame_numbers,
                            const std::vector<std::string>& names, bool with_blink = false,
                            FramesReady ready = {});

// Whether the eye file of `model` carries the blink and lid columns (the natural model's; the
// thesis' columns stay exactly as they are). The one place the CLI, scenes and viewer exports ask.
inline bool eye_csv_has_blink(GazeModel model) { return model == GazeModel::natural; }

}  // namespace glance
