#include "core/io/scene.h"

#include <algorithm>

namespace glance {

int Scene::frame_count() const {
  int n = 0;
  for (const SceneCharacter& c : characters) n = std::max(n, c.motion.frame_count());
  return n;
}

int Scene::find(std::string_view name) const {
  for (size_t i = 0; i < characters.size(); ++i)
    if (characters[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace glance
