#include "ui/scene/scene_export.h"

#include "core/augment/augment.h"
#include "core/io/amc_writer.h"
#include "core/io/eye_csv_writer.h"

namespace glance::scene {

namespace {

// The modified motion and its gaze track, exactly as glance-cli augment computes them.
Expected<GazeTrack> run(const Scene& scene, const GazeParams& params, Motion& motion) {
  if (!scene.has_motion) return Error{"", 0, "no motion loaded"};
  motion = scene.motion;
  return augment_motion(scene.skeleton, scene.track, params, motion);
}

}  // namespace

Expected<std::string> modified_amc_text(const Scene& scene, const GazeParams& params) {
  Motion motion;
  auto track = run(scene, params, motion);
  if (!track) return track.error();
  return format_amc(motion, scene.skeleton);
}

Expected<std::string> eye_csv_text(const Scene& scene, const GazeParams& params) {
  Motion motion;
  auto track = run(scene, params, motion);
  if (!track) return track.error();
  // The natural model's files carry its blink column, as glance-cli augment writes them.
  return format_eye_csv(*track, motion.frame_numbers, scene.track.names,
                        params.model == GazeModel::natural);
}

}  // namespace glance::scene
