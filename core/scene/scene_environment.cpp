#include "core/scene/scene_environment.h"

namespace glance {

EnvironmentTrack environment_in_character_space(const EnvironmentTrack& world,
                                                const ScenePlacement& placement) {
  EnvironmentTrack local = world;
  for (glm::dvec3& p : local.position) p = placement.to_local(p);
  for (glm::dvec3& v : local.velocity) v = placement.dir_to_local(v);
  return local;
}

}  // namespace glance
