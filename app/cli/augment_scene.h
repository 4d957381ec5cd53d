#pragma once
// glance-cli augment --scene: the scene form of the augment command (issue 5).

#include "args.h"
#include "core/gaze/gaze_params.h"

namespace glance::cli {

// Runs `augment --scene S --out-dir D` with the parsed gaze parameters `params`: writes
// D/<character>.amc and D/<character>-eyes.csv for every character. Returns the exit status
// (0 done, 1 a write failed, 2 bad usage or bad input).
int run_augment_scene(const Args& args, const GazeParams& params);

}  // namespace glance::cli
