#include "core/gaze/natural/head_motion.h"

#include <algorithm>
#include <cmath>

namespace glance {

double head_goal(double align, double current, double omr, double alpha) {
  const double h_min = align - std::clamp(align - current, -omr, omr);
  return h_min + alpha * (align - h_min);
}

double head_peak_velocity(const NaturalParams& p, double a) {
  return std::min(p.head_v0 + p.head_v_slope * a, p.head_max_speed);
}

HeadPlan plan_head(const NaturalParams& p, double now, double fy, double fp, double ty, double tp) {
  HeadPlan h{fy, fp, ty, tp, now + p.head_latency, 0.0};
  const double a_deg = std::hypot(ty - fy, tp - fp) * (180.0 / M_PI);
  if (a_deg > 0.0) h.duration = 1.875 * a_deg / head_peak_velocity(p, a_deg);
  return h;
}

void head_plan_at(const HeadPlan& h, double t, double& yaw, double& pitch) {
  double s = 1.0;
  if (h.duration > 0.0) {
    const double tau = std::clamp((t - h.start) / h.duration, 0.0, 1.0);
    s = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
  } else if (t < h.start) {
    s = 0.0;
  }
  if (s >= 1.0) {  // exactly the goal, so a return to rest ends at exactly zero
    yaw = h.to_yaw;
    pitch = h.to_pitch;
    return;
  }
  yaw = h.from_yaw + (h.to_yaw - h.from_yaw) * s;
  pitch = h.from_pitch + (h.to_pitch - h.from_pitch) * s;
}

}  // namespace glance
