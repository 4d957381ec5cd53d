#pragma once
// --infer-gaze and its companion --adjust-head, as augment and plot read them: the gaze is
// inferred from the captured motion and gazed at with the natural model, the head kept as
// captured unless --adjust-head.

#include <string>

#include "args.h"
#include "core/gaze/gaze_params.h"

namespace glance::cli {

// Sets the natural model and its keep_head in `p` from the flags. Empty when they agree, else
// the message (--adjust-head or --out-env without --infer-gaze, --infer-gaze with --batch or
// another --model, --keep-head contradicting the head's choice).
std::string apply_inference_flags(const Args& args, bool batch, GazeParams& p);

}  // namespace glance::cli
