#include "core/scene/scene_environment.h"

#include <algorithm>
#include <vector>

#include <glm/matrix.hpp>

#include "core/io/environment_track.h"
#include "core/kinematics/pose.h"
#include "core/scene/scene.h"

namespace glance {

namespace {

// The clip frame of `c` shown at scene frame `s`: a clip shorter than the scene holds its last.
int clip_frame(const SceneCharacter& c, int s) { return std::min(s, c.motion.frame_count() - 1); }

// `pose` of character `c` at scene frame `s`, from its captured motion.
void pose_at(const SceneCharacter& c, int s, Pose& pose) {
  compute_pose(c.skeleton, c.motion.frame(clip_frame(c, s)), c.motion.angle_scale(), pose);
}

// A pose of `c` at scene frame `s`, made for the one call (allocates).
Pose posed(const SceneCharacter& c, int s) {
  Pose pose;
  pose.resize(c.skeleton.bone_count());
  pose_at(c, s, pose);
  return pose;
}

// The world point `offset` (in bone `b`'s axis frame R·C) from the end of bone `b` of `c`.
glm::dvec3 carried_point(const SceneCharacter& c, const Pose& pose, int b,
                         const glm::dvec3& offset) {
  return c.placement.to_world(pose.end[b] + pose.frame[b] * offset);
}

// Bone `name` of character `c`, or why not.
Expected<SceneBone> bone_of(const Scene& scene, int c, const std::string& name) {
  const SceneCharacter& who = scene.characters[c];
  const int b = who.skeleton.find(name);
  if (b >= 0) return SceneBone{c, b};
  const std::string skeleton =
      who.asf_path.empty() ? std::string("its skeleton") : "skeleton '" + who.asf_path + "'";
  return Error{"", 0,
               "unknown bone '" + name + "'" +
                   (scene.is_multi() ? " of character '" + who.name + "'" : std::string()) + " (" +
                   skeleton + " has no such bone)"};
}

// "alice, bob and carol".
std::string character_list(const Scene& scene) {
  std::string out;
  const std::size_t n = scene.characters.size();
  for (std::size_t i = 0; i < n; ++i)
    out += (i == 0 ? "" : i + 1 == n ? " and " : ", ") + scene.characters[i].name;
  return out;
}

// An attached object of scene.environment and the bone that carries it.
struct Carried {
  int object = 0;
  SceneBone bone;
};

// Fills the rows of `carried` in scene.objects (their rows cleared, the track sized for the
// environment at the scene frames `numbers`) from the captured motions: one pose per carrying
// character, computed once per scene frame on which it carries something; then their velocities.
void fill_carried(Scene& scene, const std::vector<Carried>& carried,
                  const std::vector<int>& numbers) {
  EnvironmentTrack& t = scene.objects;
  const int no = t.object_count;
  Pose pose;
  std::vector<const Carried*> mine;
  for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c) {
    const SceneCharacter& who = scene.characters[c];
    mine.clear();
    for (const Carried& k : carried)
      if (k.bone.character == c) mine.push_back(&k);
    if (mine.empty() || who.motion.frame_count() == 0) continue;
    pose.resize(who.skeleton.bone_count());
    for (int s = 0; s < t.frame_count; ++s) {
      bool posed = false;
      for (const Carried* k : mine) {
        const EnvironmentAttachment& a = *scene.environment.objects[k->object].attachment;
        if (a.ranged && (numbers[s] < a.first || numbers[s] > a.last)) continue;
        if (!posed) pose_at(who, s, pose);
        posed = true;
        const std::size_t at = static_cast<std::size_t>(s) * no + k->object;
        t.position[at] = carried_point(who, pose, k->bone.bone, a.offset);
        t.radius[at] = a.radius;
        t.present[at] = 1;
      }
    }
  }
  for (const Carried& k : carried) fill_object_velocity(t, k.object, numbers, scene.fps);
}

// The bone that carries object `o`; false when `o` is keyed or its bone does not resolve.
bool carrier_of(const Scene& scene, int o, SceneBone& bone) {
  const EnvironmentObject& obj = scene.environment.objects[o];
  if (!obj.attached() || scene.characters.empty()) return false;
  auto resolved = resolve_attachment_bone(scene, obj.attachment->bone);
  if (resolved) bone = *resolved;
  return resolved.ok();
}

}  // namespace

