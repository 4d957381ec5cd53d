#include "core/gaze/infer/shift_detector.h"
#include "core/util/portable_math.h"

#include <cmath>

namespace glance {

namespace {

constexpr double kRad = M_PI / 180.0;

// The angle between directions (yaw[a], pitch[a]) and (yaw[b], pitch[b]) on the unit sphere, by
// atan2 (exact when small).
double direction_angle(const std::vector<double>& yaw, const std::vector<double>& pitch, int a,
                       int b) {
  const double ca = pmath::cos(pitch[a]), cb = pmath::cos(pitch[b]);
  const double ax = ca * pmath::sin(yaw[a]), ay = pmath::sin(pitch[a]),
               az = ca * pmath::cos(yaw[a]);
  const double bx = cb * pmath::sin(yaw[b]), by = pmath::sin(pitch[b]),
               bz = cb * pmath::cos(yaw[b]);
  const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  return pmath::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
}

}  // namespace

double signal_angle(const HeadSignal& s, int a, int b) {
  return direction_angle(s.carried_yaw, s.carried_pitch, a, b);
}

void detect_shifts(const HeadSignal& s, const NaturalParams& p, std::vector<GazeShift>& out) {
  out.clear();
  const int n = s.frame_count();
  const double v_on = p.infer_onset_velocity * kRad, a_on = p.infer_onset_acceleration * kRad;
  const double v_settle = p.infer_settle_velocity * kRad;
  const int min_pause = static_cast<int>(std::lround(p.infer_min_fixation * s.fps));
  const double min_amplitude = p.infer_min_amplitude * kRad;
  const int min_frames = static_cast<int>(std::lround(p.infer_min_duration * s.fps));
  const bool torso = p.infer_torso_weight != 0.0;
  auto settled = [&](int i) { return s.speed[i] <= v_settle; };
  auto starts = [&](int i) { return s.speed[i] >= v_on && s.accel[i] >= a_on; };
  // The head must turn on the torso by the minimum amplitude (the head starts a shift), and the
  // gaze it carries with the torso too (not held on its target while the body turns).
  auto big_enough = [&](GazeShift& g) {
    g.amplitude = signal_angle(s, g.onset, g.end);
    return g.amplitude >= min_amplitude && g.end - g.onset >= min_frames &&
           (!torso || direction_angle(s.yaw, s.pitch, g.onset, g.end) >= min_amplitude);
  };
  int i = 0;
  while (i < n) {
    if (!starts(i)) {
      ++i;
      continue;
    }
    // Back to where the head was last still: settled, or the speed's last local minimum.
    int onset = i;
    while (onset > 0 && !settled(onset) && s.speed[onset - 1] < s.speed[onset]) --onset;
    // Forward, through the peak, to where it has settled again: at or below the settle speed,
    // or at a local minimum of speed below the onset speed (what is left is the fixation's own
    // movement: following the target, noise).
    int end = i, peak = i;
    while (end + 1 < n && !settled(end) &&
           !(s.speed[end] < v_on && s.speed[end + 1] >= s.speed[end])) {
      ++end;
      if (s.speed[end] > s.speed[peak]) peak = end;
    }
    // The torso carrying the gaze on after the head has settled on it.
    if (torso) {
      double reach = signal_angle(s, onset, end);
      while (end + 1 < n && s.carried_speed[end + 1] > v_settle && s.speed[end + 1] < v_on) {
        const double further = signal_angle(s, onset, end + 1);
        if (!(further > reach)) break;
        reach = further;
        ++end;
      }
    }
    i = end + 1;
    GazeShift shift{onset, peak, end, 0.0};
    if (!big_enough(shift)) continue;
    if (!out.empty() && onset - out.back().end < min_pause) {
      GazeShift& last = out.back();  // a pause too short to be a fixation: one shift
      if (s.speed[peak] > s.speed[last.peak]) last.peak = peak;
      last.end = end;
      if (!big_enough(last)) out.pop_back();  // it came back where it started
    } else {
      out.push_back(shift);
    }
  }
}

}  // namespace glance
