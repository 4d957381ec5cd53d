#include "core/evaluate/gaze_evaluator.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "core/gaze/gaze_solver.h"
#include "core/gaze/solver_factory.h"
#include "core/kinematics/pose.h"
#include "core/util/parallel_for.h"

namespace glance {

struct GazeEvaluator::Character {
  const SceneCharacter* source = nullptr;
  GazeParams params;
  HeadFrame head;  // the solver may keep a reference: it lives here, at a fixed address
  std::unique_ptr<GazeSolver> solver;
  std::vector<int> others;         // the characters it can look at, in target order
  std::vector<std::string> names;  // its targets' names
  // Its targets at the current frame, in its own ASF space: rows of names.size() objects that
  // step_character() refills (sized once here, so stepping allocates nothing).
  std::vector<glm::dvec3> position, velocity;
  std::vector<double> radius;
  std::vector<std::uint8_t> present;
  // The directives resolved to its targets (empty when the environment has none): a weight
  // factor per target, and per scene frame the `look` target and a row of ignore flags.
  std::vector<double> priority;
  std::vector<int> look;
  std::vector<std::uint8_t> ignored;
  EnvironmentFrame targets;
  std::vector<double> channels;
  GazeFrame gaze;
};

namespace {

// The eye midpoint of a character's head at every scene frame, in the world, from its captured
// motion; a clip shorter than the scene holds its last frame.
std::vector<glm::dvec3> world_head_path(const SceneCharacter& c, const HeadFrame& head,
                                        int frames) {
  std::vector<glm::dvec3> path(static_cast<std::size_t>(frames));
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

// Resolves the environment's directives to the targets `names` of character `who` over the
// scene's frames (`numbers`: the AMC frame number of each), in file order so that the later
// line wins where two disagree on a frame. A name with no target (an object deleted in the
// editor) is skipped, and so is a line for another character's gaze.
void resolve_directives(const std::vector<GazeDirective>& directives, const std::string& who,
                        const std::vector<std::string>& names, const std::vector<int>& numbers,
                        std::vector<double>& priority, std::vector<int>& look,
                        std::vector<std::uint8_t>& ignored) {
  const auto applies = [&who](const GazeDirective& d) { return d.who.empty() || d.who == who; };
  bool ranged = false;
  for (const GazeDirective& d : directives)
    ranged = ranged || (d.kind != DirectiveKind::priority && applies(d));
  const std::size_t n = names.size(), frames = numbers.size();
  priority.assign(n, 1.0);
  if (ranged) {
    look.assign(frames, -1);
    ignored.assign(frames * n, 0);
  }
  for (const GazeDirective& d : directives) {
    const auto it = std::find(names.begin(), names.end(), d.name);
    if (it == names.end() || !applies(d)) continue;
    const int t = static_cast<int>(it - names.begin());
    if (d.kind == DirectiveKind::priority) {
      priority[t] = d.factor;
      continue;
    }
    for (std::size_t f = 0; f < frames; ++f) {
      if (numbers[f] < d.first || numbers[f] > d.last) continue;
      std::uint8_t& ig = ignored[f * n + t];
      if (d.kind == DirectiveKind::look) {
        look[f] = t;
        ig = 0;
      } else {
        ig = 1;
        if (look[f] == t) look[f] = -1;
      }
    }
  }
}

// An error about character `c`: in a .scene it names the scene file and the character's line;
// a lone clip's errors are the model's own (they already name the file they are about).
Error about(const Scene& scene, const SceneCharacter& c, Error error) {
  if (!scene.is_multi()) return error;
  return Error{scene.file, c.line, "character '" + c.name + "': " + error.str()};
}

}  // namespace

GazeEvaluator::GazeEvaluator(GazeEvaluator&&) noexcept = default;
GazeEvaluator& GazeEvaluator::operator=(GazeEvaluator&&) noexcept = default;
GazeEvaluator::~GazeEvaluator() = default;

Expected<GazeEvaluator> GazeEvaluator::create(const Scene& scene) {
  const int count = static_cast<int>(scene.characters.size());
  GazeEvaluator g;
  g.scene_ = &scene;
  g.frame_count_ = scene.frame_count();
  const int frames = g.frame_count_;
  const EnvironmentTrack& world = scene.objects;
  if (world.frame_count != frames)
    return Error{"", 0,
                 "environment sampled for " + std::to_string(world.frame_count) +
                     (scene.is_multi() ? " frames, the scene has " : " frames, the clip has ") +
                     std::to_string(frames)};

  // Head frames first: a character's head is everyone else's target.
  for (int c = 0; c < count; ++c) {
    const SceneCharacter& sc = scene.characters[c];
    if (scene.is_multi() && sc.motion.frame_count() == 0)
      return about(scene, sc, Error{"", 0, "its clip has no frames"});
    if (sc.motion.channel_count != sc.skeleton.channel_count())
      return about(scene, sc, Error{"", 0, "motion and skeleton disagree on the channel count"});
    if (scene.is_multi())
      if (std::string bad = validate_params(sc.params); !bad.empty())
        return about(scene, sc, Error{"", 0, bad});
    auto head = build_head_frame(sc.skeleton, sc.params);
    if (!head) return about(scene, sc, head.error());
    auto ch = std::make_unique<Character>();
    ch->source = &sc;
    ch->params = sc.params;
    ch->head = std::move(*head);
    ch->channels.assign(static_cast<std::size_t>(sc.motion.channel_count), 0.0);
    g.stateful_ = g.stateful_ || sc.params.model != GazeModel::thesis;
    g.characters_.push_back(std::move(ch));
  }
  const bool character_targets = scene.options.character_targets && count > 1;
  if (character_targets) {
    // Each head's path is its own clip's forward kinematics: all of them side by side.
    g.head_path_.resize(static_cast<std::size_t>(count));
    g.head_step_.resize(static_cast<std::size_t>(count));
    parallel_for(g.head_path_.size(), [&](std::size_t c) {
      g.head_path_[c] = world_head_path(scene.characters[c], g.characters_[c]->head, frames);
      g.head_step_[c] = path_steps(g.head_path_[c]);
    });
  }

  const std::vector<int> numbers = scene.frame_numbers();
  for (int c = 0; c < count; ++c) {
    Character& ch = *g.characters_[c];
    const SceneCharacter& sc = *ch.source;
    ch.names = world.names;
    if (character_targets)
      for (int other = 0; other < count; ++other)
        if (other != c) {
          ch.others.push_back(other);
          ch.names.push_back(scene.characters[other].name);
        }
    const std::size_t n = ch.names.size();
    ch.position.assign(n, glm::dvec3(0.0));
    ch.velocity.assign(n, glm::dvec3(0.0));
    ch.radius.assign(n, 0.0);
    ch.present.assign(n, 0);
    // Character targets never change size or presence: set once.
    const std::size_t first = n - ch.others.size();
    for (std::size_t i = 0; i < ch.others.size(); ++i) {
      ch.radius[first + i] = g.characters_[ch.others[i]]->head.length;
      ch.present[first + i] = 1;
    }
    ch.targets = {static_cast<int>(n), ch.position.data(), ch.radius.data(), ch.velocity.data(),
                  ch.present.data()};
    if (!scene.environment.directives.empty()) {
      resolve_directives(scene.environment.directives, sc.name, ch.names, numbers, ch.priority,
                         ch.look, ch.ignored);
      ch.targets.priority = ch.priority.data();
    }
    auto solver = make_gaze_solver(sc.skeleton, ch.head, ch.params, sc.motion.angle_scale());
    if (!solver) return about(scene, sc, solver.error());
    ch.solver = std::move(*solver);
  }
  g.checkpointable_ = g.stateful_;
  for (const auto& ch : g.characters_)
    g.checkpointable_ = g.checkpointable_ && ch->solver->clone() != nullptr;
  g.reset();
  return g;
}

int GazeEvaluator::clip_frame(int c, int frame) const {
  return std::min(frame, characters_[c]->source->motion.frame_count() - 1);
}

void GazeEvaluator::reset() {
  for (auto& ch : characters_) ch->solver->reset();
  checkpoints_.clear();
  last_frame_ = -1;
}

void GazeEvaluator::step_character(int c, int frame, double* channels, const BonePose* captured,
                                   GazeFrame& out) {
  Character& ch = *characters_[c];
  const ScenePlacement& place = ch.source->placement;
  // The character's targets at this frame, moved into its own space.
  const EnvironmentFrame world = scene_->objects.frame(frame);
  for (int o = 0; o < world.count; ++o) {
    ch.position[o] = place.to_local(world.position[o]);
    ch.velocity[o] = place.dir_to_local(world.velocity[o]);
    ch.radius[o] = world.radius[o];
    ch.present[o] = world.present[o];
  }
  const double fps = ch.params.fps;
  for (std::size_t i = 0; i < ch.others.size(); ++i) {
    const int other = ch.others[i];
    const std::size_t at = static_cast<std::size_t>(world.count) + i;
    ch.position[at] = place.to_local(head_path_[other][frame]);
    ch.velocity[at] = place.dir_to_local(head_step_[other][frame] * fps);
  }
  if (!ch.look.empty()) {
    ch.targets.look = ch.look[frame];
    ch.targets.ignored = ch.ignored.data() + static_cast<std::size_t>(frame) * ch.names.size();
  }

  ch.solver->step_posed(channels, captured, ch.targets, out);
  out.fix = place.to_world(out.fix);
  for (int e = 0; e < 2; ++e) {
    out.eye_centre[e] = place.to_world(out.eye_centre[e]);
    out.eye_dir[e] = place.dir_to_world(out.eye_dir[e]);
  }
}

void GazeEvaluator::step_captured(int c, int frame) {
  Character& ch = *characters_[c];
  const Motion& m = ch.source->motion;
  if (m.frame_count() == 0) return;
  std::memcpy(ch.channels.data(), m.frame(clip_frame(c, frame)),
              sizeof(double) * static_cast<std::size_t>(m.channel_count));
  step_character(c, frame, ch.channels.data(), ch.gaze);
}

void GazeEvaluator::step_all(int frame) {
  for (int c = 0; c < character_count(); ++c) step_captured(c, frame);
}

void GazeEvaluator::keep_checkpoints(bool on) {
  keep_checkpoints_ = on;
  if (!on) checkpoints_.clear();
}

bool GazeEvaluator::checkpoint_due(int frame, std::size_t kept) const {
  return keep_checkpoints_ && checkpointable_ && frame % kCheckpointFrames == 0 &&
         frame / kCheckpointFrames == static_cast<int>(kept);
}

void GazeEvaluator::advance(int frame) {
  if (checkpoint_due(frame, checkpoints_.size())) {
    std::vector<std::unique_ptr<GazeSolver>> states;
    for (const auto& ch : characters_) states.push_back(ch->solver->clone());
    checkpoints_.push_back(std::move(states));
  }
  step_all(frame);
}

void GazeEvaluator::seek(int frame) {
  // Stateful models (saccades, head lag) depend on every earlier frame: the frames from the
  // nearest known state on are stepped, as augment runs them, so the viewer shows what it
  // exports.
  int from = last_frame_ >= 0 && last_frame_ < frame ? last_frame_ + 1 : -1;
  const int k = std::min(frame / kCheckpointFrames, static_cast<int>(checkpoints_.size()) - 1);
  if (k >= 0 && k * kCheckpointFrames > from) {
    for (std::size_t c = 0; c < characters_.size(); ++c)
      characters_[c]->solver = checkpoints_[static_cast<std::size_t>(k)][c]->clone();
    from = k * kCheckpointFrames;
  } else if (from < 0) {
    for (auto& ch : characters_) ch->solver->reset();
    from = 0;
  }
  // Over many frames each character steps through them on its own, side by side with the
  // others (they are independent: step_character), keeping its part of every checkpoint the
  // frames in order would keep; the same states, bit for bit.
  const std::size_t n = characters_.size();
  if (n < 2 || frame - from < kSideBySideFrames) {
    for (int f = from; f < frame; ++f) advance(f);
    return;
  }
  std::vector<int> kept;  // the frames whose checkpoints advance() would keep on the way
  for (int f = from; f < frame; ++f)
    if (checkpoint_due(f, checkpoints_.size() + kept.size())) kept.push_back(f);
  const std::size_t first = checkpoints_.size();
  checkpoints_.resize(first + kept.size());
  for (std::size_t k = first; k < checkpoints_.size(); ++k) checkpoints_[k].resize(n);
  parallel_for(n, [&](std::size_t c) {
    std::size_t next = 0;
    for (int f = from; f < frame; ++f) {
      if (next < kept.size() && kept[next] == f)
        checkpoints_[first + next++][c] = characters_[c]->solver->clone();
      step_captured(static_cast<int>(c), f);
    }
  });
}

void GazeEvaluator::evaluate(int frame) {
  if (frame_count_ == 0) return;
  frame = std::clamp(frame, 0, frame_count_ - 1);
  if (frame != last_frame_ + 1 && stateful_) seek(frame);
  advance(frame);
  last_frame_ = frame;
}

const GazeFrame& GazeEvaluator::gaze(int c) const { return characters_[c]->gaze; }
const double* GazeEvaluator::channels(int c) const { return characters_[c]->channels.data(); }
const EnvironmentFrame& GazeEvaluator::targets(int c) const { return characters_[c]->targets; }
const std::vector<std::string>& GazeEvaluator::target_names(int c) const {
  return characters_[c]->names;
}
const HeadFrame& GazeEvaluator::head(int c) const { return characters_[c]->head; }
const GazeParams& GazeEvaluator::params(int c) const { return characters_[c]->params; }

}  // namespace glance
