// Shift detection on signals written by hand: a minimum-jerk head turn (onset, end and
// amplitude from its closed form), the amplitude and duration thresholds, two shifts with too
// short a pause between them, noise alone (no shift), and the torso's own rotation: carrying a
// shift on with the head, turning the body under a still head, and under a head that holds its
// target.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/gaze/infer/shift_detector.h"

namespace glance {
namespace {

constexpr double kRad = M_PI / 180.0;
constexpr double kFps = 120.0;

// A signal of `frames` frames whose yaw (deg) is `yaw(t)`; pitch 0; speed and acceleration
// from the closed-form derivatives `v(t)` (deg/s) and `a(t)` (deg/s^2).
HeadSignal make_signal(int frames, const std::function<double(double)>& yaw,
                       const std::function<double(double)>& v,
                       const std::function<double(double)>& a) {
  HeadSignal s;
  s.fps = kFps;
  for (int i = 0; i < frames; ++i) {
    const double t = i / kFps;
    s.yaw.push_back(yaw(t) * kRad);
    s.pitch.push_back(0.0);
    s.speed.push_back(std::abs(v(t)) * kRad);
    s.accel.push_back((v(t) >= 0 ? a(t) : -a(t)) * kRad);
  }
  // No torso: the carried direction is the head's on the torso.
  s.carried_yaw = s.yaw;
  s.carried_pitch = s.pitch;
  s.carried_speed = s.speed;
  return s;
}

// `s` with the torso's own heading `yaw(t)` (deg) added to the carried direction, its speed by
// central differences as HeadSignalPass takes it (pitch is 0).
HeadSignal with_torso(HeadSignal s, const std::function<double(double)>& yaw) {
  const int n = s.frame_count();
  for (int i = 0; i < n; ++i) s.carried_yaw[i] = s.yaw[i] + yaw(i / kFps) * kRad;
  for (int i = 0; i < n; ++i) {
    const int a = std::max(i - 1, 0), b = std::min(i + 1, n - 1);
    s.carried_speed[i] = std::abs(s.carried_yaw[b] - s.carried_yaw[a]) * kFps / (b - a);
  }
  return s;
}

// Minimum jerk from 0 to `amp` deg over [t0, t0 + T]: p = amp (10u^3 - 15u^4 + 6u^5).
struct MinJerk {
  double t0, T, amp;
  double u(double t) const { return std::clamp((t - t0) / T, 0.0, 1.0); }
  double p(double t) const {
    const double x = u(t);
    return amp * x * x * x * (10 - 15 * x + 6 * x * x);
  }
  double v(double t) const {
    const double x = u(t);
    return amp / T * 30 * x * x * (1 - x) * (1 - x);
  }
  double a(double t) const {
    const double x = u(t);
    return (t < t0 || t > t0 + T) ? 0.0 : amp / (T * T) * 60 * x * (1 - x) * (1 - 2 * x);
  }
};

HeadSignal min_jerk_signal(const std::vector<MinJerk>& moves, int frames) {
  return make_signal(
      frames,
      [&](double t) {
        double y = 0;
        for (const MinJerk& m : moves) y += m.p(t);
        return y;
      },
      [&](double t) {
        double y = 0;
        for (const MinJerk& m : moves) y += m.v(t);
        return y;
      },
      [&](double t) {
        double y = 0;
        for (const MinJerk& m : moves) y += m.a(t);
        return y;
      });
}

TEST(ShiftDetector, MinimumJerkTurnHasItsOnsetEndAndAmplitude) {
  // 30 deg in 0.4 s from t = 1 s: peak 1.875 * 30 / 0.4 = 140.6 deg/s at t = 1.2 s. The speed
  // is 8 deg/s (settled) where 30 u^2 (1-u)^2 = 8 * 0.4 / 30, u = 0.0635 and 0.9365: t = 1.0254
  // and 1.3746 s, frames 123.05 and 164.95; the onset is the last settled frame before the
  // rise (123), the end the first settled one after it (165).
  const HeadSignal s = min_jerk_signal({{1.0, 0.4, 30.0}}, 300);
  NaturalParams p;
  std::vector<GazeShift> out;
  detect_shifts(s, p, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].onset, 123);
  EXPECT_EQ(out[0].end, 165);
  EXPECT_EQ(out[0].peak, 144);
  // The signal's direction change from frame 123 to 165: p(1.375) - p(1.025).
  const MinJerk m{1.0, 0.4, 30.0};
  EXPECT_NEAR(out[0].amplitude / kRad, m.p(165 / kFps) - m.p(123 / kFps), 1e-9);
}

TEST(ShiftDetector, SmallOrShortMovementsAreNoShift) {
  NaturalParams p;
  std::vector<GazeShift> out;
  // 4 deg: below the 5 deg minimum amplitude (fast enough to trigger: peak 75 deg/s).
  detect_shifts(min_jerk_signal({{1.0, 0.1, 4.0}}, 300), p, out);
  EXPECT_TRUE(out.empty());
  // With a 3 deg minimum it is one; its settled span is 10 frames (0.083 s), so the minimum
  // duration must be below that too.
  p.infer_min_amplitude = 3.0;
  p.infer_min_duration = 0.05;
  detect_shifts(min_jerk_signal({{1.0, 0.1, 4.0}}, 300), p, out);
  EXPECT_EQ(out.size(), 1u);
  // The default 0.1 s minimum duration drops it.
  p.infer_min_duration = 0.1;
  detect_shifts(min_jerk_signal({{1.0, 0.1, 4.0}}, 300), p, out);
  EXPECT_TRUE(out.empty());
}

TEST(ShiftDetector, APauseShorterThanAFixationJoinsTwoShifts) {
  // 20 deg, then 20 deg more 0.1 s after the first has settled: one shift of 40 deg.
  NaturalParams p;
  std::vector<GazeShift> out;
  detect_shifts(min_jerk_signal({{1.0, 0.3, 20.0}, {1.4, 0.3, 20.0}}, 300), p, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].amplitude / kRad, 40.0, 1.0);
  // With the pause at 0.6 s both are shifts of their own.
  detect_shifts(min_jerk_signal({{1.0, 0.3, 20.0}, {1.9, 0.3, 20.0}}, 360), p, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].amplitude / kRad, 20.0, 1.0);
  EXPECT_NEAR(out[1].amplitude / kRad, 20.0, 1.0);
  EXPECT_LT(out[0].end, out[1].onset);
}

