#include "core/augment/scene_augment.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "core/gaze/gaze_solver.h"
#include "core/gaze/solver_factory.h"
#include "core/io/environment_track.h"
#include "core/kinematics/pose.h"

namespace glance {

struct SceneGaze::Character {
  const SceneCharacter* source = nullptr;
  GazeParams params;
  HeadFrame head;  // the solver may keep a reference: it lives here, at a fixed address
  std::unique_ptr<GazeSolver> solver;
  int world = 0;                   // its sampling of the environment in SceneGaze::worlds_
  std::vector<int> others;         // the characters it can look at, in target order
  std::vector<std::string> names;  // its targets' names
  // Its targets at the current frame, in its own ASF space: rows of names.size() objects that
  // step_character() refills (sized once here, so stepping allocates nothing).
  std::vector<glm::dvec3> position, velocity;
  std::vector<double> radius;
  std::vector<std::uint8_t> present;
  EnvironmentFrame targets;
  std::vector<double> channels;
  GazeFrame gaze;
};

namespace {

// The AMC frame number character `m` has at scene frame s (numbers go on past its last frame).
int scene_frame_number(const Motion& m, int s) {
  const int n = m.frame_count();
  return s < n ? m.frame_numbers[s] : m.frame_numbers[n - 1] + (s - n + 1);
}

// The eye midpoint of a character's head at every scene frame, in the world, from its captured
// motion; a clip shorter than the scene holds its last frame.
std::vector<glm::dvec3> world_head_path(const SceneCharacter& c, const HeadFrame& head,
                                        int frames) {
  std::vector<glm::dvec3> path(static_cast<size_t>(frames));
  Pose pose;
  pose.resize(c.skeleton.bone_count());
  const int n = c.motion.frame_count();
  const double scale = c.motion.angle_scale();
  for (int s = 0; s < frames; ++s) {
    if (s >= n) {
      path[s] = path[n - 1];
      continue;
    }
    compute_chain_pose(c.skeleton, head.chain, c.motion.frame(s), scale, pose);
    const glm::dvec3 mid = pose.start[head.bone] + pose.rotation[head.bone] * head.eye_mid_offset;
    path[s] = c.placement.to_world(mid);
  }
  return path;
}

// The change of `path` per frame at every frame: a central difference inside, one-sided at the
// ends, zero for a single frame (sample_environment() measures objects the same way).
std::vector<glm::dvec3> path_steps(const std::vector<glm::dvec3>& path) {
  const int n = static_cast<int>(path.size());
  std::vector<glm::dvec3> steps(path.size(), glm::dvec3(0.0));
  for (int s = 0; s < n; ++s) {
    const int a = s > 0 ? s - 1 : s;
    const int b = s + 1 < n ? s + 1 : s;
    if (a != b) steps[s] = (path[b] - path[a]) / double(b - a);
  }
  return steps;
}

Error about(const SceneCharacter& c, const std::string& file, const std::string& message) {
  return Error{file, c.line, "character '" + c.name + "': " + message};
}

}  // namespace

SceneGaze::SceneGaze(SceneGaze&&) noexcept = default;
SceneGaze& SceneGaze::operator=(SceneGaze&&) noexcept = default;
SceneGaze::~SceneGaze() = default;

Expected<SceneGaze> SceneGaze::create(const Scene& scene, const GazeParams& params,
                                      const SceneGazeOptions& options) {
  return create(scene, std::vector<GazeParams>(scene.characters.size(), params), options);
}

Expected<SceneGaze> SceneGaze::create(const Scene& scene, const std::vector<GazeParams>& params,
                                      const SceneGazeOptions& options) {
  const int count = static_cast<int>(scene.characters.size());
  if (static_cast<int>(params.size()) != count)
    return Error{scene.file, 0,
                 std::to_string(params.size()) + " parameter sets for " + std::to_string(count) +
                     " characters"};
  SceneGaze g;
  g.scene_ = &scene;
  g.frame_count_ = scene.frame_count();
  const int frames = g.frame_count_;

  // Head frames first: a character's head is everyone else's target.
  for (int c = 0; c < count; ++c) {
    const SceneCharacter& sc = scene.characters[c];
    if (sc.motion.frame_count() == 0) return about(sc, scene.file, "its clip has no frames");
    if (sc.motion.channel_count != sc.skeleton.channel_count())
      return about(sc, scene.file, "motion and skeleton disagree on the channel count");
    if (std::string bad = validate_params(params[c]); !bad.empty())
      return about(sc, scene.file, bad);
    auto head = build_head_frame(sc.skeleton, params[c]);
    if (!head) return about(sc, scene.file, head.error().str());
    auto ch = std::make_unique<Character>();
    ch->source = &sc;
    ch->params = params[c];
    ch->head = std::move(*head);
    ch->channels.assign(static_cast<size_t>(sc.motion.channel_count), 0.0);
    g.characters_.push_back(std::move(ch));
  }
  if (options.character_targets)
    for (int c = 0; c < count; ++c) {
      g.head_path_.push_back(world_head_path(scene.characters[c], g.characters_[c]->head, frames));
      g.head_step_.push_back(path_steps(g.head_path_.back()));
    }

  // The environment sampled at each character's frame numbers and fps, once per distinct pair.
  std::vector<std::vector<int>> sampled_numbers;
  std::vector<double> sampled_fps;
  std::vector<int> numbers(static_cast<size_t>(frames));
  for (int c = 0; c < count; ++c) {
    Character& ch = *g.characters_[c];
    for (int s = 0; s < frames; ++s) numbers[s] = scene_frame_number(ch.source->motion, s);
    int w = 0;
    while (w < static_cast<int>(g.worlds_.size()) &&
           !(sampled_numbers[w] == numbers && sampled_fps[w] == ch.params.fps))
      ++w;
    if (w == static_cast<int>(g.worlds_.size())) {
      g.worlds_.push_back(sample_environment(scene.environment, numbers, ch.params.fps));
      sampled_numbers.push_back(numbers);
      sampled_fps.push_back(ch.params.fps);
    }
    ch.world = w;
  }

  for (int c = 0; c < count; ++c) {
    Character& ch = *g.characters_[c];
    const SceneCharacter& sc = *ch.source;
    ch.names = g.worlds_[ch.world].names;
    if (options.character_targets)
      for (int other = 0; other < count; ++other)
        if (other != c) {
          ch.others.push_back(other);
          ch.names.push_back(scene.characters[other].name);
        }
    const size_t n = ch.names.size();
    ch.position.assign(n, glm::dvec3(0.0));
    ch.velocity.assign(n, glm::dvec3(0.0));
    ch.radius.assign(n, 0.0);
    ch.present.assign(n, 0);
    // Character targets never change size or presence: set once.
    const size_t first = n - ch.others.size();
    for (size_t i = 0; i < ch.others.size(); ++i) {
      ch.radius[first + i] = g.characters_[ch.others[i]]->head.length;
      ch.present[first + i] = 1;
    }
    ch.targets = {static_cast<int>(n), ch.position.data(), ch.radius.data(), ch.velocity.data(),
                  ch.present.data()};
    auto solver = make_gaze_solver(sc.skeleton, ch.head, ch.params, sc.motion.angle_scale());
    if (!solver) return about(sc, scene.file, solver.error().str());
    ch.solver = std::move(*solver);
  }
  return g;
}

int SceneGaze::clip_frame(int c, int frame) const {
  return std::min(frame, characters_[c]->source->motion.frame_count() - 1);
}

void SceneGaze::reset() {
  for (auto& ch : characters_) ch->solver->reset();
}

void SceneGaze::step_character(int c, int frame, double* channels, GazeFrame& out) {
  Character& ch = *characters_[c];
  const ScenePlacement& place = ch.source->placement;
  // The character's targets at this frame, moved into its own space.
  const EnvironmentFrame world = worlds_[ch.world].frame(frame);
  for (int o = 0; o < world.count; ++o) {
    ch.position[o] = place.to_local(world.position[o]);
    ch.velocity[o] = place.dir_to_local(world.velocity[o]);
    ch.radius[o] = world.radius[o];
    ch.present[o] = world.present[o];
  }
  const double fps = ch.params.fps;
  for (size_t i = 0; i < ch.others.size(); ++i) {
    const int other = ch.others[i];
    const size_t at = static_cast<size_t>(world.count) + i;
    ch.position[at] = place.to_local(head_path_[other][frame]);
    ch.velocity[at] = place.dir_to_local(head_step_[other][frame] * fps);
  }

  ch.solver->step(channels, ch.targets, out);
  out.fix = place.to_world(out.fix);
  for (int e = 0; e < 2; ++e) {
    out.eye_centre[e] = place.to_world(out.eye_centre[e]);
    out.eye_dir[e] = place.dir_to_world(out.eye_dir[e]);
  }
}

void SceneGaze::step(int frame) {
  for (int c = 0; c < character_count(); ++c) {
    Character& ch = *characters_[c];
    const Motion& m = ch.source->motion;
    std::memcpy(ch.channels.data(), m.frame(clip_frame(c, frame)),
                sizeof(double) * static_cast<size_t>(m.channel_count));
    step_character(c, frame, ch.channels.data(), ch.gaze);
  }
}

const GazeFrame& SceneGaze::gaze(int c) const { return characters_[c]->gaze; }
const double* SceneGaze::channels(int c) const { return characters_[c]->channels.data(); }
const EnvironmentFrame& SceneGaze::targets(int c) const { return characters_[c]->targets; }
const std::vector<std::string>& SceneGaze::target_names(int c) const {
  return characters_[c]->names;
}
const HeadFrame& SceneGaze::head(int c) const { return characters_[c]->head; }
const GazeParams& SceneGaze::params(int c) const { return characters_[c]->params; }

namespace {

// Steps character c of `g` through every frame of `motion` (its clip, rewritten in place).
void run_character(SceneGaze& g, int c, Motion& motion, GazeTrack& track) {
  const int n = motion.frame_count();
  track.resize(n);
  GazeFrame frame;
  for (int f = 0; f < n; ++f) {
    g.step_character(c, f, motion.frame(f), frame);
    track.set(f, frame);
  }
}

}  // namespace

Expected<std::vector<SceneCharacterGaze>> augment_scene(const Scene& scene,
                                                        const GazeParams& params,
                                                        const SceneGazeOptions& options) {
  return augment_scene(scene, std::vector<GazeParams>(scene.characters.size(), params), options);
}

Expected<std::vector<SceneCharacterGaze>> augment_scene(const Scene& scene,
                                                        const std::vector<GazeParams>& params,
                                                        const SceneGazeOptions& options) {
  auto gaze = SceneGaze::create(scene, params, options);
  if (!gaze) return gaze.error();
  gaze->reset();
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

Expected<std::vector<SceneCharacterTrack>> augment_scene_in_place(Scene& scene,
                                                                  const GazeParams& params,
                                                                  const SceneGazeOptions& options) {
  return augment_scene_in_place(scene, std::vector<GazeParams>(scene.characters.size(), params),
                                options);
}

Expected<std::vector<SceneCharacterTrack>> augment_scene_in_place(
    Scene& scene, const std::vector<GazeParams>& params, const SceneGazeOptions& options) {
  auto gaze = SceneGaze::create(scene, params, options);
  if (!gaze) return gaze.error();
  gaze->reset();
  std::vector<SceneCharacterTrack> out(scene.characters.size());
  for (int c = 0; c < gaze->character_count(); ++c) {
    out[c].target_names = gaze->target_names(c);
    run_character(*gaze, c, scene.characters[c].motion, out[c].track);
  }
  return out;
}

}  // namespace glance
