#pragma once
// What loaded but deserves a look, as `file:line: message` entries: a bone missing from frames
// of a motion (kept at its neutral value there), a skeleton whose declared length unit makes it
// no person's size (figure_size.h: its metric exports would be that size), an environment
// object that exists only on frames outside the scene's clip (no character ever sees it). The
// viewer lists them in its warnings log; they never stop a load.

#include <vector>

#include "core/scene/scene.h"
#include "core/util/error.h"

namespace glance {

std::vector<Error> scene_warnings(const Scene& scene);

}  // namespace glance
