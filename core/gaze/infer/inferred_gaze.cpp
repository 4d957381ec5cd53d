#include "core/gaze/infer/inferred_gaze.h"

#include <algorithm>
#include <cmath>

#include "core/gaze/head_frame.h"
#include "core/gaze/natural/eye_range.h"
#include "core/kinematics/pose.h"
#include "core/scene/scene_environment.h"

namespace glance {

namespace {

constexpr double kRad = M_PI / 180.0;

// Whether both eyes can point along `local` (a direction in the head's frame): its yaw and
// pitch inside each eye's range.
bool in_both_eyes_range(const HeadFrame& head, const EyeRange& range, const glm::dvec3& local) {
  double yaw, pitch;
  head_yaw_pitch(head, local, yaw, pitch);
  for (int e = 0; e < 2; ++e) {
    double y = yaw, p = pitch;
    if (range.clamp(e, 1.0, y, p)) return false;
  }
  return true;
}

// Ends each fixation where the captured head has carried its target out of the eyes' range
// after the shift: the body turned the head away without a head movement of its own that the
// detector would see (a spin, a turn with the head still on the torso), so the actor no longer
// looks at it; the eyes would otherwise wait on the edge of their range, the other eye turned
// in beyond the target, until the next shift. A fixation keeps at least infer_min_fixation.
void end_fixations_out_of_range(const Skeleton& skeleton, const HeadFrame& head,
                                const Motion& motion, const NaturalParams& np, double fps,
                                std::vector<InferredFixation>& fixations, Pose& pose) {
  const EyeRange range = EyeRange::from(np);
  const int hold = std::max(2, static_cast<int>(std::lround(np.infer_min_fixation * fps)));
  for (InferredFixation& f : fixations) {
    for (int i = std::max(f.shift.end, f.first + hold); i <= f.last; ++i) {
      compute_chain_pose(skeleton, head.chain, motion.frame(i), motion.angle_scale(), pose);
      const glm::dmat3& r = pose.rotation[head.bone];
      const glm::dvec3 eye = pose.start[head.bone] + r * head.eye_mid_offset;
      if (!in_both_eyes_range(head, range, glm::transpose(r) * (f.target.position - eye))) {
        f.last = i - 1;
        break;
      }
    }
  }
}

}  // namespace

std::string inferred_target_name(int n) { return "gaze" + std::to_string(n); }

Expected<InferredGaze> infer_gaze(const Skeleton& skeleton, const Motion& motion,
                                  const GazeParams& params, const EnvironmentTrack& local) {
  if (motion.frame_count() == 0) return Error{"", 0, "no frames to infer gaze from"};
  auto head = build_head_frame(skeleton, params);
  if (!head) return head.error();
  const NaturalParams& np = params.natural;
  const double fps = params.fps;

  InferredGaze g;
  HeadSignalPass pass(skeleton, *head, np, fps);
  pass.run(motion, g.signal);
  std::vector<GazeShift> shifts;
  detect_shifts(g.signal, np, shifts);
  g.ground = find_ground_plane(skeleton, *head, motion);

  const int n = motion.frame_count();
  const int latency = static_cast<int>(std::lround(np.head_latency * fps));
  Pose pose;
  pose.resize(skeleton.bone_count());
  for (const GazeShift& s : shifts) {
    const int first = std::max(s.onset - latency, 0);
    if (!g.fixations.empty() && first <= g.fixations.back().first + 1) continue;
    compute_chain_pose(skeleton, head->chain, motion.frame(s.end), motion.angle_scale(), pose);
    const glm::dmat3& r = pose.rotation[head->bone];
    const glm::dvec3 eye = pose.start[head->bone] + r * head->eye_mid_offset;
    const int scene_frame = std::min(s.end, std::max(local.frame_count - 1, 0));
    const EnvironmentFrame objects =
        local.frame_count > 0 ? local.frame(scene_frame) : EnvironmentFrame{};
    InferredFixation f;
    f.shift = s;
    f.first = first;
    f.target =
        place_target(eye, r * head->forward, head->length, g.ground, objects, np.infer_snap * kRad);
    if (f.target.object >= 0) f.snapped_to = local.names[f.target.object];
    f.radius = head->length;
    if (!g.fixations.empty()) g.fixations.back().last = first - 1;
    g.fixations.push_back(std::move(f));
  }
  if (!g.fixations.empty()) g.fixations.back().last = n - 1;
  // The last fixation needs two frames to be a ranged object (one key would make it static).
  if (!g.fixations.empty() && g.fixations.back().last <= g.fixations.back().first) {
    g.fixations.pop_back();
    if (!g.fixations.empty()) g.fixations.back().last = n - 1;
  }
  end_fixations_out_of_range(skeleton, *head, motion, np, fps, g.fixations, pose);
  for (std::size_t i = 0; i < g.fixations.size(); ++i)
    g.fixations[i].name = inferred_target_name(static_cast<int>(i) + 1);
  return g;
}

Expected<InferredGaze> infer_character_gaze(const Scene& scene, int c) {
  const SceneCharacter& ch = scene.characters[c];
  if (!ch.has_motion) return Error{ch.asf_path, 0, "no captured motion to infer gaze from"};
  auto g = infer_gaze(ch.skeleton, ch.motion, ch.params,
                      environment_in_character_space(scene.objects, ch.placement));
  if (!g) return Error{ch.amc_path, 0, g.error().message};
  for (InferredFixation& f : g->fixations)
    f.target.position = ch.placement.to_world(f.target.position);
  return g;
}

Expected<void> add_inferred_targets(Environment& env, const InferredGaze& gaze,
                                    const std::vector<int>& frame_numbers, const std::string& who) {
  for (const InferredFixation& f : gaze.fixations)
    for (const EnvironmentObject& o : env.objects)
      if (o.name == f.name)
        return Error{env.file, o.line,
                     "object '" + f.name +
                         "' already exists: inferred targets are named gaze1, gaze2, ... (rename "
                         "it, or leave out the gaze inference)"};
  for (const InferredFixation& f : gaze.fixations) {
    EnvironmentObject o;
    o.name = f.name;
    for (int frame : {f.first, f.last})
      o.keys.push_back({frame_numbers[frame], f.target.position, f.radius});
    env.objects.push_back(std::move(o));
    env.directives.push_back(
        {DirectiveKind::look, frame_numbers[f.first], frame_numbers[f.last], f.name, 1.0, 0, who});
  }
  return {};
}

}  // namespace glance
