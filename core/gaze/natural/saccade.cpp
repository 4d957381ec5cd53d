#include "core/gaze/natural/saccade.h"
#include "core/util/portable_math.h"

#include <algorithm>
#include <cmath>

namespace glance {

namespace {

// Peak over mean velocity of the profile tau (1 - tau)^b; increasing in b (1.5 at b = 1).
double peak_ratio(double b) { return (b + 2.0) * pmath::pow(b / (b + 1.0), b); }

}  // namespace

double profile_exponent(double need, double lo, double hi) {
  // Newton's method on log peak_ratio(b) = log need, whose derivative is
  // 1 / (b + 2) + log(b / (b + 1)) + 1 / (b + 1).
  const double r_lo = peak_ratio(lo), r_hi = peak_ratio(hi);
  double b = lo + (hi - lo) * std::clamp((need - r_lo) / (r_hi - r_lo), 0.0, 1.0);
  const double target = pmath::log(need);
  bool found = false;
  for (int i = 0; i < 12 && !found; ++i) {
    const double r = pmath::log(b / (b + 1.0));
    const double step =
        (pmath::log(b + 2.0) + b * r - target) / (1.0 / (b + 2.0) + r + 1.0 / (b + 1.0));
    b = std::clamp(b - step, lo, hi);
    found = std::abs(step) < 1e-13;
  }
  // The bisection, 40 halvings: a midpoint clearly to one side of the root can only compare one
  // way (peak_ratio increases, with a slope above 0.28 here, and rounds by some 1e-15), so only
  // the few midpoints within kNear of it (far above the root's error and that rounding) are
  // compared; the result has the bits of every halving compared.
  constexpr double kNear = 1e-11;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    const bool below = found && mid < b - kNear   ? true
                       : found && mid > b + kNear ? false
                                                  : peak_ratio(mid) < need;
    (below ? lo : hi) = mid;
  }
  return lo;  // peak_ratio(lo) <= need
}

double main_sequence_duration(const NaturalParams& p, double a) {
  return p.saccade_base + p.saccade_slope * a;
}

double main_sequence_peak_velocity(const NaturalParams& p, double a) {
  return std::min(p.saccade_vmax * (1.0 - pmath::exp(-a / p.saccade_vconst)), p.eye_max_speed);
}

SaccadePlan plan_saccade(const NaturalParams& p, double a) {
  SaccadePlan s;
  s.amplitude = a;
  if (!(a > 0.0)) return s;
  const double vp = main_sequence_peak_velocity(p, a);
  double d = main_sequence_duration(p, a);
  if (!(d > 0.0)) d = 1e-3;
  const double need = vp * d / a;  // the peak ratio that gives Vp with duration D
  constexpr double kLo = 1.5, kHi = 3.0;
  if (need <= peak_ratio(kLo)) {
    s.b = kLo;
    d = std::max(d, peak_ratio(kLo) * a / vp);
  } else if (need >= peak_ratio(kHi)) {
    s.b = kHi;  // the profile's peak stays below Vp
  } else {
    s.b = profile_exponent(need, kLo, kHi);  // the peak is at most Vp
  }
  s.duration = d;
  s.peak_velocity = peak_ratio(s.b) * a / d;
  return s;
}

double saccade_progress(const SaccadePlan& plan, double tau) {
  if (tau <= 0.0) return 0.0;
  if (tau >= 1.0) return 1.0;
  const double u = 1.0 - tau;
  const double ub1 = plan.b == 2.0 ? u * u * u : pmath::pow(u, plan.b + 1.0);
  return 1.0 - (plan.b + 2.0) * ub1 + (plan.b + 1.0) * ub1 * u;
}

}  // namespace glance
