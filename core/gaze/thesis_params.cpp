#include "core/gaze/thesis_params.h"

#include <cmath>
#include <cstdio>

namespace glance {

namespace {

using G = GazeParams;
const GazeParams kDefaults;

// Degree sign and plus-minus in UTF-8, for the viewer's labels.
#define GLANCE_DEG "\xc2\xb0"
#define GLANCE_PM "\xc2\xb1"

// What follows from the member's name: the name itself, the pointer and the default.
#define GLANCE_FIELD(field) .name = #field, .member = &G::field, .default_value = kDefaults.field

const ThesisParamInfo kTable[] = {
    {GLANCE_FIELD(k), .flag = "k",
     .help = "fraction of the gaze shift taken by the head, in [0, 1]",
     .range = ThesisRange::closed, .min = 0.0, .max = 1.0, .label = "k  head share",
     .tooltip = "Fraction of the gaze shift the head takes (eq. 3.2)", .slider = true,
     .slider_min = 0.0, .slider_max = 1.0, .slider_step = 0.01, .natural_ignores = true},
    {GLANCE_FIELD(k1), .flag = "k1", .help = "attention weight of the object's size (eq. 2.1)",
     .range = ThesisRange::at_least, .min = 0.0, .label = "k1  size weight",
     .tooltip = "Weight of the object size term m (eq. 2.1)", .slider = true, .slider_min = 0.0,
     .slider_max = 5.0, .slider_step = 0.05},
    {GLANCE_FIELD(k2), .flag = "k2", .help = "attention weight of the object's nearness (eq. 2.1)",
     .range = ThesisRange::at_least, .min = 0.0, .label = "k2  nearness weight",
     .tooltip = "Weight of the nearness term d (eq. 2.1)", .slider = true, .slider_min = 0.0,
     .slider_max = 5.0, .slider_step = 0.05},
    {GLANCE_FIELD(k3), .flag = "k3", .help = "attention weight of the object's speed (eq. 2.1)",
     .range = ThesisRange::at_least, .min = 0.0, .label = "k3  speed weight",
     .tooltip = "Weight of the speed term v (eq. 2.1)", .slider = true, .slider_min = 0.0,
     .slider_max = 5.0, .slider_step = 0.05},
    {GLANCE_FIELD(fov_h), .flag = "fov-h",
     .help = "field of view, degrees left and right of the head's forward axis",
     .range = ThesisRange::closed, .min = 0.0, .max = 180.0, .range_suffix = " degrees",
     .unit = "deg", .label = "Field of view, horizontal (" GLANCE_PM GLANCE_DEG ")",
     .tooltip = "Half-angle left and right of the head's forward axis", .slider = true,
     .slider_min = 0.0, .slider_max = 180.0, .slider_step = 1.0},
    {GLANCE_FIELD(fov_v), .flag = "fov-v", .help = "field of view, degrees up and down",
     .range = ThesisRange::closed, .min = 0.0, .max = 90.0, .range_suffix = " degrees",
     .unit = "deg", .label = "Field of view, vertical (" GLANCE_PM GLANCE_DEG ")",
     .tooltip = "Half-angle up and down from the head's forward axis", .slider = true,
     .slider_min = 0.0, .slider_max = 90.0, .slider_step = 1.0},
    {GLANCE_FIELD(eye_limit), .flag = "eye-limit",
     .help = "eye yaw and pitch relative to the head are clamped to +-this",
     .range = ThesisRange::closed, .min = 0.0, .max = 90.0, .range_suffix = " degrees",
     .unit = "deg", .label = "Eye limit (" GLANCE_DEG ")",
     .tooltip = "Largest eye yaw and pitch relative to the head", .slider = true, .slider_min = 0.0,
     .slider_max = 90.0, .slider_step = 1.0, .natural_ignores = true},
    // No slider: the frame rate belongs to the clip (the viewer takes it from its --fps).
    {GLANCE_FIELD(fps), .flag = "fps", .help = "clip frame rate, for object velocities",
     .range = ThesisRange::above, .min = 0.0, .unit = "frames/s", .label = "Frame rate",
     .tooltip = "The clip's frame rate, for object velocities"},
};

#undef GLANCE_FIELD
#undef GLANCE_PM
#undef GLANCE_DEG

}  // namespace

std::span<const ThesisParamInfo> thesis_param_table() { return kTable; }

const ThesisParamInfo* find_thesis_param(const std::string& flag) {
  for (const ThesisParamInfo& row : kTable)
    if (flag == row.flag) return &row;
  return nullptr;
}

bool thesis_param_valid(const ThesisParamInfo& row, double v) {
  if (!std::isfinite(v)) return false;
  switch (row.range) {
    case ThesisRange::closed:
      return v >= row.min && v <= row.max;
    case ThesisRange::at_least:
      return v >= row.min;
    case ThesisRange::above:
      return v > row.min;
  }
  return false;
}

std::string thesis_param_range_message(const ThesisParamInfo& row) {
  char buf[160] = "";
  switch (row.range) {
    case ThesisRange::closed:
      std::snprintf(buf, sizeof buf, "--%s must lie in [%.10g, %.10g]%s", row.flag, row.min,
                    row.max, row.range_suffix);
      break;
    case ThesisRange::at_least:
      std::snprintf(buf, sizeof buf, "--%s must be >= %.10g%s", row.flag, row.min,
                    row.range_suffix);
      break;
    case ThesisRange::above:
      std::snprintf(buf, sizeof buf, "--%s must be > %.10g%s", row.flag, row.min, row.range_suffix);
      break;
  }
  return buf;
}

std::string thesis_params_help() {
  std::string out;
  char buf[256];
  for (const ThesisParamInfo& row : kTable) {
    char flag[64];
    std::snprintf(flag, sizeof flag, "--%s %g", row.flag, row.default_value);
    std::snprintf(buf, sizeof buf, "  %-18s %s\n", flag, row.help);
    out += buf;
  }
  return out;
}

}  // namespace glance
