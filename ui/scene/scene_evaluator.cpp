#include "ui/scene/scene_evaluator.h"

#include <algorithm>

#include <glm/trigonometric.hpp>

namespace glance::scene {

namespace {

// A pose of the character's ASF space, moved into the world by its placement.
void place(const ScenePlacement& p, Pose& pose) {
  for (size_t b = 0; b < pose.start.size(); ++b) {
    pose.start[b] = p.to_world(pose.start[b]);
    pose.end[b] = p.to_world(pose.end[b]);
    pose.rotation[b] = p.rotation * pose.rotation[b];
  }
}

}  // namespace

void SceneEvaluator::prepare(const Scene& scene, const GazeParams& params) {
  prepare(scene, std::vector<GazeParams>(scene.world.characters.size(), params));
}

void SceneEvaluator::prepare(const Scene& scene, const std::vector<GazeParams>& params,
                             const SceneGazeOptions& options) {
  gaze_.reset();
  gaze_error_.clear();
  last_frame_ = -2;
  stateful_ = false;
  for (const GazeParams& p : params) stateful_ = stateful_ || p.model != GazeModel::thesis;
  if (!scene.is_multi()) {
    gaze_error_ = "not a scene";
    return;
  }
  auto g = SceneGaze::create(scene.world, params, options);
  if (!g) {
    gaze_error_ = g.error().str();
    return;
  }
  gaze_ = std::make_unique<SceneGaze>(std::move(g.value()));
}

void SceneEvaluator::evaluate(const Scene& scene, int frame, std::vector<FrameView>& views) {
  const glance::Scene& world = scene.world;
  const int characters = static_cast<int>(world.characters.size());
  views.resize(static_cast<size_t>(characters));
  const int n = scene.frame_count();
  frame = n > 0 ? std::clamp(frame, 0, n - 1) : 0;
  if (gaze_) {
    if (frame != last_frame_ + 1) {
      // A jump: stateful models depend on every earlier frame; step the frames in between
      // (forward) or replay from frame 0 (backward).
      const bool back = last_frame_ < 0 || frame <= last_frame_;
      if (back) gaze_->reset();
      if (stateful_)
        for (int f = back ? 0 : last_frame_ + 1; f < frame; ++f) gaze_->step(f);
    }
    gaze_->step(frame);
    last_frame_ = frame;
  }
  for (int c = 0; c < characters; ++c) {
    const SceneCharacter& ch = world.characters[static_cast<size_t>(c)];
    FrameView& v = views[static_cast<size_t>(c)];
    v.frame = frame;
    v.objects.clear();
    const int bones = ch.skeleton.bone_count();
    if (static_cast<int>(v.pose.start.size()) != bones) {
      v.pose.resize(bones);
      v.original_pose.resize(bones);
    }
    const int cf = std::min(frame, ch.motion.frame_count() - 1);
    const double scale = ch.motion.angle_scale();
    compute_pose(ch.skeleton, ch.motion.frame(cf), scale, v.original_pose);
    compute_pose(ch.skeleton, gaze_ ? gaze_->channels(c) : ch.motion.frame(cf), scale, v.pose);
    place(ch.placement, v.original_pose);
    place(ch.placement, v.pose);
    GazeView& g = v.gaze;
    g.valid = gaze_ != nullptr;
    g.fixated = false;
    g.target = -1;
    g.target_name.assign("-");
    if (!gaze_) continue;
    const GazeFrame& gf = gaze_->gaze(c);
    g.fixated = gf.state == GazeState::fixated;
    g.target = gf.target;
    const std::vector<std::string>& names = gaze_->target_names(c);
    if (g.fixated && gf.target >= 0 && gf.target < static_cast<int>(names.size()))
      g.target_name.assign(names[static_cast<size_t>(gf.target)]);
    g.fixation = gf.fix;
    for (int e = 0; e < 2; ++e) {
      g.eye_center[e] = gf.eye_centre[e];
      g.eye_dir[e] = gf.eye_dir[e];
    }
    g.head_yaw_deg = glm::degrees(gf.head_yaw);
    g.head_pitch_deg = glm::degrees(gf.head_pitch);
    const HeadFrame& head = gaze_->head(c);
    const glm::dmat3& r = v.pose.rotation[static_cast<size_t>(head.bone)];
    g.head_left = r * head.left;
    g.head_up = r * head.up;
    g.head_forward = r * head.forward;
    g.captured_forward = v.original_pose.rotation[static_cast<size_t>(head.bone)] * head.forward;
    g.head_origin = 0.5 * (g.eye_center[0] + g.eye_center[1]);
  }
  // The world's objects, once (in views[0]), highlighted when any character fixates them.
  if (characters > 0 && frame < scene.track.frame_count) {
    const EnvironmentFrame env = scene.track.frame(frame);
    for (int o = 0; o < env.count; ++o) {
      if (!env.present[o]) continue;
      bool attended = false;  // targets list the objects first, so indices agree
      for (const FrameView& v : views)
        attended = attended || (v.gaze.fixated && v.gaze.target == o);
      views[0].objects.push_back({env.position[o], env.radius[o], o, attended});
    }
  }
}

}  // namespace glance::scene
