#pragma once
// Environment tracks moved between the world of a scene and one character's own ASF space, so
// that the per-character gaze code runs unchanged on placed characters.

#include "core/io/environment.h"
#include "core/scene/scene_placement.h"

namespace glance {

// A copy of `world` in the ASF space of a character placed by `placement`: positions through
// ScenePlacement::to_local, velocities through dir_to_local; radius, presence and names as they
// are. Allocates the copy; never fails.
EnvironmentTrack environment_in_character_space(const EnvironmentTrack& world,
                                                const ScenePlacement& placement);

}  // namespace glance
