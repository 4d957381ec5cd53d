#include "core/evaluate/augment.h"

#include <span>
#include <utility>

#include "core/evaluate/gaze_evaluator.h"
#include "core/io/amc_source.h"

namespace glance {

namespace {

// Keeps the values as read of the bones character c's model turns, so that writing the gazed
// clip compares them directly: every gaze model turns bones of the head's chain only (the
// head, the neck, the torso above it), never the root, which places the character. Any other
// channel is still written exactly (amc_source.h), only slower.
void keep_gazed_values(const GazeEvaluator& g, int c, const Skeleton& skeleton, Motion& motion) {
  const std::vector<int>& chain = g.head(c).chain;  // root first
  if (chain.size() > 1) keep_values_as_read(motion, skeleton, std::span(chain).subspan(1));
}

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
    keep_gazed_values(*gaze, c, scene.characters[c].skeleton, r.motion);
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
    keep_gazed_values(*gaze, c, scene.characters[c].skeleton, scene.characters[c].motion);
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
