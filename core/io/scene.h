#pragma once
// A loaded scene (issue 5): several characters, each a skeleton and a clip placed in the world,
// and one environment whose positions are world coordinates. Each character's skeleton, motion
// and gaze stay in its own ASF space; ScenePlacement turns them into the world. Loading is
// all-or-nothing (scene_reader.h), so a Scene is never half-loaded.
//
// Timeline: scene frame s is clip frame s of every character (clips at one frame rate, aligned
// at their first frame); the scene lasts as long as its longest clip, and a shorter clip holds
// its last frame.

#include <string>
#include <string_view>
#include <vector>

#include "core/io/environment.h"
#include "core/io/scene_placement.h"
#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"

namespace glance {

struct SceneCharacter {
  std::string name;      // unique in the scene; letters, digits, '_', '-', '.'
  std::string asf_path;  // as resolved against the scene file's folder
  std::string amc_path;
  int line = 0;              // the scene file line that defines it
  ScenePlacement placement;  // its ASF space in the world
  Skeleton skeleton;
  Motion motion;  // as read (the gaze writes into copies, see scene_augment.h)
};

struct Scene {
  std::string file;                        // the scene file, for messages
  std::vector<SceneCharacter> characters;  // in file order
  std::string environment_path;            // resolved; empty when the scene names none
  Environment environment;                 // world coordinates; no objects when none

  // The longest clip's frame count (0 without characters).
  int frame_count() const;
  // Index of the character called `name`, or -1.
  int find(std::string_view name) const;
};

}  // namespace glance
