#include "core/scene/scene.h"

#include <algorithm>

namespace glance {

int Scene::frame_count() const {
  int n = 0;
  for (const SceneCharacter& c : characters) n = std::max(n, c.motion.frame_count());
  return n;
}

std::vector<int> Scene::frame_numbers() const {
  const SceneCharacter* longest = nullptr;
  for (const SceneCharacter& c : characters)
    if (!longest || c.motion.frame_count() > longest->motion.frame_count()) longest = &c;
  std::vector<int> numbers = longest ? longest->motion.frame_numbers : std::vector<int>{};
  const std::size_t have = numbers.size();
  numbers.resize(static_cast<std::size_t>(frame_count()));
  for (std::size_t i = std::max<std::size_t>(have, 1); i < numbers.size(); ++i)
    numbers[i] = numbers[i - 1] + 1;
  return numbers;
}

int Scene::find(std::string_view name) const {
  for (std::size_t i = 0; i < characters.size(); ++i)
    if (characters[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> Scene::input_paths() const {
  std::vector<std::string> paths;
  auto add = [&](const std::string& p) {
    if (!p.empty() && std::find(paths.begin(), paths.end(), p) == paths.end()) paths.push_back(p);
  };
  add(file);
  add(environment_path);
  for (const SceneCharacter& c : characters) {
    add(c.asf_path);
    add(c.amc_path);
  }
  return paths;
}

bool Scene::has_motion() const {
  for (const SceneCharacter& c : characters)
    if (c.has_motion) return true;
  return false;
}

double metres_per_asf_unit(double length, const std::string& length_word) {
  if (length_word == "m" || length_word == "meter" || length_word == "metre") return 1.0;
  if (length_word == "cm") return 0.01;
  if (length_word == "mm") return 0.001;
  if (length_word == "ft" || length_word == "foot") return 0.3048;
  if (!length_word.empty() || !(length > 0.0)) return 0.0254;
  return 0.0254 / length;
}

// sample_scene_environment() lives in scene_environment.cpp, beside the sampling of attached
// objects that it shares with sample_scene_object().

void set_scene_fps(Scene& scene, double fps) {
  scene.fps = fps;
  for (SceneCharacter& c : scene.characters) c.params.fps = fps;
  sample_scene_environment(scene);
}

}  // namespace glance
