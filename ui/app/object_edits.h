#pragma once
// The editor's changes to one environment object, as plain functions on the document's
// Environment (no undo, no FLTK; ObjectEditor wraps each in one Document::edit()).
//
// Keys follow the environment format: an object with one key is static (there on every
// frame), one with more is there from its first to its last key and moves linearly between
// them. Setting a value at a frame is auto-key, as in Maya and Blender: the key at that frame
// changes, or a key is added there.

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/io/environment.h"
#include "core/scene/scene.h"
#include "core/scene/scene_environment.h"

namespace glance::ui {

// Where object o stands at scene frame `frame`, in world coordinates, and its radius. When it
// is not there on that frame (before its first key, after its last, outside an attach range),
// `present` is false and the values are its nearest key's (or its bone's, for an attachment).
struct ObjectPlace {
  glm::dvec3 position{0.0};
  double radius = 0.0;
  bool present = false;
};
ObjectPlace object_place(const Scene& scene, int o, int frame);

// "object1", "object2", ...: the first such name no object and no character has.
std::string unique_object_name(const Scene& scene, const Environment& env);
// Why `name` cannot be object o's name ("" when it can): empty, white space or '#' in it,
// or the name of another object or of a character.
std::string bad_object_name(const Scene& scene, const Environment& env, int o,
                            const std::string& name);

// Sets the object's position and radius at AMC frame `number` (auto-key). A static object
// moved at another frame becomes keyed; so that it is still there on every frame of the clip,
// it also gets keys at the clip's first and last frame numbers (`first`, `last`) holding its
// position before and after. An attached object gets the offset from its bone that puts it
// there (`scene` and `frame`, the scene frame of `number`, place the bone).
void set_object_place(EnvironmentObject& object, const Scene& scene, int frame, int number,
                      int first, int last, const glm::dvec3& position, double radius);

// Removes the key at AMC frame `number`; false when there is none, or it is the object's only
// key (delete the object instead).
bool delete_object_key(EnvironmentObject& object, int number);

// Makes the object ride on `bone` (written as the scene writes it), keeping `place` (where it
// is at scene frame `frame`) as the offset and radius.
void attach_object(EnvironmentObject& object, const Scene& scene, SceneBone bone, int frame,
                   const ObjectPlace& place);
// Makes an attached object keyed again: one key (static) at AMC frame `number` at `place`.
void detach_object(EnvironmentObject& object, int number, const ObjectPlace& place);

// The scene frames (0-based, ascending) that carry a key of the object: keys at AMC numbers
// the scene does not show are left out; an attached object has none.
std::vector<int> object_key_frames(const EnvironmentObject& object,
                                   const std::vector<int>& frame_numbers);

}  // namespace glance::ui
