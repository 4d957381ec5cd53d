#include "core/gaze/infer/scene_inference.h"

#include <algorithm>
#include <tuple>

namespace glance {

bool is_inferred_target_name(const std::string& name) {
  if (name.size() < 5 || name.compare(0, 4, "gaze") != 0 || name[4] == '0') return false;
  return std::all_of(name.begin() + 4, name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Expected<std::vector<InferredGaze>> add_inferred_gaze(Scene& scene) {
  std::vector<InferredGaze> out(scene.characters.size());
  for (std::size_t c = 0; c < scene.characters.size(); ++c) {
    if (!scene.characters[c].has_motion) continue;
    auto g = infer_character_gaze(scene, static_cast<int>(c));
    if (!g) return g.error();
    out[c] = std::move(*g);
  }
  // Numbered over all characters in time order (scene frames; ties in character order).
  std::vector<std::tuple<int, std::size_t, std::size_t>> order;
  for (std::size_t c = 0; c < out.size(); ++c)
    for (std::size_t i = 0; i < out[c].fixations.size(); ++i)
      order.emplace_back(out[c].fixations[i].first, c, i);
  std::sort(order.begin(), order.end());
  for (std::size_t k = 0; k < order.size(); ++k)
    out[std::get<1>(order[k])].fixations[std::get<2>(order[k])].name =
        inferred_target_name(static_cast<int>(k) + 1);
  // Keys carry the scene's AMC frame numbers (scene frame s is clip frame s of everyone).
  const std::vector<int> numbers = scene.frame_numbers();
  Environment env = scene.environment;
  // In a .scene each look line names whose gaze it directs (one without would direct all).
  for (std::size_t c = 0; c < out.size(); ++c) {
    const std::string who = scene.is_multi() ? scene.characters[c].name : "";
    if (auto added = add_inferred_targets(env, out[c], numbers, who); !added) return added.error();
  }
  scene.environment = std::move(env);
  sample_scene_environment(scene);
  return out;
}

}  // namespace glance
