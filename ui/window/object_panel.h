#pragma once
// The object panel: the selected environment object's name, kind, position and size on the
// current frame, the bone that carries it and its keys, as editable fields; and the buttons of
// the Edit menu's object commands. Every change goes through the session's ObjectEditor (one
// undo step each); `on_change` lets the window redraw.

#include <functional>
#include <string>
#include <vector>

#include <FL/Fl_Box.H>
#include <FL/Fl_Button.H>
#include <FL/Fl_Choice.H>
#include <FL/Fl_Group.H>
#include <FL/Fl_Hold_Browser.H>
#include <FL/Fl_Input.H>
#include <FL/Fl_Value_Input.H>

#include "ui/app/viewer_session.h"

namespace glance::ui {

class ObjectPanel : public Fl_Group {
 public:
  ObjectPanel(int x, int y, int w, int h, ViewerSession& model);

  // Shows the selected object on the current frame (fields being typed in keep their text).
  void sync_from_model();

  Fl_Input* name_input() { return name_; }
  Fl_Box* kind_box() { return kind_; }
  // Position x, y, z (world ASF units) on the current frame.
  Fl_Value_Input* position_input(int axis) { return position_[axis]; }
  Fl_Value_Input* size_input() { return size_; }
  // "(keyed)" then every bone of every character ("<character>/<bone>" in a scene).
  Fl_Choice* bone_choice() { return bone_; }
  // One line per key: "frame N  x y z  r"; picking one goes to its frame.
  Fl_Hold_Browser* key_list() { return keys_; }
  Fl_Button* delete_key_button() { return delete_key_; }
  Fl_Button* delete_button() { return delete_; }

  std::function<void()> on_change;

 private:
  static void field_cb(Fl_Widget* w, void* data);
  void changed();
  // Lists the bones of the loaded scene in bone_ (again only when the scene changed).
  void list_bones();

  ViewerSession& model_;
  Fl_Box* title_ = nullptr;
  Fl_Input* name_ = nullptr;
  Fl_Box* kind_ = nullptr;
  Fl_Value_Input* position_[3] = {nullptr, nullptr, nullptr};
  Fl_Value_Input* size_ = nullptr;
  Fl_Choice* bone_ = nullptr;
  Fl_Hold_Browser* keys_ = nullptr;
  Fl_Button* set_key_ = nullptr;
  Fl_Button* delete_key_ = nullptr;
  Fl_Button* delete_ = nullptr;
  std::vector<SceneBone> bones_;  // what bone_ lists after "(keyed)"
  long listed_revision_ = -1;
  std::string shown_keys_;  // what keys_ shows, to refill only on change
  // What the kind, bone and key texts were made for: selection, revisions, presence.
  long texts_for_[4] = {-2, -1, -1, -1};
};

}  // namespace glance::ui
