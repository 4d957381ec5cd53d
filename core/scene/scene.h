#pragma once
// The document Glance works on: a scene of characters in one environment. A lone ASF/AMC
// (with an optional environment) is a scene of one character at the identity placement, so
// the CLI, the renderer and the viewer all load, evaluate and export through one path.
//
// Each character's skeleton, motion and gaze stay in its own ASF space; its ScenePlacement
// turns them into the world. The environment is in world coordinates, read once and sampled
// once (`objects`) at the scene's frames. Loading is all-or-nothing (scene_loader.h), so a
// Scene is never half-loaded.
//
// Timeline: scene frame s is clip frame s of every character (clips at one frame rate, aligned
// at their first frame); the scene lasts as long as its longest clip, a shorter clip holds its
// last frame, and the scene's frames carry the longest clip's AMC frame numbers (one more per
// frame past its end), which is where the environment is sampled.

#include <string>
#include <string_view>
#include <vector>

#include "core/gaze/gaze_params.h"
#include "core/io/environment.h"
#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"
#include "core/scene/scene_placement.h"

namespace glance {

struct SceneCharacter {
  std::string name;          // unique in the scene; a lone clip's is its AMC file's base name
  std::string asf_path;      // as resolved against the scene file's folder
  std::string amc_path;      // empty when a skeleton was opened without a motion
  int line = 0;              // the scene file line that defines it (0 for a lone clip)
  ScenePlacement placement;  // its ASF space in the world
  Skeleton skeleton;
  // As read (the gaze writes into copies). A skeleton opened alone gets one neutral frame,
  // so that it still shows; has_motion is then false.
  Motion motion;
  bool has_motion = true;
  GazeParams params;  // its own gaze parameters (params.fps follows Scene::fps)
  // Metres per ASF length unit, from the ASF's `:units length` (exports in metres use it).
  double metres_per_unit = 0.0254;
};

// Metres per ASF length unit for a skeleton whose `:units length` is `length` (or the word
// `length_word`): the CMU convention 0.0254 / length for a number (0.45 gives 0.05644 m), and
// for a word the unit it names (m, cm, mm, in, ft; others as inches).
double metres_per_asf_unit(double length, const std::string& length_word);

// What the scene does beyond each character's parameters.
struct SceneOptions {
  bool character_targets = true;  // other characters' heads are attention targets
};

struct Scene {
  std::string file;  // the .scene file; empty for a lone clip (errors then name no scene)
  std::vector<SceneCharacter> characters;  // in file order
  std::string environment_path;            // empty when there is no environment
  Environment environment;                 // world coordinates; no objects when none
  EnvironmentTrack objects;       // `environment` sampled at every scene frame (the one copy)
  double fps = GazeParams{}.fps;  // frames per second of every clip
  SceneOptions options;

  // A .scene file, as opposed to a lone clip.
  bool is_multi() const { return !file.empty(); }
  // The longest clip's frame count (0 without characters).
  int frame_count() const;
  // The AMC frame number of every scene frame (see the timeline above).
  std::vector<int> frame_numbers() const;
  // Index of the character called `name`, or -1.
  int find(std::string_view name) const;
  // Every file the scene was read from (scene file, environment, each ASF and AMC), each
  // once, in that order: the paths an export must never overwrite.
  std::vector<std::string> input_paths() const;
  // Whether any character has a captured motion (something to export).
  bool has_motion() const;
};

// Samples `scene.environment` at the scene's frames and `scene.fps` into `scene.objects`
// (keyed objects by interpolation, attached ones by forward kinematics of the carrying bone in
// the captured motion; both get velocities from their world path); call after the characters,
// the environment or the frame rate changed. Allocates.
void sample_scene_environment(Scene& scene);

// Sets the frame rate of the scene and every character's parameters, and resamples.
void set_scene_fps(Scene& scene, double fps);

}  // namespace glance
