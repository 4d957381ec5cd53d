#pragma once
// The real 135_06 martial arts clip (../shared/mocap) as glance-cli augment --infer-gaze and
// plot --infer-gaze load it before inferring: the natural model, the head kept as captured.

#include <gtest/gtest.h>

#include "core/scene/scene_loader.h"
#include "tests/core/support/shared_data.h"

namespace glance::curves::test_clips {

inline Scene martial_arts_for_inference() {
  GazeParams p;
  p.model = GazeModel::natural;
  p.natural.keep_head = 1.0;
  auto scene = load_scene({test::shared_path("mocap/135-martialArts.asf"),
                           test::shared_path("mocap/135_06-martialArts.amc"), ""},
                          SceneLoadOptions{p});
  EXPECT_TRUE(scene) << scene.error().str();
  return scene ? std::move(*scene) : Scene{};
}

}  // namespace glance::curves::test_clips
