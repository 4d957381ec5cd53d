#pragma once
// Ground truth for the gaze inference, made from real clips: the captured neck chain is held
// still (so that every head movement on the torso is a known one), the natural model (full head
// alignment, so that the head's forward ray ends on the target, which is what the inference
// assumes) gazes at a schedule of targets appearing left, right, up and down on the torso's
// frame (at fixed times, or only where each shift also spans 10-90 deg in the world:
// TruthSchedule), and small head noise (+-2 deg along a diagonal, 3 Hz) and a slow sway (+-3
// deg, 0.2 Hz) are added to the gazed motion. What the inference gets is that motion alone; the
// truth keeps when each shift's head movement started, where its target was and how far the
// gaze shifted in the world.

#include <cmath>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/gaze/gaze_params.h"
#include "core/gaze/head_frame.h"
#include "core/gaze/natural/natural_model.h"
#include "core/gaze/natural/neck_chain.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/kinematics/pose.h"
#include "tests/core/gaze/gaze_test_support.h"

namespace glance::test {

struct TruthShift {
  int onset = 0;   // clip frame the head's movement toward the target starts
  int target = 0;  // its object in TruthClip::targets
  // The gaze shift in the world (deg): the eyes' mean direction on the frame before it starts
  // against the one on which both have landed on the target (within 2 deg); -1 if they never
  // did.
  double world_amplitude = -1.0;
  int landed = -1;  // the clip frame on which both eyes landed on the target; -1 if never
};

struct TruthClip {
  std::string name;
  Skeleton skeleton;
  Motion motion;  // the gazed clip with noise and sway: the inference's input
  GazeParams params;
  std::vector<TruthShift> shifts;
  EnvironmentTrack targets;  // ASF space, every frame

