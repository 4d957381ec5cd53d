#include "core/gaze/natural/natural_params.h"

#include <cmath>
#include <cstdio>

namespace glance {

namespace {

using P = NaturalParams;
const NaturalParams kDefaults;

#define GLANCE_ROW(field, flag, label, unit, lo, hi, integer) \
  NaturalParamInfo { #field, flag, label, unit, lo, hi, kDefaults.field, &P::field, integer }

const NaturalParamInfo kTable[] = {
    GLANCE_ROW(saccade_base, "saccade-base", "Saccade base duration", "s", 0.0, 0.2, false),
    GLANCE_ROW(saccade_slope, "saccade-slope", "Saccade duration per degree", "s/deg", 0.0, 0.02,
               false),
    GLANCE_ROW(saccade_vmax, "saccade-vmax", "Saccade peak velocity", "deg/s", 10.0, 1500.0, false),
    GLANCE_ROW(saccade_vconst, "saccade-vconst", "Main-sequence amplitude constant", "deg", 0.5,
               50.0, false),
    GLANCE_ROW(eye_max_speed, "eye-max-speed", "Eye speed limit", "deg/s", 10.0, 1500.0, false),
    GLANCE_ROW(omr_in, "omr-in", "Eye range inward (nasal)", "deg", 1.0, 90.0, false),
    GLANCE_ROW(omr_out, "omr-out", "Eye range outward", "deg", 1.0, 90.0, false),
    GLANCE_ROW(omr_up, "omr-up", "Eye range up", "deg", 1.0, 90.0, false),
    GLANCE_ROW(omr_down, "omr-down", "Eye range down", "deg", 1.0, 90.0, false),
    GLANCE_ROW(omr_margin, "omr-margin", "Head brings targets inside OMR by", "deg", 0.0, 20.0,
               false),
    GLANCE_ROW(pursuit_max_speed, "pursuit-max-speed", "Smooth pursuit limit", "deg/s", 0.0, 200.0,
               false),
    GLANCE_ROW(catchup_threshold, "catchup-threshold", "Catch-up saccade threshold", "deg", 0.1,
               45.0, false),
    GLANCE_ROW(alpha_h, "alpha-h", "Head alignment", "", 0.0, 1.0, false),
    GLANCE_ROW(head_latency, "head-latency", "Head latency", "s", 0.0, 0.5, false),
    GLANCE_ROW(head_v0, "head-v0", "Head peak velocity base", "deg/s", 1.0, 500.0, false),
    GLANCE_ROW(head_v_slope, "head-v-slope", "Head peak velocity per degree", "deg/s/deg", 0.0,
               20.0, false),
    GLANCE_ROW(head_max_speed, "head-max-speed", "Head speed limit", "deg/s", 1.0, 1500.0, false),
    GLANCE_ROW(head_yaw_limit, "head-yaw-limit", "Head yaw limit", "deg", 0.0, 170.0, false),
    GLANCE_ROW(head_pitch_limit, "head-pitch-limit", "Head pitch limit", "deg", 0.0, 89.0, false),
    GLANCE_ROW(head_max_accel, "head-max-accel", "Head acceleration limit", "deg/s^2", 100.0,
               100000.0, false),
    GLANCE_ROW(head_follow_time, "head-follow-time", "Head follow time constant", "s", 0.001, 10.0,
               false),
    GLANCE_ROW(head_stabilize, "head-stabilize", "Head stabilisation (0 keep capture)", "", 0.0,
               1.0, false),
    GLANCE_ROW(behind_hysteresis, "behind-hysteresis", "Behind: keep side for", "deg", 0.0, 90.0,
               false),
    GLANCE_ROW(weight_lowerneck, "weight-lowerneck", "Lower neck share", "", 0.0, 1.0, false),
    GLANCE_ROW(weight_upperneck, "weight-upperneck", "Upper neck share", "", 0.0, 1.0, false),
    GLANCE_ROW(weight_head, "weight-head", "Head joint share", "", 0.0, 1.0, false),
    GLANCE_ROW(joint_limits, "joint-limits", "Respect ASF joint limits", "on/off", 0.0, 1.0, true),
    GLANCE_ROW(torso_threshold, "torso-threshold", "Torso joins beyond", "deg", 0.0, 170.0, false),
    GLANCE_ROW(torso_share, "torso-share", "Torso share beyond it", "", 0.0, 1.0, false),
    GLANCE_ROW(weight_upperback, "weight-upperback", "Upper back share of torso", "", 0.0, 1.0,
               false),
    GLANCE_ROW(weight_thorax, "weight-thorax", "Thorax share of torso", "", 0.0, 1.0, false),
    GLANCE_ROW(min_dwell, "min-dwell", "Minimum dwell", "s", 0.0, 5.0, false),
    GLANCE_ROW(min_shift, "min-shift", "Smallest gaze shift", "deg", 0.0, 45.0, false),
    GLANCE_ROW(switch_margin, "switch-margin", "Switch weight margin", "", 0.0, 10.0, false),
    GLANCE_ROW(ior_time, "ior-time", "Inhibition of return time", "s", 0.0, 30.0, false),
    GLANCE_ROW(ior_strength, "ior-strength", "Inhibition of return strength", "", 0.0, 1.0, false),
    GLANCE_ROW(idle_delay, "idle-delay", "Return ahead after", "s", 0.0, 30.0, false),
    GLANCE_ROW(fov_down, "fov-down", "Field of view down", "deg", 0.0, 90.0, false),
    GLANCE_ROW(safety_margin, "safety-margin", "Head safety margin", "head lengths", 0.0, 50.0,
               false),
    GLANCE_ROW(occlusion, "occlusion", "Occluded objects ignored", "on/off", 0.0, 1.0, true),
    GLANCE_ROW(idle_interval, "idle-interval", "Idle saccade interval", "s", 0.05, 30.0, false),
    GLANCE_ROW(idle_max_amplitude, "idle-max-amplitude", "Idle saccade max amplitude", "deg", 0.0,
               45.0, false),
    GLANCE_ROW(vergence_max, "vergence-max", "Vergence cap", "deg", 0.0, 60.0, false),
    GLANCE_ROW(vergence_speed, "vergence-speed", "Vergence speed", "deg/s", 1.0, 1000.0, false),
    GLANCE_ROW(blink_rate, "blink-rate", "Blink rate", "1/min", 0.0, 120.0, false),
    GLANCE_ROW(blink_duration, "blink-duration", "Blink duration", "s", 0.02, 1.0, false),
    GLANCE_ROW(blink_shift_threshold, "blink-shift-threshold", "Gaze-evoked blink from", "deg", 0.0,
               360.0, false),
    GLANCE_ROW(blink_shift_probability, "blink-shift-probability", "Gaze-evoked blink chance", "",
               0.0, 1.0, false),
    GLANCE_ROW(lid_rest, "lid-rest", "Upper lid closure, eye level", "", 0.0, 1.0, false),
    GLANCE_ROW(lid_follow, "lid-follow", "Upper lid follows eye pitch", "", 0.0, 2.0, false),
    GLANCE_ROW(microsaccades, "microsaccades", "Microsaccades and drift", "on/off", 0.0, 1.0, true),
    GLANCE_ROW(microsaccade_rate, "microsaccade-rate", "Microsaccade rate", "1/s", 0.0, 10.0,
               false),
    GLANCE_ROW(microsaccade_amplitude, "microsaccade-amplitude", "Microsaccade mean size", "deg",
               0.0, 1.0, false),
    GLANCE_ROW(drift_speed, "drift-speed", "Fixational drift speed", "deg/s", 0.0, 5.0, false),
    GLANCE_ROW(infer_snap, "infer-snap", "Inferred target snaps within", "deg", 0.0, 90.0, false),
    GLANCE_ROW(infer_smoothing, "infer-smoothing", "Head signal smoothing", "s", 0.0, 0.5, false),
    GLANCE_ROW(infer_onset_velocity, "infer-onset-velocity", "Shift onset velocity", "deg/s", 0.1,
               1000.0, false),
    GLANCE_ROW(infer_onset_acceleration, "infer-onset-acceleration", "Shift onset acceleration",
               "deg/s^2", 0.0, 100000.0, false),
    GLANCE_ROW(infer_settle_velocity, "infer-settle-velocity", "Head settled below", "deg/s", 0.0,
               1000.0, false),
    GLANCE_ROW(infer_min_amplitude, "infer-min-amplitude", "Smallest inferred shift", "deg", 0.0,
               90.0, false),
    GLANCE_ROW(infer_min_duration, "infer-min-duration", "Shortest inferred shift", "s", 0.0, 2.0,
               false),
    GLANCE_ROW(infer_min_fixation, "infer-min-fixation", "Shortest inferred fixation", "s", 0.0,
               5.0, false),
    GLANCE_ROW(infer_torso_weight, "infer-torso-weight", "Torso's share of a shift", "", 0.0, 1.0,
               false),
    GLANCE_ROW(keep_head, "keep-head", "Head as captured (eyes only)", "on/off", 0.0, 1.0, true),
    GLANCE_ROW(seed, "seed", "Random seed", "", 0.0, 4294967295.0, true),
};

#undef GLANCE_ROW

std::string format_range(const NaturalParamInfo& row) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "--%s must lie in [%.10g, %.10g]%s", row.flag, row.min, row.max,
                row.integer ? " and be a whole number" : "");
  return buf;
}

}  // namespace

