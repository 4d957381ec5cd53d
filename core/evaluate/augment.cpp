#include "core/evaluate/augment.h"

#include <algorithm>
#include <span>
#include <utility>

#include "core/evaluate/gaze_evaluator.h"
#include "core/io/amc_source.h"
#include "core/kinematics/batch_pose.h"
#include "core/util/parallel_for.h"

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

// How many frames a run steps between two reports to its GazeProgress.
constexpr int kProgressFrames = 64;

// Steps character c of `g` through every frame of `motion` (its clip, rewritten in place) into
// `track`, already sized; reports to `progress` every kProgressFrames frames and at the end.
void run_character(GazeEvaluator& g, int c, const Skeleton& skeleton, Motion& motion,
                   GazeTrack& track, GazeProgress* progress = nullptr) {
  const int n = motion.frame_count();
  GazeFrame frame;
  // The captured head chain, posed eight frames at a time just before they are gazed (the
  // frames ahead still hold their captured values): the same bits as the model's own pose.
  ChainBatchPoser captured(skeleton, g.head(c).chain);
  for (int f = 0; f < n; ++f) {
    g.step_character(c, f, motion.frame(f), captured.pose_of(motion, f), frame);
    track.set(f, frame);
    if (progress && (f + 1) % kProgressFrames == 0) progress->publish(c, f + 1);
  }
  if (progress) progress->publish(c, n);
}

}  // namespace

Expected<std::vector<SceneCharacterGaze>> augment_scene(const Scene& scene) {
  auto gaze = GazeEvaluator::create(scene);
  if (!gaze) return gaze.error();
  std::vector<SceneCharacterGaze> out(scene.characters.size());
  parallel_for(out.size(), [&](std::size_t c) {
    SceneCharacterGaze& r = out[c];
    const int i = static_cast<int>(c);
    r.name = scene.characters[c].name;
    r.motion = scene.characters[c].motion;
    r.target_names = gaze->target_names(i);
    keep_gazed_values(*gaze, i, scene.characters[c].skeleton, r.motion);
    r.track.resize(r.motion.frame_count());
    run_character(*gaze, i, scene.characters[c].skeleton, r.motion, r.track);
  });
  return out;
}

struct SceneGazeRun::Impl {
  Scene& scene;
  GazeEvaluator gaze;
  bool ran = false;
};

SceneGazeRun::SceneGazeRun(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SceneGazeRun::SceneGazeRun(SceneGazeRun&&) noexcept = default;
SceneGazeRun& SceneGazeRun::operator=(SceneGazeRun&&) noexcept = default;
SceneGazeRun::~SceneGazeRun() = default;

Expected<SceneGazeRun> SceneGazeRun::create(Scene& scene) {
  auto gaze = GazeEvaluator::create(scene);
  if (!gaze) return gaze.error();
  SceneGazeRun run(std::make_unique<Impl>(Impl{scene, std::move(*gaze)}));
  run.results_.resize(scene.characters.size());
  parallel_for(run.results_.size(), [&](std::size_t c) {
    CharacterGaze& r = run.results_[c];
    SceneCharacter& who = scene.characters[c];
    const int i = static_cast<int>(c);
    r.target_names = run.impl_->gaze.target_names(i);
    keep_gazed_values(run.impl_->gaze, i, who.skeleton, who.motion);
    r.track.resize(who.motion.frame_count());
  });
  return run;
}

std::vector<int> SceneGazeRun::frame_counts() const {
  std::vector<int> frames;
  for (const SceneCharacter& c : impl_->scene.characters) frames.push_back(c.motion.frame_count());
  return frames;
}

void SceneGazeRun::run(GazeProgress* progress) {
  if (impl_->ran) return;
  impl_->ran = true;
  // Characters are independent (each has its own solver and targets, and character targets
  // come from the captured motions): they run side by side, as many at once as there are
  // cores, the largest first so that a long clip does not start last.
  std::vector<int> order(static_cast<std::size_t>(impl_->gaze.character_count()));
  for (std::size_t c = 0; c < order.size(); ++c) order[c] = static_cast<int>(c);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return impl_->scene.characters[static_cast<std::size_t>(a)].motion.frame_count() >
           impl_->scene.characters[static_cast<std::size_t>(b)].motion.frame_count();
  });
  parallel_for(order.size(), [&](std::size_t i) {
    const int c = order[i];
    SceneCharacter& who = impl_->scene.characters[static_cast<std::size_t>(c)];
    run_character(impl_->gaze, c, who.skeleton, who.motion,
                  results_[static_cast<std::size_t>(c)].track, progress);
  });
}

Expected<std::vector<CharacterGaze>> augment_scene_in_place(Scene& scene) {
  auto run = SceneGazeRun::create(scene);
  if (!run) return run.error();
  run->run();
  return std::move(run->results());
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