Expected<SceneBone> resolve_attachment_bone(const Scene& scene, const std::string& bone) {
  const std::size_t slash = bone.find('/');
  if (!scene.is_multi()) {
    if (scene.characters.empty())
      return Error{"", 0, "no skeleton to carry the object on bone '" + bone + "'"};
    const SceneCharacter& c = scene.characters[0];
    if (c.skeleton.find(bone) >= 0 || slash == std::string::npos) return bone_of(scene, 0, bone);
    const std::string who = bone.substr(0, slash);
    if (who != c.name)
      return Error{"", 0,
                   "unknown character '" + who + "' (the clip's character is '" + c.name +
                       "'; a lone clip's bone needs no character)"};
    return bone_of(scene, 0, bone.substr(slash + 1));
  }
  if (slash == std::string::npos)
    return Error{"", 0, "expected <character>/<bone> in a scene's environment, got '" + bone + "'"};
  const std::string who = bone.substr(0, slash);
  const int c = scene.find(who);
  if (c < 0)
    return Error{"", 0,
                 "unknown character '" + who + "' (the scene has " + character_list(scene) + ")"};
  return bone_of(scene, c, bone.substr(slash + 1));
}

std::string attachment_bone_name(const Scene& scene, int c, int b) {
  const SceneCharacter& who = scene.characters[c];
  return scene.is_multi() ? who.name + "/" + who.skeleton.name(b) : who.skeleton.name(b);
}

Expected<void> check_attachments(const Scene& scene) {
  if (scene.characters.empty()) return {};
  for (const EnvironmentObject& o : scene.environment.objects) {
    if (!o.attached()) continue;
    auto bone = resolve_attachment_bone(scene, o.attachment->bone);
    if (!bone) return Error{scene.environment.file, o.line, bone.error().message};
  }
  return {};
}

Expected<void> check_directives(const Scene& scene) {
  const Environment& env = scene.environment;
  for (const GazeDirective& d : env.directives) {
    if (!d.who.empty() && !(scene.is_multi() && scene.find(d.who) >= 0))
      return Error{env.file, d.line,
                   scene.is_multi() ? "unknown character '" + d.who + "' (the scene has " +
                                          character_list(scene) + ")"
                                    : "'" + d.who +
                                          "' after the name: only a .scene's environment names "
                                          "whose gaze a line directs"};
    bool known = false;
    for (const EnvironmentObject& o : env.objects) known = known || o.name == d.name;
    if (known || (scene.is_multi() && scene.find(d.name) >= 0)) continue;
    return Error{env.file, d.line,
                 "unknown name '" + d.name +
                     (scene.is_multi() ? "' (expected an object of this file or a character)"
                                       : "' (expected an object of this file)")};
  }
  return {};
}

glm::dvec3 attachment_position(const Scene& scene, SceneBone bone, const glm::dvec3& offset,
                               int frame) {
  const SceneCharacter& c = scene.characters[bone.character];
  const Pose pose = posed(c, frame);
  return carried_point(c, pose, bone.bone, offset);
}

glm::dvec3 attachment_offset(const Scene& scene, SceneBone bone, const glm::dvec3& world,
                             int frame) {
  const SceneCharacter& c = scene.characters[bone.character];
  const Pose pose = posed(c, frame);
  // W = R·C is a rotation: its inverse is its transpose.
  return glm::transpose(pose.frame[bone.bone]) *
         (c.placement.to_local(world) - pose.end[bone.bone]);
}

void sample_scene_object(Scene& scene, int o) {
  const std::vector<int> numbers = scene.frame_numbers();
  sample_environment_object(scene.environment, o, numbers, scene.fps, scene.objects);
  scene.objects.names[o] = scene.environment.objects[o].name;
  if (SceneBone bone; carrier_of(scene, o, bone)) fill_carried(scene, {{o, bone}}, numbers);
}

// Declared in scene.h; here beside the attached objects' sampling it shares.
void sample_scene_environment(Scene& scene) {
  const std::vector<int> numbers = scene.frame_numbers();
  scene.objects = sample_environment(scene.environment, numbers, scene.fps);
  std::vector<Carried> carried;
  for (int o = 0; o < static_cast<int>(scene.environment.objects.size()); ++o)
    if (SceneBone bone; carrier_of(scene, o, bone)) carried.push_back({o, bone});
  if (!carried.empty()) fill_carried(scene, carried, numbers);
}

EnvironmentTrack environment_in_character_space(const EnvironmentTrack& world,
                                                const ScenePlacement& placement) {
  EnvironmentTrack local = world;
  for (glm::dvec3& p : local.position) p = placement.to_local(p);
  for (glm::dvec3& v : local.velocity) v = placement.dir_to_local(v);
  return local;
}

}  // namespace glance