TEST(ShiftDetector, NoiseAloneIsNoShift) {
  // +-2 deg at 3 Hz: 37.7 deg/s peaks and 711 deg/s^2, over the onset thresholds, but each
  // swing is 4 deg, under the minimum amplitude.
  const double w = 2 * M_PI * 3;
  const HeadSignal s = make_signal(
      600, [&](double t) { return 2 * std::sin(w * t); },
      [&](double t) { return 2 * w * std::cos(w * t); },
      [&](double t) { return -2 * w * w * std::sin(w * t); });
  std::vector<GazeShift> out;
  detect_shifts(s, NaturalParams{}, out);
  EXPECT_TRUE(out.empty());
}

TEST(ShiftDetector, TheTorsoTurningWithTheHeadExtendsTheShift) {
  // The head turns 20 deg on the torso in 0.4 s from t = 1 s; the torso turns 25 deg the same
  // way in 0.8 s from t = 1.05 s, so it carries the gaze on after the head has settled on it.
  const MinJerk head{1.0, 0.4, 20.0}, torso{1.05, 0.8, 25.0};
  const HeadSignal s =
      with_torso(min_jerk_signal({head}, 300), [&](double t) { return torso.p(t); });
  NaturalParams p;
  p.infer_torso_weight = 1.0;
  std::vector<GazeShift> out;
  detect_shifts(s, p, out);
  ASSERT_EQ(out.size(), 1u);
  // Onset where the head left (as without the torso: the last settled frame before the rise).
  const double on = out[0].onset / kFps, end = out[0].end / kFps;
  EXPECT_NEAR(on, 1.03, 0.02);
  // The end: past the head's own (1.37 s), where the carried speed falls to the settle speed
  // (8 deg/s) as the torso finishes: 25/0.8 * 30 u^2 (1-u)^2 = 8, u = 0.897, t = 1.768 s.
  EXPECT_NEAR(end, 1.768, 0.02);
  // The amplitude: head and torso together, from onset to end.
  const double expected = head.p(end) + torso.p(end) - head.p(on) - torso.p(on);
  EXPECT_NEAR(out[0].amplitude / kRad, expected, 1e-6);
  EXPECT_GT(out[0].amplitude / kRad, 43.0);
  // Without the torso (the signal HeadSignalPass makes at weight 0: the head's alone), 20 deg
  // ending with the head.
  p.infer_torso_weight = 0.0;
  detect_shifts(min_jerk_signal({head}, 300), p, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].amplitude / kRad, 20.0, 1.5);
  EXPECT_LT(out[0].end / kFps, 1.4);
}

TEST(ShiftDetector, ABodyTurnUnderAStillHeadIsNoShift) {
  // The torso turns 90 deg in 1 s while the head stays still on it but for +-2 deg noise at
  // 3 Hz: the gaze is carried round, but no shift starts.
  const double w = 2 * M_PI * 3;
  const MinJerk torso{1.0, 1.0, 90.0};
  const HeadSignal s = with_torso(make_signal(
                                      400, [&](double t) { return 2 * std::sin(w * t); },
                                      [&](double t) { return 2 * w * std::cos(w * t); },
                                      [&](double t) { return -2 * w * w * std::sin(w * t); }),
                                  [&](double t) { return torso.p(t); });
  NaturalParams p;
  p.infer_torso_weight = 1.0;
  std::vector<GazeShift> out;
  detect_shifts(s, p, out);
  EXPECT_TRUE(out.empty());
}

TEST(ShiftDetector, AHeadHoldingItsTargetWhileTheBodyTurnsIsNoShift) {
  // The torso turns 40 deg in 0.5 s and the head turns back 40 deg on it at once: in the world
  // the gaze stays put. The head's movement on the torso alone looks like a 40 deg shift.
  const MinJerk counter{1.0, 0.5, -40.0}, torso{1.0, 0.5, 40.0};
  NaturalParams p;
  std::vector<GazeShift> out;
  p.infer_torso_weight = 0.0;
  detect_shifts(min_jerk_signal({counter}, 300), p, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].amplitude / kRad, 40.0, 2.0);
  p.infer_torso_weight = 1.0;
  detect_shifts(with_torso(min_jerk_signal({counter}, 300), [&](double t) { return torso.p(t); }),
                p, out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace glance
