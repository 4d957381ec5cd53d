#include "ui/app/object_edits.h"

#include <algorithm>
#include <cstdlib>

namespace glance::ui {

namespace {

// The key at AMC frame `number`, or the one nearest to it.
const EnvironmentKey* nearest_key(const EnvironmentObject& object, int number) {
  const EnvironmentKey* best = nullptr;
  for (const EnvironmentKey& k : object.keys)
    if (!best || std::abs(k.frame - number) < std::abs(best->frame - number)) best = &k;
  return best;
}

// Puts `key` into the sorted keys, replacing one at the same frame.
void put_key(std::vector<EnvironmentKey>& keys, const EnvironmentKey& key) {
  auto at = std::lower_bound(keys.begin(), keys.end(), key.frame,
                             [](const EnvironmentKey& k, int n) { return k.frame < n; });
  if (at != keys.end() && at->frame == key.frame)
    *at = key;
  else
    keys.insert(at, key);
}

bool is_name_char_ok(char c) { return c != ' ' && c != '\t' && c != '#' && c != '\r' && c != '\n'; }

}  // namespace

ObjectPlace object_place(const Scene& scene, int o, int frame) {
  ObjectPlace place;
  if (o < 0 || o >= static_cast<int>(scene.environment.objects.size())) return place;
  const EnvironmentTrack& track = scene.objects;
  if (o < track.object_count && frame >= 0 && frame < track.frame_count) {
    const EnvironmentFrame row = track.frame(frame);
    if (row.present[o]) return {row.position[o], row.radius[o], true};
  }
  const EnvironmentObject& object = scene.environment.objects[static_cast<std::size_t>(o)];
  if (object.attached()) {
    const EnvironmentAttachment& a = *object.attachment;
    place.radius = a.radius;
    auto bone = resolve_attachment_bone(scene, a.bone);
    if (bone && scene.frame_count() > 0)
      place.position = attachment_position(scene, *bone, a.offset,
                                           std::clamp(frame, 0, scene.frame_count() - 1));
    return place;
  }
  const std::vector<int> numbers = scene.frame_numbers();
  const int number = numbers.empty() ? 0
                                     : numbers[static_cast<std::size_t>(std::clamp(
                                           frame, 0, static_cast<int>(numbers.size()) - 1))];
  if (const EnvironmentKey* k = nearest_key(object, number)) {
    place.position = k->position;
    place.radius = k->radius;
  }
  return place;
}

std::string unique_object_name(const Scene& scene, const Environment& env) {
  for (int i = 1;; ++i) {
    std::string name = "object" + std::to_string(i);
    if (bad_object_name(scene, env, -1, name).empty()) return name;
  }
}

std::string bad_object_name(const Scene& scene, const Environment& env, int o,
                            const std::string& name) {
  if (name.empty()) return "an object needs a name";
  if (!std::all_of(name.begin(), name.end(), is_name_char_ok))
    return "an object's name cannot hold spaces or '#': '" + name + "'";
  if (name == "attach") return "'attach' starts an attach line; choose another name";
  for (std::size_t i = 0; i < env.objects.size(); ++i)
    if (static_cast<int>(i) != o && env.objects[i].name == name)
      return "there is already an object called '" + name + "'";
  if (scene.find(name) >= 0) return "there is already a character called '" + name + "'";
  return "";
}

void set_object_place(EnvironmentObject& object, const Scene& scene, int frame, int number,
                      int first, int last, const glm::dvec3& position, double radius) {
  if (object.attached()) {
    EnvironmentAttachment& a = *object.attachment;
    a.radius = radius;
    auto bone = resolve_attachment_bone(scene, a.bone);
    if (bone && scene.frame_count() > 0)
      a.offset =
          attachment_offset(scene, *bone, position, std::clamp(frame, 0, scene.frame_count() - 1));
    return;
  }
  auto& keys = object.keys;
  if (keys.size() == 1 && keys.front().frame != number) {
    // A static object becomes keyed: it stays where it was up to its old key and holds the
    // new place after the new one, on every frame of the clip.
    const EnvironmentKey old = keys.front();
    const EnvironmentKey moved{number, position, radius};
    const EnvironmentKey& early = old.frame < number ? old : moved;
    const EnvironmentKey& late = old.frame < number ? moved : old;
    put_key(keys, moved);
    if (first < early.frame) put_key(keys, {first, early.position, early.radius});
    if (last > late.frame) put_key(keys, {last, late.position, late.radius});
    return;
  }
  put_key(keys, {number, position, radius});
}

bool delete_object_key(EnvironmentObject& object, int number) {
  auto& keys = object.keys;
  auto at = std::find_if(keys.begin(), keys.end(),
                         [&](const EnvironmentKey& k) { return k.frame == number; });
  if (at == keys.end() || keys.size() == 1) return false;
  keys.erase(at);
  return true;
}

void attach_object(EnvironmentObject& object, const Scene& scene, SceneBone bone, int frame,
                   const ObjectPlace& place) {
  EnvironmentAttachment a;
  a.bone = attachment_bone_name(scene, bone.character, bone.bone);
  a.radius = place.radius;
  if (scene.frame_count() > 0)
    a.offset = attachment_offset(scene, bone, place.position,
                                 std::clamp(frame, 0, scene.frame_count() - 1));
  object.keys.clear();
  object.attachment = a;
}

void detach_object(EnvironmentObject& object, int number, const ObjectPlace& place) {
  object.attachment.reset();
  object.keys = {{number, place.position, place.radius}};
}

std::vector<int> object_key_frames(const EnvironmentObject& object,
                                   const std::vector<int>& frame_numbers) {
  std::vector<int> frames;
  if (object.attached() || object.keys.empty()) return frames;
  std::size_t k = 0;
  for (std::size_t f = 0; f < frame_numbers.size(); ++f) {
    const int n = frame_numbers[f];
    while (k < object.keys.size() && object.keys[k].frame < n) ++k;
    if (k < object.keys.size() && object.keys[k].frame == n) frames.push_back(static_cast<int>(f));
  }
  return frames;
}

}  // namespace glance::ui
