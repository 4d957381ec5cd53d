#pragma once
// The gaze flags that augment and render share (--k --k1 --k2 --k3 --fov-h --fov-v
// --eye-limit --fps --model --head-forward --head-up and every natural-model flag), read
// into one GazeParams in one place so the two commands can never disagree.

#include <set>
#include <string>

#include "args.h"
#include "core/gaze/gaze_params.h"

namespace glance::cli {

// Adds the gaze option names to `options` (for Args' constructor).
void add_gaze_options(std::set<std::string>& options);
// Reads the gaze flags of `args` into `params` (defaults for absent ones) and validates them;
// false with `error` set on a malformed or out-of-range value.
bool read_gaze_params(Args& args, GazeParams& params, std::string& error);
// "+x" / "-z" / "x" or "a,b,c" into a non-zero vector; false for anything else.
bool parse_axis(const std::string& text, glm::dvec3& out);

}  // namespace glance::cli
