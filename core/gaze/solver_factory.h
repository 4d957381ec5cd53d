#pragma once
// Builds the solver of the model params.model names; the one place that lists the models.

#include <memory>

#include "core/gaze/gaze_params.h"
#include "core/gaze/gaze_solver.h"
#include "core/gaze/head_frame.h"
#include "core/kinematics/skeleton.h"
#include "core/util/error.h"

namespace glance {

// A solver for `params.model` (references `skeleton`, which must outlive it). Fails
// when the model is not implemented in this build or the parameters are invalid.
Expected<std::unique_ptr<GazeSolver>> make_gaze_solver(const Skeleton& skeleton,
                                                       const HeadFrame& head,
                                                       const GazeParams& params,
                                                       double angle_scale);

}  // namespace glance
