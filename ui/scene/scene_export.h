#pragma once
// The viewer's exports: the modified AMC and the eye CSV of a whole scene, produced by the
// same core augment run and writers as `glance-cli augment`, so both give the same bytes.

#include <string>
#include <utility>
#include <vector>

#include "core/augment/scene_augment.h"
#include "core/gaze/gaze_params.h"
#include "core/util/error.h"
#include "ui/scene/scene.h"

namespace glance::scene {

// The AMC text of the scene's motion with the gaze applied; fails without a motion.
Expected<std::string> modified_amc_text(const Scene& scene, const GazeParams& params);
// The eye CSV text for the scene's motion; fails without a motion.
Expected<std::string> eye_csv_text(const Scene& scene, const GazeParams& params);

// For a multi-character scene: every character's files as glance-cli augment --scene writes
// them into its --out-dir: ("<name>.amc", text) and ("<name>-eyes.csv", text), in scene order.
// Fails without a scene or when the gaze cannot run.
Expected<std::vector<std::pair<std::string, std::string>>> scene_export_files(
    const Scene& scene, const GazeParams& params);
// The same with `params[c]` for character c (one per character) and scene `options`.
Expected<std::vector<std::pair<std::string, std::string>>> scene_export_files(
    const Scene& scene, const std::vector<GazeParams>& params,
    const SceneGazeOptions& options = {});

}  // namespace glance::scene
