#include "core/gaze/gaze_params.h"

#include <cmath>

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
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(p.k) || p.k < 0.0 || p.k > 1.0) return "--k must lie in [0, 1]";
  if (!finite(p.k1) || p.k1 < 0.0) return "--k1 must be >= 0";
  if (!finite(p.k2) || p.k2 < 0.0) return "--k2 must be >= 0";
  if (!finite(p.k3) || p.k3 < 0.0) return "--k3 must be >= 0";
  if (!finite(p.fov_h) || p.fov_h < 0.0 || p.fov_h > 180.0)
    return "--fov-h must lie in [0, 180] degrees";
  if (!finite(p.fov_v) || p.fov_v < 0.0 || p.fov_v > 90.0)
    return "--fov-v must lie in [0, 90] degrees";
  if (!finite(p.eye_limit) || p.eye_limit < 0.0 || p.eye_limit > 90.0)
    return "--eye-limit must lie in [0, 90] degrees";
  if (!finite(p.fps) || p.fps <= 0.0) return "--fps must be > 0";
  if (!(p.size_ref > 0.0) || !(p.dist_ref > 0.0) || !(p.speed_ref > 0.0))
    return "reference scales must be > 0";
  if (!finite(p.eye_up) || !finite(p.eye_forward) || !finite(p.eye_half_spacing) ||
      !(p.idle_distance > 0.0))
    return "eye placement must be finite and the idle distance > 0";
  if (std::string bad = validate_natural_params(p.natural); !bad.empty()) return bad;
  return {};
}

}  // namespace glance
