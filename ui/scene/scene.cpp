#include "ui/scene/scene.h"

#include <algorithm>
#include <cctype>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_reader.h"
#include "core/io/environment_track.h"
#include "core/io/scene_reader.h"

namespace glance::scene {

namespace {

std::string lower_extension(const std::string& path) {
  std::string name = base_name(path);
  auto dot = name.rfind('.');
  if (dot == std::string::npos) return {};
  std::string ext = name.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// One neutral frame (all channels zero), so a skeleton without motion still has a pose.
Motion neutral_motion(const Skeleton& skeleton) {
  Motion m;
  m.channel_count = skeleton.channel_count();
  m.values.assign(static_cast<size_t>(m.channel_count), 0.0);
  m.original_values = m.values;
  m.frame_numbers = {1};
  m.angle_unit = skeleton.asf_angle_unit();
  return m;
}

}  // namespace

FileKind file_kind(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "asf") return FileKind::skeleton;
  if (ext == "amc") return FileKind::motion;
  if (ext == "environment" || ext == "env") return FileKind::environment;
  if (ext == "scene") return FileKind::scene;
  return FileKind::unknown;
}

std::string base_name(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

namespace {

// The scene frames' AMC numbers: the longest clip's, one more per frame past any clip's end
// (as SceneGaze numbers the frames of characters that hold their last pose).
std::vector<int> scene_frame_numbers(const glance::Scene& world) {
  const SceneCharacter* longest = nullptr;
  for (const SceneCharacter& c : world.characters)
    if (!longest || c.motion.frame_count() > longest->motion.frame_count()) longest = &c;
  std::vector<int> numbers = longest ? longest->motion.frame_numbers : std::vector<int>{};
  const size_t have = numbers.size();
  numbers.resize(static_cast<size_t>(world.frame_count()));
  for (size_t i = std::max<size_t>(have, 1); i < numbers.size(); ++i)
    numbers[i] = numbers[i - 1] + 1;
  return numbers;
}

Expected<Scene> load_world(const SceneFiles& files, double fps) {
  auto world = load_scene_file(files.scene);
  if (!world) return world.error();
  if (world->characters.empty()) return Error{files.scene, 0, "the scene has no characters"};
  Scene scene;
  scene.files = SceneFiles{"", "", "", files.scene};
  scene.has_world = true;
  scene.world = std::move(world.value());
  const SceneCharacter& first = scene.world.characters.front();
  scene.skeleton = first.skeleton;
  scene.motion = first.motion;
  scene.has_skeleton = scene.has_motion = true;
  scene.environment = scene.world.environment;
  scene.has_environment = !scene.world.environment_path.empty();
  resample_environment(scene, fps);
  return scene;
}

}  // namespace

Expected<Scene> load_scene(const SceneFiles& files, double fps) {
  if (!files.scene.empty()) return load_world(files, fps);
  Scene scene;
  scene.files = files;
  if (!files.amc.empty() && files.asf.empty())
    return Error{files.amc, 0, "a motion needs a skeleton: open an ASF file first"};
  if (!files.asf.empty()) {
    auto skeleton = load_asf(files.asf);
    if (!skeleton) return skeleton.error();
    scene.skeleton = std::move(skeleton.value());
    scene.has_skeleton = true;
  }
  if (!files.amc.empty()) {
    auto motion = load_amc(files.amc, scene.skeleton);
    if (!motion) return motion.error();
    if (motion->frame_count() == 0) return Error{files.amc, 0, "the motion has no frames"};
    scene.motion = std::move(motion.value());
    scene.has_motion = true;
  } else if (scene.has_skeleton) {
    scene.motion = neutral_motion(scene.skeleton);
  }
  if (!files.environment.empty()) {
    auto env = load_environment(files.environment);
    if (!env) return env.error();
    scene.environment = std::move(env.value());
    scene.has_environment = true;
  }
  resample_environment(scene, fps);
  return scene;
}

void resample_environment(Scene& scene, double fps) {
  const std::vector<int> numbers =
      scene.has_world ? scene_frame_numbers(scene.world) : scene.motion.frame_numbers;
  scene.track = scene.has_environment ? sample_environment(scene.environment, numbers, fps)
                                      : empty_environment_track(scene.frame_count());
}

}  // namespace glance::scene
