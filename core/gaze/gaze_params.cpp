#include "core/gaze/gaze_params.h"

#include <cmath>

#include "core/gaze/thesis_params.h"

namespace glance {

std::optional<GazeModel> parse_gaze_model(std::string_view word) {
  if (word == "thesis") return GazeModel::thesis;
  if (word == "natural") return GazeModel::natural;
  return std::nullopt;
}

std::string_view gaze_model_name(GazeModel model) {
  return model == GazeModel::thesis ? "thesis" : "natural";
}

std::string validate_params(const GazeParams& p) {
  for (const ThesisParamInfo& row : thesis_param_table())
    if (!thesis_param_valid(row, p.*row.member)) return thesis_param_range_message(row);
  auto finite = [](double v) { return std::isfinite(v); };
  if (!(p.size_ref > 0.0) || !(p.dist_ref > 0.0) || !(p.speed_ref > 0.0))
    return "reference scales must be > 0";
  if (!finite(p.eye_up) || !finite(p.eye_forward) || !finite(p.eye_half_spacing) ||
      !(p.idle_distance > 0.0))
    return "eye placement must be finite and the idle distance > 0";
  if (std::string bad = validate_natural_params(p.natural); !bad.empty()) return bad;
  return {};
}

}  // namespace glance
