// The inference against known gaze (infer_truth.h) on real clips: shift recall and precision
// with onsets within +-100 ms, target directions from the eye midpoint, and the eyes reaching
// each target before the captured head's velocity peak.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/evaluate/augment.h"
#include "core/gaze/infer/scene_inference.h"
#include "core/gaze/natural/eye_range.h"
#include "tests/core/gaze/infer/infer_truth.h"
#include "tests/core/gaze/natural/natural_test_support.h"

namespace glance::test {
namespace {

struct Figures {
  int truth = 0, detected = 0, matched = 0;
  double recall = 0.0, precision = 0.0;
  double median_error = 0.0, p90_error = 0.0;  // degrees
  double eyes_first = 0.0;  // share of shifts whose eyes are on the target before the head peaks
  // The same over the shifts whose target lies inside both eyes' range at the head's peak (seen
  // from each eye of the captured head there), and their count: the others no eyes could reach
  // before the peak, however early they moved.
  double eyes_first_reachable = 0.0;
  int reachable = 0;
  // The truth's own eyes (the natural model turning the head to each target itself): the share
  // of the matched shifts whose eyes had landed on the target by the detected head's peak.
  double truth_eyes_first = 0.0;
};

// The eyes synthesised for the inferred targets (the natural model, the head kept): the share
// of fixations whose two eyes point within 2 deg of the target before the frame at which the
// captured head's speed peaks.
void eyes_before_head_peak(const TruthClip& t, Figures& out) {
  Scene scene;
  scene.fps = t.params.fps;
  SceneCharacter c;
  c.name = "truth";
  c.skeleton = t.skeleton;
  c.motion = t.motion;
  c.params = t.params;
  c.params.natural.keep_head = 1.0;
  scene.characters.push_back(std::move(c));
  sample_scene_environment(scene);
  auto inferred = add_inferred_gaze(scene);
  EXPECT_TRUE(inferred) << inferred.error().str();
  auto results = augment_scene(scene);
  EXPECT_TRUE(results) << results.error().str();
  if (!inferred || !results) return;
  const std::vector<InferredFixation>& fixations = inferred->front().fixations;
  auto head = build_head_frame(t.skeleton, t.params);
  Pose pose;
  pose.resize(t.skeleton.bone_count());
  const EyeRange range = EyeRange::from(t.params.natural);
  int first = 0, first_reachable = 0;
  for (const InferredFixation& f : fixations) {
    bool reached = false;
    for (int i = f.first; i <= f.shift.peak && !reached; ++i) {
      const GazeFrame g = results->front().track.get(i);
      reached =
          gaze_error(g, 0, f.target.position) <= 2.0 && gaze_error(g, 1, f.target.position) <= 2.0;
    }
    // The head is the captured one (the head kept): the target seen from each eye at the peak.
    compute_chain_pose(t.skeleton, head->chain, t.motion.frame(f.shift.peak),
                       t.motion.angle_scale(), pose);
    const glm::dmat3 to_head = glm::transpose(pose.rotation[head->bone]);
    const double k = results->front().track.get(f.shift.peak).eye_range_scale;
    bool inside = true;
    for (int e = 0; e < 2; ++e) {
      const glm::dvec3 centre =
          pose.start[head->bone] + pose.rotation[head->bone] * head->eye_offset[e];
      double yaw, pitch;
      head_yaw_pitch(*head, to_head * (f.target.position - centre), yaw, pitch);
      inside = inside && !range.clamp(e, k, yaw, pitch);
    }
    first += reached;
    out.reachable += inside;
    first_reachable += reached && inside;
  }
  out.eyes_first = fixations.empty() ? 0.0 : double(first) / fixations.size();
  out.eyes_first_reachable = out.reachable ? double(first_reachable) / out.reachable : 0.0;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double at = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(at));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (at - lo);
}

Figures measure(const TruthClip& t, const InferredGaze& g) {
  Figures out;
  out.truth = static_cast<int>(t.shifts.size());
  out.detected = static_cast<int>(g.fixations.size());
  const int tolerance = static_cast<int>(std::lround(0.1 * t.params.fps));
  auto head = build_head_frame(t.skeleton, t.params);
  Pose pose;
  pose.resize(t.skeleton.bone_count());
  std::vector<bool> used(g.fixations.size(), false);
  std::vector<double> errors;
  int truth_first = 0;
  for (const TruthShift& s : t.shifts) {
    int best = -1;
    for (size_t j = 0; j < g.fixations.size(); ++j) {
      const int d = std::abs(g.fixations[j].shift.onset - s.onset);
      if (!used[j] && d <= tolerance &&
          (best < 0 || d < std::abs(g.fixations[best].shift.onset - s.onset)))
        best = static_cast<int>(j);
    }
    if (best < 0) continue;
    used[best] = true;
    ++out.matched;
    const InferredFixation& f = g.fixations[best];
    truth_first += s.landed >= 0 && s.landed <= f.shift.peak;
    compute_chain_pose(t.skeleton, head->chain, t.motion.frame(f.shift.end), t.motion.angle_scale(),
                       pose);
    const glm::dvec3 mid =
        pose.start[head->bone] + pose.rotation[head->bone] * head->eye_mid_offset;
    errors.push_back(angle_between(f.target.position - mid, t.target_at(s, f.shift.end) - mid) /
                     kDeg);
  }
  out.truth_eyes_first = out.matched ? double(truth_first) / out.matched : 0.0;
  out.recall = out.truth ? double(out.matched) / out.truth : 0.0;
  out.precision = out.detected ? double(out.matched) / out.detected : 0.0;
  out.median_error = percentile(errors, 0.5);
  out.p90_error = percentile(errors, 0.9);
  return out;
}

// `eyes_first`: the share of shifts whose eyes must reach the target before the head's peak.
// The targets are static in the world (as inferred targets are) while the truth's rode on the
// torso: where the body itself turns fast during a shift (dance, martial arts), the gaze shift
// in the world grows past the truth's 10-90 deg on the torso (to up to 135 deg on the martial
// arts and 122 on the dance, as measured on the truth's eyes), and the static target is then still
// beyond the eyes' range at the head's peak, so those clips are held to what they reach (19 and 18
// of 24). Of the shifts whose target is inside the eyes' range at the peak, the eyes must reach 90%
// before it on every clip: whether they can is the captured head's doing, whether they do is the
// synthesis'.
void check_clip(const std::string& asf, const std::string& amc, int passes, double eyes_first,
                TruthSchedule schedule = TruthSchedule::on_torso) {
  const TruthClip t = make_truth(asf, amc, passes, schedule);
  double lo = 180.0, hi = 0.0;
  int landed = 0;
  for (const TruthShift& s : t.shifts)
    if (s.world_amplitude >= 0.0) {
      lo = std::min(lo, s.world_amplitude);
      hi = std::max(hi, s.world_amplitude);
      ++landed;
    }
  std::printf("%s: the truth's %d landed gaze shifts span %.0f-%.0f deg in the world\n",
              amc.c_str(), landed, lo, hi);
  // The schedule's promise, measured on the truth's own eyes (2 deg for their landing).
  if (schedule == TruthSchedule::world_span) {
    EXPECT_LE(hi, 92.0) << amc;
  }
  ASSERT_GE(t.shifts.size(), 20u) << amc;
  auto g = infer_gaze(t.skeleton, t.motion, t.params, EnvironmentTrack{});
  ASSERT_TRUE(g) << g.error().str();
  Figures f = measure(t, *g);
  eyes_before_head_peak(t, f);
  std::printf(
      "%s x%d: %d true shifts, %d inferred, recall %.1f%%, precision %.1f%%, "
      "direction error median %.2f deg, p90 %.2f deg, eyes on target before the head's "
      "peak %.1f%% (%.1f%% of the %d whose target is inside the eyes' range at the peak; the "
      "truth's own eyes %.1f%%)\n",
      amc.c_str(), passes, f.truth, f.detected, 100 * f.recall, 100 * f.precision, f.median_error,
      f.p90_error, 100 * f.eyes_first, 100 * f.eyes_first_reachable, f.reachable,
      100 * f.truth_eyes_first);
  EXPECT_GE(f.recall, 0.85) << amc;
  EXPECT_GE(f.precision, 0.85) << amc;
  EXPECT_LE(f.median_error, 5.0) << amc;
  EXPECT_LE(f.p90_error, 10.0) << amc;
  EXPECT_GE(f.eyes_first, eyes_first) << amc;
  // What the synthesis decides: the eyes reach before the head's peak every target they can,
  // and at least as often as the truth's own eyes did, whose head turned toward each target
  // itself (the same model, the same eye range).
  EXPECT_GE(f.eyes_first_reachable, 0.9) << amc;
  EXPECT_GE(f.eyes_first, f.truth_eyes_first) << amc;
}

TEST(InferredGazeTruth, MartialArts) {
  check_clip("135-martialArts.asf", "135_06-martialArts.amc", 1, 0.79);
}
TEST(InferredGazeTruth, Dance) { check_clip("131-dance.asf", "131_04-dance.amc", 3, 0.75); }
TEST(InferredGazeTruth, Walk) { check_clip("07-walk.asf", "07_05-walk.amc", 6, 0.9); }
// The same with each shift held to 10-90 deg in the world (TruthSchedule::world_span). The
// static target can still lie beyond the eyes' range at the head's peak: the head's own turn
// to it is larger than the gaze shift, its speed peaks early on a plateau, or the target lies
// toward a corner of the range's ellipse (the misses: 5 of the dance's 23 shifts, 3 of the
// walk's 21).
TEST(InferredGazeTruthWorld, MartialArts) {
  check_clip("135-martialArts.asf", "135_06-martialArts.amc", 2, 0.9, TruthSchedule::world_span);
}
TEST(InferredGazeTruthWorld, Dance) {
  check_clip("131-dance.asf", "131_04-dance.amc", 4, 0.78, TruthSchedule::world_span);
}
TEST(InferredGazeTruthWorld, Walk) {
  check_clip("07-walk.asf", "07_05-walk.amc", 6, 0.85, TruthSchedule::world_span);
}

}  // namespace
}  // namespace glance::test