  // Where shift s's target is at frame f.
  glm::dvec3 target_at(const TruthShift& s, int f) const {
    return targets.position[static_cast<size_t>(f) * targets.object_count + s.target];
  }
};

// The motion of `amc` on `asf` from ../shared/mocap, played forth and back `passes` times.
inline Motion ping_pong(const Skeleton& s, const Motion& m, int passes) {
  std::vector<std::vector<double>> frames;
  for (int p = 0; p < passes; ++p)
    for (int i = 0; i < m.frame_count(); ++i) {
      const int f = p % 2 == 0 ? i : m.frame_count() - 1 - i;
      frames.emplace_back(m.frame(f), m.frame(f) + m.channel_count);
    }
  return make_motion(s, frames);
}

// Yaw and pitch (deg) of the scheduled targets on the torso's frame: every step 10-90 deg.
inline const std::vector<glm::dvec2>& truth_directions() {
  static const std::vector<glm::dvec2> d = {
      {-30, 0}, {30, 5},    {30, -20}, {-10, 20}, {45, 0},   {-40, -10}, {0, -25},  {-55, 15},
      {15, 10}, {50, -15},  {-25, 0},  {-25, 25}, {35, 20},  {-50, 0},   {10, -20}, {60, 10},
      {0, 0},   {-35, -20}, {20, 25},  {20, -5},  {-45, 10}, {40, -25},  {5, 15},   {-15, -10}};
  return d;
}

inline glm::dvec3 torso_direction(const HeadFrame& h, const glm::dmat3& torso, glm::dvec2 yp) {
  const double y = yp.x * kDeg, p = yp.y * kDeg;
  return torso * (std::cos(p) * std::sin(y) * h.left + std::sin(p) * h.up +
                  std::cos(p) * std::cos(y) * h.forward);
}

// When each scheduled target appears. `on_torso`: every `spacing` seconds, whatever the body
// does; a body that spins during a shift makes its gaze shift in the world larger than the step
// on the torso (up to 170 deg on the dance). `world_span`: at the first frame from then on at
// which the gaze shift stays between 10 and 90 deg in the world too, however the torso turns
// while the shift runs (kShiftWindow), the later ones pushed along to keep the spacing.
enum class TruthSchedule { on_torso, world_span };

// The natural model's gaze shifts of up to 90 deg have their head settled within this long of
// the target's appearance (reaction, the head's latency and its movement).
inline constexpr double kShiftWindow = 0.8;  // s

// Builds the truth for one clip; `passes` forth-and-back plays make it long enough for one
// shift every `spacing` seconds.
inline TruthClip make_truth(const std::string& asf, const std::string& amc, int passes,
                            TruthSchedule schedule = TruthSchedule::on_torso,
                            double spacing = 1.1) {
  const std::string dir = std::string(GLANCE_SHARED_DIR) + "/mocap/";
  TruthClip t;
  t.name = amc;
  auto s = load_asf(dir + asf);
  EXPECT_TRUE(s) << s.error().str();
  t.skeleton = std::move(*s);
  auto m = load_amc(dir + amc, t.skeleton);
  EXPECT_TRUE(m) << m.error().str();
  t.motion = ping_pong(t.skeleton, *m, passes);
  t.params.model = GazeModel::natural;
  t.params.natural.alpha_h = 1.0;
  t.params.natural.blink_rate = 0.0;  // blinks would only delay a few shifts (timing is kept)
  auto head = build_head_frame(t.skeleton, t.params);
  EXPECT_TRUE(head) << head.error().str();
  const double scale = t.motion.angle_scale();
  const NeckChain chain = find_neck_chain(t.skeleton, *head, t.params.natural, scale);
  const int n = t.motion.frame_count(), cc = t.motion.channel_count;
  // The captured neck chain held at its first frame.
  for (int j = 0; j < chain.count; ++j) {
    const BoneChannels& ch = t.skeleton.channels(chain.bone[j]);
    for (int r = 0; r < ch.rot_count; ++r)
      for (int f = 1; f < n; ++f)
        t.motion.values[f * cc + ch.rot_channel[r]] = t.motion.values[ch.rot_channel[r]];
  }
  // The schedule: target k appears at 0.6 s + k * spacing, 40 head lengths from the eyes in
  // direction k on the torso's frame, and rides on the torso (as a thing the actor carries or
  // walks with) until the next appears: the head movement on the torso is then the shifts'
  // alone, whatever the captured body does.
  const double fps = t.params.fps;
  const int torso = t.skeleton.parent(chain.bone[0]);
  Pose pose;
  pose.resize(t.skeleton.bone_count());
  std::vector<int> starts;
  std::vector<glm::dvec3> offsets;  // in the torso's frame, from its start
  // The torso's rotation on every frame, for the world-span schedule.
  std::vector<glm::dmat3> torso_at(schedule == TruthSchedule::world_span ? n : 0);
  for (int f = 0; f < static_cast<int>(torso_at.size()); ++f) {
    compute_chain_pose(t.skeleton, head->chain, t.motion.frame(f), scale, pose);
    torso_at[f] = pose.rotation[torso];
  }
  const glm::dmat3 still(1.0);
  // The gaze before the first shift: the head's forward, held on the torso.
  compute_chain_pose(t.skeleton, head->chain, t.motion.frame(0), scale, pose);
  glm::dvec3 before =
      glm::transpose(pose.rotation[torso]) * pose.rotation[head->bone] * head->forward;
  const int window = static_cast<int>(std::lround(kShiftWindow * fps));
  // Whether the shift from `before` to `after` (on the torso) starting at frame f spans
  // 10-90 deg in the world on every frame of the window.
  auto spans = [&](int f, const glm::dvec3& after) {
    for (int i = f; i <= std::min(f + window, n - 1); ++i) {
      const double a = angle_between(torso_at[f] * before, torso_at[i] * after) / kDeg;
      if (a < 10.0 || a > 90.0) return false;
    }
    return true;
  };
  int next = static_cast<int>(std::lround(0.6 * fps));
  for (int k = 0;; ++k) {
    int f = next;
    const glm::dvec2 d = truth_directions()[k % truth_directions().size()];
    const glm::dvec3 after = torso_direction(*head, still, d);
    if (schedule == TruthSchedule::world_span)
      while (f + static_cast<int>(spacing * fps) < n && !spans(f, after)) ++f;
    if (f + static_cast<int>(spacing * fps) >= n) break;
    before = after;
    next = schedule == TruthSchedule::on_torso
               ? static_cast<int>(std::lround((0.6 + (k + 1) * spacing) * fps))
               : f + static_cast<int>(std::lround(spacing * fps));
    compute_chain_pose(t.skeleton, head->chain, t.motion.frame(f), scale, pose);
    const glm::dvec3 mid =
        pose.start[head->bone] + pose.rotation[head->bone] * head->eye_mid_offset;
    const glm::dvec3 p =
        mid + 40.0 * head->length * torso_direction(*head, pose.rotation[torso], d);
    starts.push_back(f);
    offsets.push_back(glm::transpose(pose.rotation[torso]) * (p - pose.start[torso]));
  }
  const int count = static_cast<int>(offsets.size());
  EnvironmentTrack& track = t.targets;
  track.object_count = count;
  track.frame_count = n;
  for (int o = 0; o < count; ++o) track.names.push_back("t" + std::to_string(o));
  track.position.assign(static_cast<size_t>(n) * count, glm::dvec3(0.0));
  track.radius.assign(static_cast<size_t>(n) * count, head->length);
  track.velocity.assign(static_cast<size_t>(n) * count, glm::dvec3(0.0));
  track.present.assign(static_cast<size_t>(n) * count, 0);
  for (int o = 0; o < count; ++o) {
    const int last = o + 1 < count ? starts[o + 1] : n;
    for (int f = starts[o]; f < last; ++f) {
      compute_chain_pose(t.skeleton, head->chain, t.motion.frame(f), scale, pose);
      track.position[static_cast<size_t>(f) * count + o] =
          pose.start[torso] + pose.rotation[torso] * offsets[o];
      track.present[static_cast<size_t>(f) * count + o] = 1;
    }
  }
  NaturalSolver solver(t.skeleton, *head, t.params, scale);
  solver.reset();
  GazeFrame g, prev;
  double last_start = -1.0;
  auto mean_dir = [](const GazeFrame& x) { return glm::normalize(x.eye_dir[0] + x.eye_dir[1]); };
  glm::dvec3 from(0.0);
  bool landing = false;
  for (int f = 0; f < n; ++f) {
    prev = g;
    solver.step(t.motion.frame(f), track.frame(f), g);
    const ShiftTiming& st = solver.last_shift();
    if (st.eye_start != last_start && g.target >= 0) {
      last_start = st.eye_start;
      t.shifts.push_back({static_cast<int>(std::lround(st.head_start * fps)), g.target});
      from = f > 0 ? mean_dir(prev) : mean_dir(g);
      landing = true;
    }
    if (landing) {
      const glm::dvec3 p = t.target_at(t.shifts.back(), f);
      if (angle_between(g.eye_dir[0], p - g.eye_centre[0]) <= 2.0 * kDeg &&
          angle_between(g.eye_dir[1], p - g.eye_centre[1]) <= 2.0 * kDeg) {
        t.shifts.back().world_amplitude = angle_between(from, mean_dir(g)) / kDeg;
        t.shifts.back().landed = f;
        landing = false;
      }
    }
  }
  // Noise and sway on the gazed head and upper neck: rx pitches, ry yaws on CMU skeletons.
  const BoneChannels& hc = t.skeleton.channels(head->bone);
  const BoneChannels& uc =
      t.skeleton.channels(chain.count > 1 ? chain.bone[chain.count - 2] : head->bone);
  for (int f = 0; f < n; ++f) {
    const double time = f / fps;
    const double noise = std::sqrt(2.0) * std::sin(2.0 * M_PI * 3.0 * time);
    const double sway = 3.0 * std::sin(2.0 * M_PI * 0.2 * time);
    double* v = t.motion.frame(f);
    for (int r = 0; r < hc.rot_count; ++r)
      if (hc.rot_axis[r] <= 1) v[hc.rot_channel[r]] += noise * kDeg / scale;
    for (int r = 0; r < uc.rot_count; ++r)
      if (uc.rot_axis[r] != 1) v[uc.rot_channel[r]] += sway * kDeg / scale;
  }
  return t;
}

}  // namespace glance::test
