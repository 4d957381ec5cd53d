#pragma once
// Saccades: the main sequence (duration and peak velocity from the amplitude) and an
// asymmetric velocity profile that meets both, peak early (Lee et al. 2002; Andrist et al.
// 2012). Amplitudes in degrees, times in seconds, velocities in degrees per second.

#include "core/gaze/natural/natural_params.h"

namespace glance {

// D = saccade_base + saccade_slope * A.
double main_sequence_duration(const NaturalParams& p, double amplitude_deg);
// Vp = min(saccade_vmax * (1 - exp(-A / saccade_vconst)), eye_max_speed).
double main_sequence_peak_velocity(const NaturalParams& p, double amplitude_deg);

// One planned saccade. Its progress follows the velocity profile v(tau) ~ tau (1 - tau)^b on
// tau in [0, 1], whose peak lies at tau = 1 / (1 + b) (at most 0.4: peak early) and equals
// k(b) = (b + 2) (b / (b + 1))^b times the mean velocity (1.627 at b = 1.5, 2.05 at b = 3). b
// is chosen in [1.5, 3] so that the peak is Vp with duration D (with the defaults: amplitudes
// from about 3.3 to 17 degrees); where even b = 1.5 would peak above Vp the duration is
// stretched to k(1.5) A / Vp instead (+4% at 1 degree, +2% at 20, +9% at 30), so the peak is
// Vp and never exceeds it.
struct SaccadePlan {
  double amplitude = 0.0;      // degrees
  double duration = 0.0;       // seconds (0: no saccade)
  double b = 2.0;              // profile exponent
  double peak_velocity = 0.0;  // deg/s of the profile (= Vp within 0.1%, or below it)
};

// Plans a saccade of `amplitude_deg` (>= 0).
SaccadePlan plan_saccade(const NaturalParams& p, double amplitude_deg);

// The profile exponent b in [lo, hi] at which the peak ratio k(b) meets `need` (k(lo) < need <
// k(hi)): the lower end of the interval that 40 halvings of [lo, hi] leave, comparing k(mid)
// with need at each (so k(b) <= need), with the bits of that bisection.
double profile_exponent(double need, double lo, double hi);

// The fraction of the amplitude covered at normalised time tau (clamped to [0, 1]):
// s = 1 - (b + 2) u^(b+1) + (b + 1) u^(b+2) with u = 1 - tau. Monotone, s(0) = 0, s(1) = 1.
double saccade_progress(const SaccadePlan& plan, double tau);

}  // namespace glance
