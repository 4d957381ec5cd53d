#include "ui/scene/frame_evaluator.h"

#include <algorithm>

#include <glm/trigonometric.hpp>

#include "core/gaze/gaze_frame.h"
#include "core/gaze/solver_factory.h"

namespace glance::scene {

void FrameEvaluator::prepare(const Scene& scene, const GazeParams& params) {
  solver_.reset();
  gaze_error_.clear();
  last_frame_ = -2;
  channels_.assign(static_cast<size_t>(std::max(scene.motion.channel_count, 0)), 0.0);
  replay_ = channels_;
  stateful_ = params.model != GazeModel::thesis;  // the thesis model keeps nothing between frames
  if (!scene.has_skeleton) {
    gaze_error_ = "no skeleton";
    return;
  }
  auto head = build_head_frame(scene.skeleton, params);
  if (!head) {
    gaze_error_ = head.error().str();
    return;
  }
  head_ = std::move(head.value());
  auto solver = make_gaze_solver(scene.skeleton, head_, params, scene.motion.angle_scale());
  if (!solver) {
    gaze_error_ = solver.error().str();
    return;
  }
  solver_ = std::move(solver.value());
}

void FrameEvaluator::evaluate(const Scene& scene, int frame, FrameView& out) {
  const int n = scene.frame_count();
  frame = n > 0 ? std::clamp(frame, 0, n - 1) : 0;
  out.frame = frame;
  GazeView& g = out.gaze;
  g.valid = false;
  g.fixated = false;
  g.target = -1;
  g.target_name.assign("-");
  out.objects.clear();
  if (n == 0 || !scene.has_skeleton) {
    out.pose.resize(0);
    out.original_pose.resize(0);
    return;
  }
  const Skeleton& sk = scene.skeleton;
  if (static_cast<int>(out.pose.start.size()) != sk.bone_count()) {
    out.pose.resize(sk.bone_count());
    out.original_pose.resize(sk.bone_count());
  }
  const double* original = scene.motion.frame(frame);
  const double scale = scene.motion.angle_scale();
  compute_pose(sk, original, scale, out.original_pose);
  std::copy(original, original + scene.motion.channel_count, channels_.begin());

  const bool have_track = frame < scene.track.frame_count;
  const EnvironmentFrame env = have_track ? scene.track.frame(frame) : EnvironmentFrame{};
  if (solver_) {
    GazeFrame gf;
    if (frame != last_frame_ + 1) {
      // A jump. Stateful models (saccades, head lag) depend on every earlier frame, so the
      // frames in between are stepped (forward jumps: playback skipping frames) or the model
      // is replayed from frame 0 (backward jumps), as augment runs it: the viewer shows
      // exactly what it exports.
      const bool back = last_frame_ < 0 || frame <= last_frame_;
      if (back) solver_->reset();
      if (stateful_) {
        for (int f = back ? 0 : last_frame_ + 1; f < frame; ++f) {
          const double* v = scene.motion.frame(f);
          std::copy(v, v + scene.motion.channel_count, replay_.begin());
          solver_->step(replay_.data(),
                        f < scene.track.frame_count ? scene.track.frame(f) : EnvironmentFrame{},
                        gf);
        }
      }
    }
    last_frame_ = frame;
    solver_->step(channels_.data(), env, gf);
    g.valid = true;
    g.fixated = gf.state == GazeState::fixated;
    g.target = gf.target;
    if (g.fixated && gf.target >= 0 && gf.target < static_cast<int>(scene.track.names.size()))
      g.target_name.assign(scene.track.names[static_cast<size_t>(gf.target)]);
    g.fixation = gf.fix;
    for (int e = 0; e < 2; ++e) {
      g.eye_center[e] = gf.eye_centre[e];
      g.eye_dir[e] = gf.eye_dir[e];
    }
    g.head_yaw_deg = glm::degrees(gf.head_yaw);
    g.head_pitch_deg = glm::degrees(gf.head_pitch);
  }
  compute_pose(sk, channels_.data(), scale, out.pose);
  if (g.valid) {
    const glm::dmat3& r = out.pose.rotation[static_cast<size_t>(head_.bone)];
    g.head_left = r * head_.left;
    g.head_up = r * head_.up;
    g.head_forward = r * head_.forward;
    g.captured_forward =
        out.original_pose.rotation[static_cast<size_t>(head_.bone)] * head_.forward;
    g.head_origin = 0.5 * (g.eye_center[0] + g.eye_center[1]);
  }
  for (int o = 0; o < env.count; ++o)
    if (env.present[o])
      out.objects.push_back({env.position[o], env.radius[o], o, g.fixated && g.target == o});
}

}  // namespace glance::scene
