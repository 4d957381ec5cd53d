#include "core/augment/augment.h"

#include "core/gaze/head_frame.h"
#include "core/gaze/solver_factory.h"

namespace glance {

Expected<GazeTrack> augment_motion(const Skeleton& skeleton, const EnvironmentTrack& objects,
                                   const GazeParams& params, Motion& motion) {
  const int frames = motion.frame_count();
  if (objects.frame_count != frames)
    return Error{"", 0,
                 "environment sampled for " + std::to_string(objects.frame_count) +
                     " frames, the clip has " + std::to_string(frames)};
  if (motion.channel_count != skeleton.channel_count())
    return Error{"", 0, "motion and skeleton disagree on the channel count"};
  auto head = build_head_frame(skeleton, params);
  if (!head) return head.error();
  auto solver = make_gaze_solver(skeleton, *head, params, motion.angle_scale());
  if (!solver) return solver.error();

  GazeTrack track;
  track.resize(frames);
  GazeSolver& model = **solver;
  model.reset();
  GazeFrame g;
  for (int f = 0; f < frames; ++f) {
    model.step(motion.frame(f), objects.frame(f), g);
    track.set(f, g);
  }
  return track;
}

}  // namespace glance
