#include "scene_args.h"

#include <cstdio>

#include "clip_loader.h"

namespace glance::cli {

void add_scene_options(std::set<std::string>& options) {
  for (const char* name : {"asf", "amc", "env", "scene"}) options.insert(name);
}

SceneFiles scene_files(const Args& args) {
  return {args.get_or("asf", ""), args.get_or("amc", ""), args.get_or("env", ""),
          args.get_or("scene", "")};
}

std::optional<Scene> load_scene_or_report(const SceneFiles& files, const GazeParams& params,
                                          FileAccess access) {
  auto scene = load_scene(files, SceneLoadOptions{params, access});
  if (!scene) {
    report(scene.error().str());
    return std::nullopt;
  }
  for (const SceneCharacter& c : scene->characters)
    for (const std::string& w : c.motion.warnings)
      std::fprintf(stderr, "glance-cli: %s: warning: %s\n", c.amc_path.c_str(), w.c_str());
  return std::move(*scene);
}

}  // namespace glance::cli