std::span<const NaturalParamInfo> natural_param_table() { return kTable; }

const NaturalParamInfo* find_natural_param(const std::string& flag) {
  for (const NaturalParamInfo& row : kTable)
    if (flag == row.flag) return &row;
  return nullptr;
}

std::string natural_params_help() {
  std::string out =
      "\nNatural model (--model natural; angles in degrees, times in seconds). It also uses\n"
      "--k1 --k2 --k3 --fov-h --fov-v (up) --fps; it ignores --k and --eye-limit (see --omr-*).\n"
      "Its eye CSV gains the columns 'blink', 'lid_l' and 'lid_r' (0 open .. 1 closed).\n";
  char buf[256];
  for (const NaturalParamInfo& row : kTable) {
    char def[32];
    std::snprintf(def, sizeof def, "%g", row.default_value);
    std::snprintf(buf, sizeof buf, "  --%-24s %-8s %s (%s%s%.10g..%.10g)\n", row.flag, def,
                  row.label, row.unit, row.unit[0] ? ", " : "", row.min, row.max);
    out += buf;
  }
  return out;
}

std::string validate_natural_params(const NaturalParams& p) {
  for (const NaturalParamInfo& row : kTable) {
    const double v = p.*row.member;
    if (!std::isfinite(v) || v < row.min || v > row.max) return format_range(row);
    if (row.integer && v != std::floor(v)) return format_range(row);
  }
  if (!(p.weight_lowerneck + p.weight_upperneck + p.weight_head > 0.0))
    return "--weight-lowerneck, --weight-upperneck and --weight-head must not all be 0";
  if (!(p.weight_upperback + p.weight_thorax > 0.0))
    return "--weight-upperback and --weight-thorax must not both be 0";
  return {};
}

}  // namespace glance
