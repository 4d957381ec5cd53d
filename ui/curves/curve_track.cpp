#include "ui/curves/curve_track.h"

#include <algorithm>
#include <cmath>

#include <glm/trigonometric.hpp>

#include "core/evaluate/gaze_evaluator.h"
#include "core/gaze/infer/head_signal.h"
#include "core/gaze/infer/scene_inference.h"
#include "core/gaze/infer/shift_detector.h"
#include "core/kinematics/batch_pose.h"
#include "core/kinematics/pose.h"
#include "ui/scene/scene_draw.h"

namespace glance::curves {

namespace {

// Heading (about +Y, from +Z toward +X) and pitch of world direction `d`, degrees.
void heading_pitch(const glm::dvec3& d, double& yaw, double& pitch) {
  yaw = glm::degrees(std::atan2(d.x, d.z));
  pitch = glm::degrees(std::asin(std::clamp(d.y, -1.0, 1.0)));
}

// `angle` plus whole turns, so that it lies within half a turn of `near`.
double unwrap(double angle, double near) {
  return angle - 360.0 * std::round((angle - near) / 360.0);
}

void size_track(CurveTrack& t, int n) {
  const std::size_t frames = static_cast<std::size_t>(n);
  for (auto* v : {&t.added_yaw, &t.added_pitch, &t.world_yaw[0], &t.world_yaw[1], &t.world_pitch[0],
                  &t.world_pitch[1], &t.eye_yaw[0], &t.eye_yaw[1], &t.eye_pitch[0], &t.eye_pitch[1],
                  &t.blink})
    v->assign(frames, 0.0);
  t.target.assign(frames, -1);
}

// The inferred target whose frames start at scene frame `first` (the fixation a shift leads to
// begins head_latency before the head's onset), -1 when none does (deleted, or never made).
int inferred_target_from(const Scene& scene, const CurveTrack& t, int first) {
  const EnvironmentTrack& objects = scene.objects;
  if (first < 0 || first >= objects.frame_count) return -1;
  const auto present = [&](int f, int o) {
    return objects.present[static_cast<std::size_t>(f) * objects.object_count + o] != 0;
  };
  for (int o = 0; o < objects.object_count && o < static_cast<int>(t.targets.size()); ++o)
    if (is_inferred_target_name(t.targets[o].name) && present(first, o) &&
        (first == 0 || !present(first - 1, o)))
      return o;
  return -1;
}

// What the gaze inference sees in the character's captured head, when the environment holds
// inferred targets: the detector's speed signal and its shifts, rerun (a signal pass) with the
// character's current parameters.
void add_inferred_shifts(const Scene& scene, const GazeEvaluator& gaze, int character,
                         CurveTrack& out) {
  out.inferred = false;
  out.shift_speed.clear();
  out.shifts.clear();
  const SceneCharacter& ch = scene.characters[static_cast<std::size_t>(character)];
  const bool has_inferred = std::any_of(out.targets.begin(), out.targets.end(), [](const auto& r) {
    return !r.character && is_inferred_target_name(r.name);
  });
  if (!has_inferred || !ch.has_motion || ch.motion.frame_count() == 0) return;
  const GazeParams& params = gaze.params(character);
  HeadSignal signal;
  HeadSignalPass pass(ch.skeleton, gaze.head(character), params.natural, params.fps);
  pass.run(ch.motion, signal);
  std::vector<GazeShift> shifts;
  detect_shifts(signal, params.natural, shifts);

  out.inferred = true;
  out.onset_velocity = params.natural.infer_onset_velocity;
  const int n = out.frame_count;
  out.shift_speed.resize(static_cast<std::size_t>(n));
  for (int f = 0; f < n; ++f)
    out.shift_speed[f] = glm::degrees(signal.speed[gaze.clip_frame(character, f)]);
  // Clip frame i is scene frame i (as the inferred targets' keys have it).
  const int latency = static_cast<int>(std::lround(params.natural.head_latency * params.fps));
  for (const GazeShift& s : shifts) {
    if (s.onset >= n) break;
    ShiftBand band;
    band.frames = {s.onset, std::min(s.end, n - 1)};
    band.peak = std::min(s.peak, n - 1);
    band.amplitude = glm::degrees(s.amplitude);
    const int t = inferred_target_from(scene, out, std::max(s.onset - latency, 0));
    if (t >= 0) band.target = out.targets[static_cast<std::size_t>(t)].name;
    out.shifts.push_back(std::move(band));
  }
}

}  // namespace

void CurveTrack::range(const std::vector<double>& values, int first, int last, double& lo,
                       double& hi) {
  lo = hi = 0.0;
  first = std::max(first, 0);
  last = std::min(last, static_cast<int>(values.size()) - 1);
  if (first > last) return;
  const auto [a, b] = std::minmax_element(values.begin() + first, values.begin() + last + 1);
  lo = *a;
  hi = *b;
}

std::vector<FrameSpan> spans_of(const std::vector<int>& target, int t) {
  std::vector<FrameSpan> out;
  const int n = static_cast<int>(target.size());
  for (int f = 0; f < n; ++f) {
    if (target[f] != t) continue;
    if (!out.empty() && out.back().last == f - 1) {
      out.back().last = f;
    } else {
      out.push_back({f, f});
    }
  }
  return out;
}

Expected<void> compute_curve_track(const Scene& scene, int character, CurveTrack& out,
                                   CurveProgress* progress) {
  if (character < 0 || character >= static_cast<int>(scene.characters.size()))
    return Error{scene.file, 0, "no character " + std::to_string(character) + " to plot"};
  auto created = GazeEvaluator::create(scene);
  if (!created) return created.error();
  GazeEvaluator& gaze = *created;
  const SceneCharacter& ch = scene.characters[static_cast<std::size_t>(character)];
  const HeadFrame& head = gaze.head(character);
  const GazeParams& params = gaze.params(character);
  const int n = gaze.frame_count();

  out.character = character;
  out.name = ch.name;
  out.frame_count = n;
  out.fps = scene.fps;
  out.model = params.model;
  if (params.model == GazeModel::natural) {
    const NaturalParams& np = params.natural;
    out.eye_yaw_min[0] = -np.omr_in;  // the left eye: inward is negative yaw
    out.eye_yaw_max[0] = np.omr_out;
    out.eye_yaw_min[1] = -np.omr_out;
    out.eye_yaw_max[1] = np.omr_in;
    out.eye_pitch_min = -np.omr_down;
    out.eye_pitch_max = np.omr_up;
  } else {
    for (int e = 0; e < 2; ++e) out.eye_yaw_min[e] = -params.eye_limit;
    for (int e = 0; e < 2; ++e) out.eye_yaw_max[e] = params.eye_limit;
    out.eye_pitch_min = -params.eye_limit;
    out.eye_pitch_max = params.eye_limit;
  }
  out.eye_limit = std::max({out.eye_yaw_max[0], -out.eye_yaw_min[0], out.eye_yaw_max[1],
                            -out.eye_yaw_min[1], out.eye_pitch_max, -out.eye_pitch_min});
  out.frame_numbers = scene.frame_numbers();
  out.frame_numbers.resize(static_cast<std::size_t>(n));
  size_track(out, n);

  const std::vector<std::string>& names = gaze.target_names(character);
  const int objects = scene.objects.object_count;
  out.targets.assign(names.size(), TargetRow{});
  for (std::size_t t = 0; t < names.size(); ++t) {
    TargetRow& row = out.targets[t];
    row.name = names[t];
    row.character = static_cast<int>(t) >= objects;
    row.color = row.character
                    ? scene::colors::bone
                    : scene::object_color(static_cast<int>(t), is_inferred_target_name(row.name));
  }

  // The look and ignore lines directing this character's gaze, as spans of scene frames on
  // their target's row (a line naming this character itself has no row).
  for (const GazeDirective& d : scene.environment.directives) {
    if (d.kind == DirectiveKind::priority || !(d.who.empty() || d.who == ch.name)) continue;
    const auto t = std::find(names.begin(), names.end(), d.name) - names.begin();
    if (t >= static_cast<long>(names.size())) continue;
    const auto first =
        std::lower_bound(out.frame_numbers.begin(), out.frame_numbers.end(), d.first);
    const auto last = std::upper_bound(out.frame_numbers.begin(), out.frame_numbers.end(), d.last);
    if (first >= last) continue;
    const FrameSpan span{static_cast<int>(first - out.frame_numbers.begin()),
                         static_cast<int>(last - out.frame_numbers.begin()) - 1};
    TargetRow& row = out.targets[static_cast<std::size_t>(t)];
    (d.kind == DirectiveKind::look ? row.look : row.ignore).push_back(span);
  }

  Pose pose;
  pose.resize(ch.skeleton.bone_count());
  const double scale = ch.motion.angle_scale();
  std::vector<double> channels(static_cast<std::size_t>(ch.motion.channel_count));
  GazeFrame g;
  // The captured head chain of the clip's frames, posed eight at a time (as augment does).
  ChainBatchPoser chain_poser(ch.skeleton, head.chain);
  const auto head_at = std::find(head.chain.begin(), head.chain.end(), head.bone);
  const bool batched = chain_poser.valid() && head_at != head.chain.end();
  const std::size_t head_k = static_cast<std::size_t>(head_at - head.chain.begin());
  gaze.reset();
  for (int f = 0; f < n; ++f) {
    if ((f & 255) == 0 && progress) {
      if (progress->cancelled.load(std::memory_order_relaxed)) return Error{"", 0, "cancelled"};
      progress->frames_done.store(f, std::memory_order_relaxed);
    }
    const int clip_f = gaze.clip_frame(character, f);
    const double* captured = ch.motion.frame(clip_f);
    std::copy(captured, captured + channels.size(), channels.begin());
    const BonePose* posed = batched ? chain_poser.pose_of(ch.motion, clip_f) : nullptr;
    // The head's world heading before and after the gaze turns it.
    for (int k = 0; k < 2; ++k) {
      glm::dmat3 head_rotation;
      if (k == 0 && posed) {
        head_rotation = posed[head_k].rotation;
      } else {
        if (k == 1) gaze.step_character(character, f, channels.data(), posed, g);
        compute_chain_pose(ch.skeleton, head.chain, channels.data(), scale, pose);
        head_rotation = pose.rotation[head.bone];
      }
      const glm::dvec3 forward = ch.placement.dir_to_world(head_rotation * head.forward);
      double yaw = 0.0, pitch = 0.0;
      heading_pitch(forward, yaw, pitch);
      // The captured heading follows its own previous frame; the gazed one stays within half
      // a turn of the captured one, so that the two curves never part by a whole turn.
      const double near = k == 0 ? (f > 0 ? out.world_yaw[0][f - 1] : 0.0) : out.world_yaw[0][f];
      out.world_yaw[k][f] = unwrap(yaw, near);
      out.world_pitch[k][f] = pitch;
    }
    out.added_yaw[f] = glm::degrees(g.head_yaw);
    out.added_pitch[f] = glm::degrees(g.head_pitch);
    for (int e = 0; e < 2; ++e) {
      out.eye_yaw[e][f] = glm::degrees(g.eye_yaw[e]);
      out.eye_pitch[e][f] = glm::degrees(g.eye_pitch[e]);
    }
    out.blink[f] = g.blink;
    out.target[f] = g.state == GazeState::fixated ? g.target : -1;
  }
  for (std::size_t t = 0; t < out.targets.size(); ++t)
    out.targets[t].fixated = spans_of(out.target, static_cast<int>(t));
  add_inferred_shifts(scene, gaze, character, out);
  if (progress) progress->frames_done.store(n, std::memory_order_relaxed);
  return {};
}

}  // namespace glance::curves
