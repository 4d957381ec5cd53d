#include "core/scene/scene_loader.h"

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <utility>

#include "core/gaze/head_frame.h"
#include "core/io/amc_reader.h"
#include "core/io/amc_source.h"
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

// Keeps the values as read of the bones below the root down to the head, which the gaze
// models turn, while the clip's values are still those read: copied as they are, where a gaze
// run would check each frame's fingerprint (keep_values_as_read()).
void keep_head_chain_as_read(const Skeleton& skeleton, Motion& motion) {
  const int head = find_head_bone(skeleton);
  if (head <= 0) return;
  const std::vector<int> chain = skeleton.chain_to(head);
  keep_values_as_read_just_read(motion, skeleton, std::span(chain).subspan(1));
}

// The one character of a lone clip: its skeleton and, if named, its motion. `on_two_cores`:
// the motion is read on two cores, the second running `beside` (if any) first
// (parse_amc_beside()).
Expected<SceneCharacter> load_character(const SceneFiles& files, const SceneLoadOptions& options,
                                        bool on_two_cores = false,
                                        const std::function<void()>& beside = {}) {
  SceneCharacter c;
  c.name = stem_of(files.amc.empty() ? files.asf : files.amc);
  c.asf_path = files.asf;
  c.amc_path = files.amc;
  if (auto loaded = load_skeleton(files.asf, c); !loaded) return loaded.error();
  if (!files.amc.empty()) {
    if (options.progress) options.progress->set_part(0.0, kMotionShare);
    auto motion = on_two_cores ? load_amc_beside(files.amc, c.skeleton, options.access, beside)
                               : load_amc(files.amc, c.skeleton, options.access, options.progress);
    if (!motion) return motion.error();
    c.motion = std::move(*motion);
    keep_head_chain_as_read(c.skeleton, c.motion);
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
  // The environment does not depend on the clip: it is read on another core meanwhile, which
  // then reads the motion's last part (without progress reports, which need one parser). The
  // clip's error, if any, is still the one reported.
  std::optional<Expected<SceneCharacter>> character;
  std::optional<Expected<Environment>> env;
  auto read_environment = [&] { env.emplace(load_environment(files.environment)); };
  if (!files.asf.empty() && !files.amc.empty() && !options.progress) {
    // Without an environment, the second core reads the motion's second half (a long one).
    character.emplace(
        load_character(files, options, true,
                       files.environment.empty() ? std::function<void()>() : read_environment));
  } else {
    parallel_for(files.environment.empty() ? 1 : 2, [&](std::size_t task) {
      if (task == 0 && !files.asf.empty()) character.emplace(load_character(files, options));
      if (task == 1 && !files.environment.empty()) read_environment();
    });
  }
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
  // Characters often share an ASF and a clip: each file is read once and copied. The
  // skeletons are read first, down the lines; then every distinct clip at once, each on a core
  // of its own, beside the environment (one after another while a progress is reported). The
  // error reported is still the first a reader going down the lines meets.
  const int n = static_cast<int>(desc.characters.size());
  std::map<std::string, int> skeleton_of;  // asf path -> first character with it
  std::map<std::pair<std::string, std::string>, int> clip_of;  // (asf, amc) -> its clip
  std::vector<int> clip_owner;   // clip -> the first character with it
  std::vector<int> clip_index;   // character -> its clip
  std::optional<Error> stopped;  // the first line that fails before its clip is read
  auto fail_at = [&](int i, const std::string& message) {
    const SceneCharacterLine& line = desc.characters[static_cast<std::size_t>(i)];
    return Error{desc.file, line.line, "character '" + line.name + "': " + message};
  };
  scene.characters.reserve(desc.characters.size());
  for (int i = 0; i < n && !stopped; ++i) {
    const SceneCharacterLine& line = desc.characters[static_cast<std::size_t>(i)];
    SceneCharacter c;
    c.name = line.name;
    c.asf_path = line.asf_path;
    c.amc_path = line.amc_path;
    c.line = line.line;
    c.placement = line.placement;
    if (auto it = skeleton_of.find(line.asf_path); it != skeleton_of.end()) {
      c.skeleton = scene.characters[it->second].skeleton;
      c.metres_per_unit = scene.characters[it->second].metres_per_unit;
    } else if (std::string m = missing("ASF", line.asf_path); !m.empty()) {
      stopped = fail_at(i, m);
      break;
    } else if (auto loaded = load_skeleton(line.asf_path, c); !loaded) {
      stopped = fail_at(i, loaded.error().str());
      break;
    } else {
      skeleton_of.emplace(line.asf_path, i);
    }
    const auto key = std::make_pair(line.asf_path, line.amc_path);
    if (auto it = clip_of.find(key); it != clip_of.end()) {
      clip_index.push_back(it->second);
    } else if (std::string m = missing("AMC", line.amc_path); !m.empty()) {
      stopped = fail_at(i, m);
      break;
    } else {
      clip_index.push_back(static_cast<int>(clip_owner.size()));
      clip_of.emplace(key, clip_index.back());
      clip_owner.push_back(i);
    }
    scene.characters.push_back(std::move(c));
  }

  const std::size_t clips = clip_owner.size();
  const bool env_named = !desc.environment_path.empty();
  const std::string env_missing =
      env_named ? missing("environment", desc.environment_path) : std::string();
  const bool read_env = env_named && env_missing.empty() && !stopped;
  std::vector<std::optional<Expected<Motion>>> motion(clips);
  std::optional<Expected<Environment>> env;
  parallel_for(
      clips + (read_env ? 1 : 0),
      [&](std::size_t task) {
        if (task == clips) {
          env.emplace(load_environment(desc.environment_path));
          return;
        }
        const int owner = clip_owner[task];
        if (options.progress)
          options.progress->set_part(kMotionShare * owner / n, kMotionShare * (owner + 1) / n);
        const SceneCharacter& c = scene.characters[static_cast<std::size_t>(owner)];
        motion[task].emplace(load_amc(c.amc_path, c.skeleton, options.access, options.progress));
        if (*motion[task]) keep_head_chain_as_read(c.skeleton, **motion[task]);
      },
      options.progress ? 1 : 0);
  for (std::size_t k = 0; k < clips; ++k)
    if (!*motion[k]) return fail_at(clip_owner[k], motion[k]->error().str());
  if (stopped) return *stopped;
  // The clip's first character takes it, the others a copy (their first comes before them).
  for (std::size_t i = 0; i < scene.characters.size(); ++i) {
    const int k = clip_index[i];
    if (clip_owner[static_cast<std::size_t>(k)] == static_cast<int>(i))
      scene.characters[i].motion = std::move(**motion[static_cast<std::size_t>(k)]);
    else
      scene.characters[i].motion =
          scene.characters[static_cast<std::size_t>(clip_owner[static_cast<std::size_t>(k)])]
              .motion;
  }
  if (env_named) {
    auto fail = [&](const std::string& message) {
      return Error{desc.file, desc.environment_line, message};
    };
    if (!env_missing.empty()) return fail(env_missing);
    if (!*env) return fail("environment: " + env->error().str());
    for (const EnvironmentObject& o : (*env)->objects) {
      const int c = scene.find(o.name);
      if (c >= 0)
        return Error{desc.file, scene.characters[c].line,
                     "character '" + o.name + "' has the name of an object of " +
                         desc.environment_path + " (character targets are named after characters)"};
    }
    scene.environment_path = desc.environment_path;
    scene.environment = std::move(**env);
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
