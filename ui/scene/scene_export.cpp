#include "ui/scene/scene_export.h"

#include "core/augment/augment.h"
#include "core/augment/scene_augment.h"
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
                        eye_csv_has_blink(params.model));
}

Expected<std::vector<std::pair<std::string, std::string>>> scene_export_files(
    const Scene& scene, const GazeParams& params) {
  return scene_export_files(scene, std::vector<GazeParams>(scene.world.characters.size(), params));
}

Expected<std::vector<std::pair<std::string, std::string>>> scene_export_files(
    const Scene& scene, const std::vector<GazeParams>& params, const SceneGazeOptions& options) {
  if (!scene.is_multi()) return Error{"", 0, "not a scene"};
  auto results = augment_scene(scene.world, params, options);
  if (!results) return results.error();
  std::vector<std::pair<std::string, std::string>> files;
  for (size_t c = 0; c < results->size(); ++c) {
    const SceneCharacterGaze& r = (*results)[c];
    const SceneCharacter& ch = scene.world.characters[c];
    files.emplace_back(r.name + ".amc", format_amc(r.motion, ch.skeleton));
    files.emplace_back(r.name + "-eyes.csv",
                       format_eye_csv(r.track, r.motion.frame_numbers, r.target_names,
                                      eye_csv_has_blink(params[c].model)));
  }
  return files;
}

}  // namespace glance::scene
