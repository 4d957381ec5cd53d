#include "ui/window/object_panel.h"

#include <algorithm>
#include <cstdio>

#include <FL/Fl.H>

#include "ui/window/theme.h"

namespace glance::ui {

namespace {

constexpr int kPad = 10;

template <class W>
W* styled(W* w) {
  w->labelsize(12);
  w->labelcolor(theme::dim_text);
  w->textsize(12);
  w->color(theme::field);
  w->textcolor(theme::text);
  return w;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Sets an entry unless the user is typing in it.
void show_value(Fl_Value_Input* in, double v) {
  if (Fl::focus() != in && Fl::focus() != &in->input) in->value(v);
}

}  // namespace

ObjectPanel::ObjectPanel(int x, int y, int w, int h, ViewerSession& model)
    : Fl_Group(x, y, w, h), model_(model) {
  box(FL_FLAT_BOX);
  color(theme::panel);
  title_ = new Fl_Box(x + kPad, y + 6, 60, 24, "Object");
  title_->labelfont(FL_HELVETICA_BOLD);
  title_->labelsize(15);
  title_->labelcolor(theme::text);
  title_->align(FL_ALIGN_LEFT | FL_ALIGN_INSIDE);
  name_ = styled(new Fl_Input(x + 80, y + 6, w - 80 - kPad, 24));
  name_->tooltip("The object's name (Enter renames it)");
  name_->when(FL_WHEN_ENTER_KEY | FL_WHEN_RELEASE);
  kind_ = new Fl_Box(x + kPad, y + 32, w - 2 * kPad, 20);
  kind_->labelsize(12);
  kind_->labelcolor(theme::dim_text);
  kind_->align(FL_ALIGN_LEFT | FL_ALIGN_INSIDE | FL_ALIGN_CLIP);
  const char* axes[3] = {"x", "y", "z"};
  const int fw = (w - 2 * kPad - 3 * 14) / 3;
  for (int a = 0; a < 3; ++a) {
    position_[a] =
        styled(new Fl_Value_Input(x + kPad + 14 + a * (fw + 14), y + 56, fw, 22, axes[a]));
    position_[a]->tooltip("Position on this frame, world units (sets a key here)");
    position_[a]->when(FL_WHEN_ENTER_KEY | FL_WHEN_RELEASE);
    position_[a]->step(0.01);
  }
  size_ = styled(new Fl_Value_Input(x + kPad + 30, y + 84, 60, 22, "size"));
  size_->tooltip("Radius on this frame (sets a key here)");
  size_->when(FL_WHEN_ENTER_KEY | FL_WHEN_RELEASE);
  size_->step(0.01);
  size_->bounds(0.0, 1e9);
  bone_ = styled(new Fl_Choice(x + 140, y + 84, w - 140 - kPad, 22, "on"));
  bone_->tooltip(
      "The bone that carries the object (Edit > Attach to Bone also lets you click one)");
  keys_ = new Fl_Hold_Browser(x + kPad, y + 112, w - 2 * kPad, h - 112 - 34);
  keys_->textsize(12);
  keys_->textcolor(theme::text);
  keys_->color(theme::field);
  keys_->selection_color(theme::accent);
  keys_->tooltip("The object's keys; pick one to go to its frame");
  const int bw = (w - 2 * kPad - 8) / 3;
  set_key_ = theme::button(x + kPad, y + h - 28, bw, 24, "Set Key",
                           "Key the object on this frame (K)", 12);
  delete_key_ = theme::button(x + kPad + bw + 4, y + h - 28, bw, 24, "Delete Key",
                              "Remove the key on this frame (Shift+Delete)", 12);
  delete_ = theme::button(x + kPad + 2 * (bw + 4), y + h - 28, bw, 24, "Delete",
                          "Delete the object (Delete)", 12);
  for (Fl_Widget* wdg :
       {static_cast<Fl_Widget*>(name_), static_cast<Fl_Widget*>(position_[0]),
        static_cast<Fl_Widget*>(position_[1]), static_cast<Fl_Widget*>(position_[2]),
        static_cast<Fl_Widget*>(size_), static_cast<Fl_Widget*>(bone_),
        static_cast<Fl_Widget*>(keys_), static_cast<Fl_Widget*>(set_key_),
        static_cast<Fl_Widget*>(delete_key_), static_cast<Fl_Widget*>(delete_)})
    wdg->callback(field_cb, this);
  end();
  sync_from_model();
}

void ObjectPanel::list_bones() {
  if (listed_revision_ == model_.document().revision()) return;
  listed_revision_ = model_.document().revision();
  const Scene& scene = model_.scene();
  bone_->clear();
  bones_.clear();
  bone_->add("(keyed)");
  for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c)
    for (int b = 0; b < scene.characters[c].skeleton.bone_count(); ++b) {
      // A menu label treats '/', '&' and '_' specially; escaped, each item is one flat row.
      std::string label;
      for (char ch : attachment_bone_name(scene, c, b)) {
        if (ch == '/' || ch == '&' || ch == '_' || ch == '\\') label += '\\';
        label += ch;
      }
      bone_->add(label.c_str());
      bones_.push_back({c, b});
    }
}

void ObjectPanel::sync_from_model() {
  list_bones();
  ObjectEditor& ed = model_.editor();
  const EnvironmentObject* object = ed.selected_object();
  Fl_Widget* fields[] = {name_, position_[0], position_[1], position_[2], size_,
                         bone_, keys_,        set_key_,     delete_key_,  delete_};
  if (!object) {
    for (Fl_Widget* f : fields) f->deactivate();
    if (Fl::focus() != name_) name_->value("");
    kind_->label("none selected: click one, or A to add one");
    keys_->clear();
    shown_keys_.clear();
    texts_for_[0] = -2;
    return;
  }
  for (Fl_Widget* f : fields) f->activate();
  if (Fl::focus() != name_ && object->name != name_->value()) name_->value(object->name.c_str());
  const ObjectPlace place = ed.selected_place();
  for (int a = 0; a < 3; ++a) show_value(position_[a], place.position[a]);
  show_value(size_, place.radius);
  if (object->attached()) {
    set_key_->deactivate();
    delete_key_->deactivate();
  }
  // The texts below change only with an edit, another selection or the object's presence:
  // playback, which refreshes the panel every frame, rebuilds none of them.
  const long key[4] = {ed.selected(), model_.document().revision(),
                       model_.document().objects_revision(), place.present ? 1 : 0};
  if (std::equal(key, key + 4, texts_for_)) return;
  std::copy(key, key + 4, texts_for_);
  std::string kind;
  if (object->attached()) {
    const EnvironmentAttachment& at = *object->attachment;
    kind = "on " + at.bone;
    if (at.ranged) kind += ", frames " + std::to_string(at.first) + "-" + std::to_string(at.last);
  } else if (object->keys.size() == 1) {
    kind = "static (one key, every frame)";
  } else {
    kind = "keyed: " + std::to_string(object->keys.size()) + " keys, frames " +
           std::to_string(object->keys.front().frame) + "-" +
           std::to_string(object->keys.back().frame);
  }
  if (!place.present) kind += "; not on this frame";
  kind_->copy_label(kind.c_str());
  // The bone choice: "(keyed)" or the carrying bone.
  int choice = 0;
  if (object->attached())
    if (auto b = resolve_attachment_bone(model_.scene(), object->attachment->bone))
      for (std::size_t i = 0; i < bones_.size(); ++i)
        if (bones_[i].character == b->character && bones_[i].bone == b->bone)
          choice = static_cast<int>(i) + 1;
  if (bone_->value() != choice) bone_->value(choice);
  // The keys, refilled only when they changed.
  std::string listing;
  std::vector<std::string> lines;
  if (object->attached()) {
    lines.push_back("carried by a bone: no keys");
  } else {
    for (const EnvironmentKey& k : object->keys)
      lines.push_back("frame " + std::to_string(k.frame) + "   " + number(k.position.x) + "  " +
                      number(k.position.y) + "  " + number(k.position.z) + "   r " +
                      number(k.radius));
  }
  for (const std::string& l : lines) listing += l + '\n';
  if (listing != shown_keys_) {
    shown_keys_ = listing;
    keys_->clear();
    for (const std::string& l : lines) keys_->add(l.c_str());
  }
}

void ObjectPanel::field_cb(Fl_Widget* w, void* data) {
  auto* panel = static_cast<ObjectPanel*>(data);
  ObjectEditor& ed = panel->model_.editor();
  if (!ed.selected_object()) return;
  if (w == panel->name_) {
    ed.rename_selected(panel->name_->value());
  } else if (w == panel->position_[0] || w == panel->position_[1] || w == panel->position_[2]) {
    const glm::dvec3 p(panel->position_[0]->value(), panel->position_[1]->value(),
                       panel->position_[2]->value());
    if (p != ed.selected_place().position) ed.move_selected(p);
  } else if (w == panel->size_) {
    if (panel->size_->value() != ed.selected_place().radius)
      ed.set_selected_size(panel->size_->value());
  } else if (w == panel->bone_) {
    const int i = panel->bone_->value();
    if (i <= 0)
      ed.detach_selected();
    else if (i - 1 < static_cast<int>(panel->bones_.size()))
      ed.attach_selected(panel->bones_[static_cast<std::size_t>(i - 1)]);
  } else if (w == panel->keys_) {
    const int line = panel->keys_->value();  // 1-based, 0 for none
    const EnvironmentObject& object = *ed.selected_object();
    if (line >= 1 && !object.attached() && line <= static_cast<int>(object.keys.size())) {
      const int number = object.keys[static_cast<std::size_t>(line - 1)].frame;
      const std::vector<int> numbers = panel->model_.scene().frame_numbers();
      for (std::size_t f = 0; f < numbers.size(); ++f)
        if (numbers[f] == number) panel->model_.playback().set_frame(static_cast<int>(f));
    }
  } else if (w == panel->set_key_) {
    ed.set_key();
  } else if (w == panel->delete_key_) {
    ed.delete_key();
  } else if (w == panel->delete_) {
    ed.delete_selected();
  }
  panel->changed();
}

void ObjectPanel::changed() {
  sync_from_model();
  if (on_change) on_change();
}

}  // namespace glance::ui
