#include "core/scene/scene_loader.h"

#include <filesystem>
#include <map>
#include <optional>
#include <utility>

#include "core/io/asf_reader.h"
#include "core/io/environment_reader.h"
#include "core/io/file_io.h"
#include "core/scene/scene_environment.h"
#include "core/util/parallel_for.h"

namespace glance {

namespace {

namespace fs = std::filesystem;

// "<what> file '<path>' not found" when `path` is not a readable regular file, else "".
std::string missing(const char* what, const std::string& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return "";
  return std::string(what) + " file '" + path + "' " +
         (fs::exists(path, ec) ? "is not a regular file" : "not found");
}

// One neutral frame (all channels zero), so a skeleton without motion still has a pose.
Motion neutral_motion(const Skeleton& skeleton) {
  Motion m;
  m.channel_count = skeleton.channel_count();
  m.values.assign(static_cast<std::size_t>(m.channel_count), 0.0);
  m.frame_numbers = {1};
  m.angle_unit = skeleton.asf_angle_unit();
  return m;
}

// Reads an ASF into `c`: its skeleton and its metres per unit.
Expected<void> load_skeleton(const std::string& path, SceneCharacter& c) {
  auto text = read_file(path);
  if (!text) return text.error();
  auto desc = parse_asf(*text, path);
  if (!desc) return desc.error();
  auto skeleton = build_skeleton(*desc);
  if (!skeleton) return skeleton.error();
  c.skeleton = std::move(*skeleton);
  c.metres_per_unit = metres_per_asf_unit(desc->units.length, desc->units.length_word);
  return {};
}

// The file name without folders and extension ("walk" for "/a/b/walk.amc").
std::string stem_of(const std::string& path) { return fs::path(path).stem().string(); }

// The share of a load that reading motions takes (sampling the environment the rest).
constexpr double kMotionShare = 0.95;

void finish(Scene& scene, const SceneLoadOptions& options) {
  scene.fps = options.params.fps;
  for (SceneCharacter& c : scene.characters) c.params = options.params;
  sample_scene_environment(scene);
  if (options.progress) options.progress->report(1.0);
}

// The one character of a lone clip: its skeleton and, if named, its motion.
Expected<SceneCharacter> load_character(const SceneFiles& files, const SceneLoadOptions& options) {
  SceneCharacter c;
  c.name = stem_of(files.amc.empty() ? files.asf : files.amc);
  c.asf_path = files.asf;
  c.amc_path = files.amc;
  if (auto loaded = load_skeleton(files.asf, c); !loaded) return loaded.error();
  if (!files.amc.empty()) {
    if (options.progress) options.progress->set_part(0.0, kMotionShare);
    auto motion = load_amc(files.amc, c.skeleton, options.access, options.progress);
    if (!motion) return motion.error();
    c.motion = std::move(*motion);
  } else {
    c.motion = neutral_motion(c.skeleton);
    c.has_motion = false;
  }
  return c;
}

Expected<Scene> load_clip(const SceneFiles& files, const SceneLoadOptions& options) {
  Scene scene;
  if (!files.amc.empty() && files.asf.empty())
    return Error{files.amc, 0, "a motion needs a skeleton: open an ASF file first"};
  // The environment does not depend on the clip: it is read on another core meanwhile. The
  // clip's error, if any, is still the one reported.
  std::optional<Expected<SceneCharacter>> character;
  std::optional<Expected<Environment>> env;
  parallel_for(files.environment.empty() ? 1 : 2, [&](std::size_t task) {
    if (task == 0 && !files.asf.empty()) character.emplace(load_character(files, options));
    if (task == 1) env.emplace(load_environment(files.environment));
  });
  if (character) {
    if (!*character) return character->error();
    scene.characters.push_back(std::move(**character));
  }
  if (env) {
    if (!*env) return env->error();
    scene.environment_path = files.environment;
    scene.environment = std::move(**env);
    if (auto bones = check_attachments(scene); !bones) return bones.error();
    if (auto names = check_directives(scene); !names) return names.error();
  }
  finish(scene, options);
  return scene;
}

}  // namespace

Expected<Scene> load_scene(const SceneFiles& files, const SceneLoadOptions& options) {
  if (files.scene.empty()) return load_clip(files, options);
  auto text = read_file(files.scene);
  if (!text) return text.error();
  auto desc = parse_scene(*text, files.scene);
  if (!desc) return desc.error();
  return load_scene(*desc, options);
}

Expected<Scene> load_scene(const SceneDesc& desc, const SceneLoadOptions& options) {
  Scene scene;
  scene.file = desc.file;
  // Characters often share an ASF and a clip: each file is read once and copied.
  std::map<std::string, int> skeleton_of;  // asf path -> first character with it
  std::map<std::pair<std::string, std::string>, int> motion_of;  // (asf, amc) -> character
  scene.characters.reserve(desc.characters.size());
  for (const SceneCharacterLine& line : desc.characters) {
    auto fail = [&](const std::string& message) {
      return Error{desc.file, line.line, "character '" + line.name + "': " + message};
    };
    SceneCharacter c;
    c.name = line.name;
    c.asf_path = line.asf_path;
    c.amc_path = line.amc_path;
    c.line = line.line;
    c.placement = line.placement;
    if (auto it = skeleton_of.find(line.asf_path); it != skeleton_of.end()) {
      c.skeleton = scene.characters[it->second].skeleton;
      c.metres_per_unit = scene.characters[it->second].metres_per_unit;
    } else {
      if (std::string m = missing("ASF", line.asf_path); !m.empty()) return fail(m);
      if (auto loaded = load_skeleton(line.asf_path, c); !loaded) return fail(loaded.error().str());
      skeleton_of.emplace(line.asf_path, static_cast<int>(scene.characters.size()));
    }
    const auto key = std::make_pair(line.asf_path, line.amc_path);
    if (auto it = motion_of.find(key); it != motion_of.end()) {
      c.motion = scene.characters[it->second].motion;
    } else {
      if (std::string m = missing("AMC", line.amc_path); !m.empty()) return fail(m);
      if (options.progress) {
        const double n = static_cast<double>(desc.characters.size());
        const double i = static_cast<double>(scene.characters.size());
        options.progress->set_part(kMotionShare * i / n, kMotionShare * (i + 1) / n);
      }
      auto m = load_amc(line.amc_path, c.skeleton, options.access, options.progress);
      if (!m) return fail(m.error().str());
      c.motion = std::move(*m);
      motion_of.emplace(key, static_cast<int>(scene.characters.size()));
    }
    scene.characters.push_back(std::move(c));
  }
  if (!desc.environment_path.empty()) {
    auto fail = [&](const std::string& message) {
      return Error{desc.file, desc.environment_line, message};
    };
    if (std::string m = missing("environment", desc.environment_path); !m.empty()) return fail(m);
    auto env = load_environment(desc.environment_path);
    if (!env) return fail("environment: " + env.error().str());
    for (const EnvironmentObject& o : env->objects) {
      const int c = scene.find(o.name);
      if (c >= 0)
        return Error{desc.file, scene.characters[c].line,
                     "character '" + o.name + "' has the name of an object of " +
                         desc.environment_path + " (character targets are named after characters)"};
    }
    scene.environment_path = desc.environment_path;
    scene.environment = std::move(*env);
    if (auto bones = check_attachments(scene); !bones)
      return fail("environment: " + bones.error().str());
    if (auto names = check_directives(scene); !names)
      return fail("environment: " + names.error().str());
  }
  finish(scene, options);
  return scene;
}

Expected<Scene> load_scene_file(const std::string& path) {
  return load_scene(SceneFiles{"", "", "", path});
}

}  // namespace glance
