#pragma once
// The parameters of a gaze model, in one plain struct that both glance-cli's flags and the
// viewer's sliders fill. Angles are in degrees here (as the user types them); the models
// convert once when they are built.

#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "core/gaze/natural/natural_params.h"

namespace glance {

// Which gaze model runs. Each model lives in its own file under core/gaze/.
enum class GazeModel { thesis, natural };

// Parses "thesis" / "natural"; nullopt for anything else.
std::optional<GazeModel> parse_gaze_model(std::string_view word);
// The spelling parse_gaze_model() accepts.
std::string_view gaze_model_name(GazeModel model);

// Parameters of the thesis model (chapters 2-3), with the defaults of README. A later model keeps
// its own parameters in its own struct (e.g. NaturalParams in natural_params.h) held as a member
// here, so that one struct still carries everything the flags and sliders set, and the thesis
// fields below keep their meaning. The fields the user sets (k .. fps) are described, with their
// flags, ranges and sliders, by thesis_param_table() (thesis_params.h).
struct GazeParams {
  GazeModel model = GazeModel::thesis;

  double k = 0.5;   // fraction of the gaze shift the head takes (eq. 3.2), in [0, 1]
  double k1 = 1.0;  // weight of the size term m (eq. 2.1)
  double k2 = 1.0;  // weight of the nearness term d
  double k3 = 1.0;  // weight of the speed term v

  double fov_h = 100.0;     // half field of view left/right of the head's forward axis, degrees
  double fov_v = 60.0;      // half field of view up/down, degrees
  double eye_limit = 45.0;  // each eye's yaw and pitch relative to the head are clamped to +-this
  double fps = 120.0;       // clip frame rate, for object velocities

  // Reference scales of the attention terms, in head-bone lengths (per second for speed), so
  // that they mean the same in any ASF length unit: m = r / (r + size_ref), d = dist_ref /
  // (dist + dist_ref), v = s / (s + speed_ref); each lies in [0, 1) and is strictly monotone.
  double size_ref = 1.0;    // an object of radius one head length scores m = 0.5
  double dist_ref = 10.0;   // an object ten head lengths away scores d = 0.5
  double speed_ref = 10.0;  // an object moving ten head lengths per second scores v = 0.5

  // Where the eyes sit in the head's frame, as fractions of the head bone's length, measured
  // from the head bone's start (the top of the neck): up along the head's up axis, forward
  // along its forward axis, and half the distance between the eyes along its left axis.
  double eye_up = 0.75;
  double eye_forward = 0.55;
  double eye_half_spacing = 0.35;
  // Idle: the fixation point lies this many head lengths straight ahead of the eye midpoint.
  double idle_distance = 30.0;

  // Overrides of the head's axes in its local frame (zero vector: derive from the skeleton).
  glm::dvec3 forward_axis{0.0};
  glm::dvec3 up_axis{0.0};

  // The natural model's own parameters (natural_params.h); the thesis model ignores them.
  NaturalParams natural;

  bool operator==(const GazeParams&) const = default;
};

// Empty when `params` is usable; otherwise a message naming the first bad field as the CLI
// spells it (e.g. "--k must lie in [0, 1]").
std::string validate_params(const GazeParams& params);

}  // namespace glance
