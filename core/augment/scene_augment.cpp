#include "core/augment/scene_augment.h"

#include <algorithm>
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
  EnvironmentTrack targets;  // its own ASF space, scene frames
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
// motion.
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

// Velocity of `path` at frame s, `fps` frames per second: central difference inside, one-sided
// at the ends, zero for a single frame (as sample_environment() measures objects).
glm::dvec3 path_velocity(const std::vector<glm::dvec3>& path, int s, double fps) {
  const int n = static_cast<int>(path.size());
  const int a = s > 0 ? s - 1 : s;
  const int b = s + 1 < n ? s + 1 : s;
  if (a == b) return glm::dvec3(0.0);
  return (path[b] - path[a]) * (fps / double(b - a));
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
  std::vector<std::vector<glm::dvec3>> heads;
  if (options.character_targets)
    for (int c = 0; c < count; ++c)
      heads.push_back(world_head_path(scene.characters[c], g.characters_[c]->head, frames));

  const int env_objects = static_cast<int>(scene.environment.objects.size());
  const int others = options.character_targets ? count - 1 : 0;
  std::vector<int> numbers(static_cast<size_t>(frames));
  for (int c = 0; c < count; ++c) {
    Character& ch = *g.characters_[c];
    const SceneCharacter& sc = *ch.source;
    for (int s = 0; s < frames; ++s) numbers[s] = scene_frame_number(sc.motion, s);
    const EnvironmentTrack world = sample_environment(scene.environment, numbers, ch.params.fps);

    EnvironmentTrack& t = ch.targets;
    const int no = env_objects + others;
    t.object_count = no;
    t.frame_count = frames;
    t.names = world.names;
    const size_t cells = static_cast<size_t>(frames) * static_cast<size_t>(no);
    t.position.assign(cells, glm::dvec3(0.0));
    t.radius.assign(cells, 0.0);
    t.velocity.assign(cells, glm::dvec3(0.0));
    t.present.assign(cells, 0);
    const ScenePlacement& place = sc.placement;
    for (int s = 0; s < frames; ++s) {
      const size_t row = static_cast<size_t>(s) * no;
      const size_t src = static_cast<size_t>(s) * env_objects;
      for (int o = 0; o < env_objects; ++o) {
        t.position[row + o] = place.to_local(world.position[src + o]);
        t.velocity[row + o] = place.dir_to_local(world.velocity[src + o]);
        t.radius[row + o] = world.radius[src + o];
        t.present[row + o] = world.present[src + o];
      }
    }
    if (options.character_targets) {
      int o = env_objects;
      for (int other = 0; other < count; ++other) {
        if (other == c) continue;
        t.names.push_back(scene.characters[other].name);
        const double radius = g.characters_[other]->head.length;
        for (int s = 0; s < frames; ++s) {
          const size_t at = static_cast<size_t>(s) * no + o;
          t.position[at] = place.to_local(heads[other][s]);
          t.velocity[at] = place.dir_to_local(path_velocity(heads[other], s, ch.params.fps));
          t.radius[at] = radius;
          t.present[at] = 1;
        }
        ++o;
      }
    }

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
  ch.solver->step(channels, ch.targets.frame(frame), out);
  const ScenePlacement& place = ch.source->placement;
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
const EnvironmentTrack& SceneGaze::targets(int c) const { return characters_[c]->targets; }
const std::vector<std::string>& SceneGaze::target_names(int c) const {
  return characters_[c]->targets.names;
}
const HeadFrame& SceneGaze::head(int c) const { return characters_[c]->head; }
const GazeParams& SceneGaze::params(int c) const { return characters_[c]->params; }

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
  SceneGaze& g = *gaze;
  g.reset();
  std::vector<SceneCharacterGaze> out(scene.characters.size());
  GazeFrame frame;
  for (int c = 0; c < g.character_count(); ++c) {
    const SceneCharacter& sc = scene.characters[c];
    SceneCharacterGaze& r = out[c];
    r.name = sc.name;
    r.motion = sc.motion;
    r.target_names = g.target_names(c);
    const int n = r.motion.frame_count();
    r.track.resize(n);
    for (int f = 0; f < n; ++f) {
      g.step_character(c, f, r.motion.frame(f), frame);
      r.track.set(f, frame);
    }
  }
  return out;
}

}  // namespace glance
