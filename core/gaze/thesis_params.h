#pragma once
// A table that describes each GazeParams field the user sets for the thesis model (k, k1..k3,
// the field of view, the eye limit, the frame rate): flag, slider label and tooltip, unit, valid
// range, slider range, default, member and --help text, so that glance-cli's flags, its --help,
// validate_params() and the viewer's sliders are all driven from one list, as
// natural_param_table() does for the natural model.

#include <limits>
#include <span>
#include <string>

#include "core/gaze/gaze_params.h"

namespace glance {

// How a row's valid range reads, and so how validate_params() checks and words it.
enum class ThesisRange {
  closed,    // min <= v <= max: "--k must lie in [0, 1]"
  at_least,  // min <= v: "--k1 must be >= 0"
  above,     // min < v: "--fps must be > 0"
};

// One row of the thesis parameter table. The table spells its rows with designated
// initializers, so the fields with defaults here may be left out.
struct ThesisParamInfo {
  const char* name;            // the member's name, e.g. "eye_limit"
  double GazeParams::*member;  // the field this row describes
  double default_value;        // a default GazeParams' value
  const char* flag;            // glance-cli flag without the dashes, e.g. "eye-limit"
  const char* help;            // the description on the row's --help line
  ThesisRange range;
  // The valid range, read as `range` says; non-finite values are never valid.
  double min;
  double max = std::numeric_limits<double>::infinity();  // only ThesisRange::closed has one
  const char* range_suffix = "";  // after the range in validate_params()' message: " degrees"
  const char* unit = "";          // "deg", "frames/s", "" ...
  const char* label;              // the viewer's slider label
  const char* tooltip;            // the viewer's slider tooltip
  // The viewer shows a slider for the row (the frame rate is the clip's, set where it loads).
  bool slider = false;
  double slider_min = 0.0, slider_max = 0.0, slider_step = 0.0;  // within the valid range
  bool natural_ignores = false;  // the natural model has its own (k: alpha_h, eye_limit: omr)
};

// Every user-set thesis parameter of GazeParams, in validation (and --help, panel) order.
std::span<const ThesisParamInfo> thesis_param_table();

// The row whose flag is `flag`, or nullptr.
const ThesisParamInfo* find_thesis_param(const std::string& flag);

// Whether `value` lies in the row's valid range (non-finite values never do).
bool thesis_param_valid(const ThesisParamInfo& row, double value);

// The message validate_params() gives for a value outside the row's range,
// e.g. "--fov-h must lie in [0, 180] degrees".
std::string thesis_param_range_message(const ThesisParamInfo& row);

// The --help lines of the table's flags, one per row: "  --flag DEFAULT   help", aligned with
// the commands' other option lines.
std::string thesis_params_help();

}  // namespace glance
