#pragma once
// The scene arguments augment and render share: a lone clip (--asf A --amc M [--env E]) or a
// scene (--scene S), loaded through the core's one loader with errors and load warnings
// printed the glance-cli way.

#include <optional>
#include <set>
#include <string>

#include "args.h"
#include "core/gaze/gaze_params.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"

namespace glance::cli {

// Adds asf, amc, env and scene to `options` (for Args' constructor).
void add_scene_options(std::set<std::string>& options);
// The files `args` name.
SceneFiles scene_files(const Args& args);
// Loads them with `params` for every character; prints the error ("glance-cli: file:line:
// message") and returns nullopt on failure, prints each motion's load warnings otherwise.
std::optional<Scene> load_scene_or_report(const SceneFiles& files, const GazeParams& params,
                                          FileAccess access);

}  // namespace glance::cli
