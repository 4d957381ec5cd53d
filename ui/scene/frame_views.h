#pragma once
// The one step from the evaluator's results to what the viewer and glance-cli render draw:
// one FrameView per character in world coordinates (poses of the gazed and of the captured
// motion, the gaze), and the objects present on the frame.

#include <span>
#include <vector>

#include "core/evaluate/gaze_evaluator.h"
#include "core/scene/scene.h"
#include "ui/scene/frame_view.h"

namespace glance::scene {

// Fills `view` with character c at scene frame `frame`: its captured and its gazed pose (from
// `gaze`'s last evaluate(), which must have been at `frame`), moved into the world by its
// placement, and its gaze; without `gaze` (no model could be built) the captured motion
// alone, gaze invalid. `view.objects` is left alone. Allocates nothing once `view` has been
// filled once for this character.
void character_view(const Scene& scene, const GazeEvaluator* gaze, int c, int frame,
                    FrameView& view);

// The objects present at scene frame `frame` into `out` (cleared first), each attended when
// one of `viewers` fixates it (targets list the objects first, so indices agree).
void object_views(const Scene& scene, int frame, std::span<const FrameView> viewers,
                  std::vector<ObjectView>& out);

// Evaluates scene frame `frame` (clamped) with `gaze` (may be null) and fills one view per
// character, objects in views[0] only; `views` keeps at least one entry (an empty pose when
// the scene has no character).
void scene_views(const Scene& scene, GazeEvaluator* gaze, int frame, std::vector<FrameView>& views);

}  // namespace glance::scene
