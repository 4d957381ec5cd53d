#include "core/gaze/solver_factory.h"

#include "core/gaze/natural/natural_model.h"
#include "core/gaze/thesis_model.h"

namespace glance {

Expected<std::unique_ptr<GazeSolver>> make_gaze_solver(const Skeleton& skeleton,
                                                       const HeadFrame& head,
                                                       const GazeParams& params,
                                                       double angle_scale) {
  if (std::string bad = validate_params(params); !bad.empty()) return Error{"", 0, bad};
  switch (params.model) {
    case GazeModel::thesis:
      return std::unique_ptr<GazeSolver>(
          std::make_unique<ThesisSolver>(skeleton, head, params, angle_scale));
    case GazeModel::natural:
      return std::unique_ptr<GazeSolver>(
          std::make_unique<NaturalSolver>(skeleton, head, params, angle_scale));
  }
  return Error{
      "", 0,
      "gaze model '" + std::string(gaze_model_name(params.model)) + "' is not implemented yet"};
}

}  // namespace glance
