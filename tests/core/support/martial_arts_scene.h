#pragma once
// 135_06 (3261 frames, the long CMU clip) with the five moving objects of the benchmarks
// (tests/bench/data/five-moving-objects.environment): the scene the whole-process figures and
// the export tests run on.

#include <string>

#include <gtest/gtest.h>

#include "core/scene/scene_loader.h"
#include "tests/core/support/shared_data.h"

namespace glance::test {

// The scene with `model`'s default parameters; a failed test and an empty scene when it does
// not load.
inline Scene martial_arts_with_five_objects(GazeModel model) {
  GazeParams params;
  params.model = model;
  auto scene = load_scene(
      SceneFiles{
          shared_path("mocap/135-martialArts.asf"), shared_path("mocap/135_06-martialArts.amc"),
          std::string(GLANCE_SOURCE_DIR) + "/tests/bench/data/five-moving-objects.environment"},
      {params});
  EXPECT_TRUE(scene) << scene.error().str();
  return scene ? std::move(*scene) : Scene{};
}

}  // namespace glance::test
