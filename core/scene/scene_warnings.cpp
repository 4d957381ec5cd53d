#include "core/scene/scene_warnings.h"

#include <algorithm>
#include <string>

#include "core/scene/figure_size.h"

namespace glance {

std::vector<Error> scene_warnings(const Scene& scene) {
  std::vector<Error> out;
  for (const SceneCharacter& c : scene.characters)
    for (std::size_t i = 0; i < c.motion.warnings.size(); ++i) {
      const int line = i < c.motion.warning_lines.size() ? c.motion.warning_lines[i] : 0;
      out.push_back({c.amc_path, line, c.motion.warnings[i]});
    }
  for (Error& w : figure_size_warnings(scene)) out.push_back(std::move(w));
  const std::vector<int> numbers = scene.frame_numbers();
  if (numbers.empty()) return out;
  const auto [lo, hi] = std::minmax_element(numbers.begin(), numbers.end());
  const std::string clip = "the " + std::string(scene.is_multi() ? "scene" : "clip") +
                           "'s frames " + std::to_string(*lo) + "-" + std::to_string(*hi);
  for (const EnvironmentObject& o : scene.environment.objects) {
    int first = 0, last = 0;
    if (o.attached()) {
      if (!o.attachment->ranged) continue;
      first = o.attachment->first;
      last = o.attachment->last;
    } else {
      if (o.keys.size() < 2) continue;  // static: on every frame
      first = o.keys.front().frame;
      last = o.keys.back().frame;
    }
    if (last < *lo || first > *hi)
      out.push_back({scene.environment_path, o.line,
                     "object '" + o.name + "' exists on frames " + std::to_string(first) + "-" +
                         std::to_string(last) + " only, outside " + clip +
                         ": no character ever sees it"});
  }
  return out;
}

}  // namespace glance
