#pragma once
// The head's share of a gaze shift and its movement (Andrist et al. 2012): how far the head
// turns, and a smooth, speed-limited path there that starts after the eyes. Angles in radians,
// times in seconds.

#include "core/gaze/natural/natural_params.h"

namespace glance {

// The head's goal on one axis (yaw or pitch) for a target at full-alignment angle `align`,
// with the head now at `current`: the minimum turn that brings the target inside the eyes'
// range +-omr (h_min = align - clamp(align - current, -omr, omr)), then alpha of the rest
// toward full alignment: h_min + alpha * (align - h_min).
double head_goal(double align, double current, double omr, double alpha);

// Peak head velocity for a head amplitude of `amplitude_deg` degrees, in deg/s:
// min(head_v0 + head_v_slope * A, head_max_speed).
double head_peak_velocity(const NaturalParams& p, double amplitude_deg);

// A head movement from (from_yaw, from_pitch) to (to_yaw, to_pitch) along a straight line in
// (yaw, pitch), with the minimum-jerk profile s = 10 t^3 - 15 t^4 + 6 t^5 (smooth, bell-shaped
// velocity, peak 1.875 times the mean), starting at `start` and lasting `duration`.
struct HeadPlan {
  double from_yaw = 0.0, from_pitch = 0.0;
  double to_yaw = 0.0, to_pitch = 0.0;
  double start = 0.0;
  double duration = 0.0;  // 0: already there
};

// Plans the move from `from` to `to`, starting `p.head_latency` after `now`, with a duration
// that makes its peak velocity head_peak_velocity() of its amplitude.
HeadPlan plan_head(const NaturalParams& p, double now, double from_yaw, double from_pitch,
                   double to_yaw, double to_pitch);

// The planned head angles at time `t` (the start before it, the goal after it).
void head_plan_at(const HeadPlan& plan, double t, double& yaw, double& pitch);

}  // namespace glance
