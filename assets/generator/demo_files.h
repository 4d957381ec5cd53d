#pragma once
// Every generated file of assets/demo, made in memory.

#include <string>
#include <vector>

#include "core/util/error.h"

namespace glance::demo {

struct DemoFile {
  std::string name;  // file name inside the demo folder
  std::string text;
};

// Frames of the stick swing (5 s) and of the motions the bee and the scenes use (6 s).
inline constexpr int kStickFrames = 600;
inline constexpr int kSceneFrames = 720;

// Builds all demo files; the ball and bee paths come from the project's own ASF/AMC readers
// and forward kinematics run on the generated text. Fails only if that text does not load.
Expected<std::vector<DemoFile>> make_demo_files();

}  // namespace glance::demo
