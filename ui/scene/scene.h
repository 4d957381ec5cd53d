#pragma once
// A loaded scene: the skeleton, its motion and the environment, with the paths they came
// from -- or a .scene file's several placed characters (`world`). Loading is all-or-nothing,
// so a failed load never leaves a half-loaded scene.

#include <string>

#include "core/io/environment.h"
#include "core/io/scene.h"
#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"
#include "core/util/error.h"

namespace glance::scene {

// Which files make up a scene; an empty path means "not given".
struct SceneFiles {
  std::string asf;
  std::string amc;
  std::string environment;
  std::string scene{};  // a .scene file: replaces the three above
};

struct Scene {
  SceneFiles files;
  bool has_skeleton = false;
  bool has_motion = false;  // false: `motion` holds one neutral frame so the skeleton shows
  bool has_environment = false;
  Skeleton skeleton;
  Motion motion;
  Environment environment;
  EnvironmentTrack track;  // the environment sampled at every motion frame

  // A .scene file's characters (is_multi()); `skeleton` and `motion` then copy the first
  // character's, for sizes, and `track` is the world environment at every scene frame.
  bool has_world = false;
  glance::Scene world;

  bool is_multi() const { return has_world; }
  int frame_count() const { return has_world ? world.frame_count() : motion.frame_count(); }
};

// Loads every file named in `files` (an AMC needs an ASF), or the .scene file, and samples
// the environment at the motion's (scene's) frames at `fps`. Fails with the first file's
// error, naming file and line.
Expected<Scene> load_scene(const SceneFiles& files, double fps);

// Resamples the environment at the motion's frames (after the clip frame rate changed).
void resample_environment(Scene& scene, double fps);

// What kind of file a path names, from its extension (case-insensitive).
enum class FileKind { skeleton, motion, environment, scene, unknown };
FileKind file_kind(const std::string& path);

// The file name without its folders ("walk.amc" for "/a/b/walk.amc").
std::string base_name(const std::string& path);

}  // namespace glance::scene
