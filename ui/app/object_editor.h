#pragma once
// The viewer's object editing: the selected object and every command on it (add, move, size,
// key, rename, delete, attach, detach), each one undo step of the document; a drag shows live
// (Document::preview_object) and is recorded once, when it ends. No FLTK: the viewport and the
// object panel call these; tests drive them alone.

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/scene/scene_environment.h"
#include "ui/app/dialogs.h"
#include "ui/app/document.h"
#include "ui/app/object_edits.h"
#include "ui/app/playback.h"

namespace glance::ui {

class ObjectEditor {
 public:
  // All three must outlive the editor.
  ObjectEditor(Document& document, Playback& playback, Dialogs& dialogs)
      : document_(document), playback_(playback), dialogs_(dialogs) {}

  // The selected object's index in the environment, or -1 (also after it was deleted or an
  // undo removed it).
  int selected() const;
  void select(int o);
  const EnvironmentObject* selected_object() const;
  // Where the selected object is on the current frame.
  ObjectPlace selected_place() const;

  // --- Commands (false when refused: the dialog says why, nothing changes). ---
  // A new static object called object1, object2, ... centred at `position`, selected.
  bool add_object(const glm::dvec3& position, double radius);
  // Puts the selected object at `position` on the current frame (auto-key).
  bool move_selected(const glm::dvec3& position);
  bool set_selected_size(double radius);
  // A key at the current frame with the object's place there (a static object stays static).
  bool set_key();
  // Removes the selected object's key at the current frame.
  bool delete_key();
  bool rename_selected(const std::string& name);
  bool delete_selected();
  bool attach_selected(SceneBone bone);
  bool detach_selected();

  // The scene frames that carry a key of the selected object (timeline ticks).
  std::vector<int> key_frames() const;
  // The scene frame of the selected object's previous (direction < 0) or next key from the
  // current frame, or -1.
  int adjacent_key(int direction) const;

  // --- Dragging the selected object. ---
  // Starts a drag (false without a selection).
  bool begin_drag();
  bool dragging() const { return drag_object_ >= 0; }
  // Shows the object at `position` on the current frame; no undo step yet.
  void drag_to(const glm::dvec3& position);
  // Records the drag as one step ("Move Object"); nothing when it never moved.
  void end_drag();
  // Where the drag started (the object's place then).
  const ObjectPlace& drag_start() const { return drag_start_; }

 private:
  // The current frame's AMC number, and the clip's first and last.
  int frame_number() const;
  // Replaces object o with `object` as one step.
  bool replace(const std::string& label, int o, const EnvironmentObject& object);
  bool refuse(const std::string& why) const;
  EnvironmentObject placed(int o, const glm::dvec3& position, double radius) const;

  Document& document_;
  Playback& playback_;
  Dialogs& dialogs_;
  int selected_ = -1;
  int drag_object_ = -1;
  bool drag_moved_ = false;
  ObjectPlace drag_start_;
  EnvironmentObject drag_result_;
};

}  // namespace glance::ui
