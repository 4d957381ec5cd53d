#include "core/evaluate/augment.h"

#include <utility>

#include "core/evaluate/gaze_evaluator.h"

namespace glance {

namespace {

// Steps character c of `g` through every frame of `motion` (its clip, rewritten in place).
void run_character(GazeEvaluator& g, int c, Motion& motion, GazeTrack& track) {
  const int n = motion.frame_count();
  track.resize(n);
  GazeFrame frame;
  for (int f = 0; f < n; ++f) {
    g.step_character(c, f, motion.frame(f), frame);
    track.set(f, frame);
  }
}

}  // namespace

Expected<std::vector<SceneCharacterGaze>> augment_scene(const Scene& scene) {
  auto gaze = GazeEvaluator::create(scene);
  if (!gaze) return gaze.error();
  std::vector<SceneCharacterGaze> out(scene.characters.size());
  for (int c = 0; c < gaze->character_count(); ++c) {
    SceneCharacterGaze& r = out[c];
    r.name = scene.characters[c].name;
    r.motion = scene.characters[c].motion;
    r.target_names = gaze->target_names(c);
    run_character(*gaze, c, r.motion, r.track);
  }
  return out;
}

Expected<std::vector<CharacterGaze>> augment_scene_in_place(Scene& scene) {
  auto gaze = GazeEvaluator::create(scene);
  if (!gaze) return gaze.error();
  std::vector<CharacterGaze> out(scene.characters.size());
  for (int c = 0; c < gaze->character_count(); ++c) {
    out[c].target_names = gaze->target_names(c);
    run_character(*gaze, c, scene.characters[c].motion, out[c].track);
  }
  return out;
}

Expected<GazeTrack> augment_motion(const Skeleton& skeleton, const EnvironmentTrack& objects,
                                   const GazeParams& params, Motion& motion) {
  Scene scene;
  scene.fps = params.fps;
  SceneCharacter c;
  c.skeleton = skeleton;
  c.motion = std::move(motion);
  c.params = params;
  scene.characters.push_back(std::move(c));
  scene.objects = objects;
  auto results = augment_scene_in_place(scene);
  motion = std::move(scene.characters.front().motion);
  if (!results) return results.error();
  return std::move(results->front().track);
}

}  // namespace glance
