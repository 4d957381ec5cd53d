#include "ui/window/param_panel.h"

#include <algorithm>
#include <cmath>

#include <FL/Fl.H>
#include <FL/Fl_Box.H>

#include "core/gaze/natural/natural_params.h"
#include "core/gaze/thesis_params.h"
#include "ui/window/theme.h"

namespace glance::ui {

std::vector<ParamRow> param_rows() {
  std::vector<ParamRow> rows;
  for (const ThesisParamInfo& info : thesis_param_table()) {
    if (!info.slider) continue;
    ParamRow r;
    r.label = info.label;
    r.tooltip = info.tooltip;
    r.lo = info.slider_min;
    r.hi = info.slider_max;
    r.step = info.slider_step;
    r.field = info.member;
    r.thesis_only = info.natural_ignores;
    rows.push_back(r);
  }
  for (const NaturalParamInfo& info : natural_param_table()) {
    ParamRow r;
    r.label = info.label;
    if (info.unit[0]) r.label += std::string(" (") + info.unit + ")";
    r.tooltip = std::string("natural model: --") + info.flag;
    r.lo = info.min;
    r.hi = info.max;
    // About a thousand steps over the range, at a round decimal, so the entry shows sensible
    // digits; whole numbers for switches and the seed.
    r.step =
        info.integer ? 1.0 : std::pow(10.0, std::floor(std::log10((info.max - info.min) / 1000.0)));
    r.natural = info.member;
    rows.push_back(r);
  }
  return rows;
}

namespace {

constexpr int kPad = 12, kRowH = 46, kScrollbar = 14;

}  // namespace

ParamPanel::ParamPanel(int x, int y, int w, int h, ViewerSession& model)
    : Fl_Group(x, y, w, h), model_(model), rows_(param_rows()) {
  box(FL_FLAT_BOX);
  color(theme::panel);
  auto* title = new Fl_Box(x + kPad, y + 10, 60, 24, "Gaze");
  title->labelfont(FL_HELVETICA_BOLD);
  title->labelsize(15);
  title->labelcolor(theme::text);
  title->align(FL_ALIGN_LEFT | FL_ALIGN_INSIDE);
  model_choice_ = new Fl_Choice(x + w - kPad - 150, y + 10, 150, 24, "model");
  model_choice_->labelcolor(theme::dim_text);
  model_choice_->labelsize(12);
  model_choice_->textsize(13);
  model_choice_->color(theme::field);
  model_choice_->textcolor(theme::text);
  model_choice_->add("thesis");
  model_choice_->add("natural");
  model_choice_->tooltip("thesis: the exact per-frame model; natural: saccades, head lag, VOR");
  model_choice_->callback(model_cb, this);
  character_choice_ = new Fl_Choice(x + w - kPad - 150, y + 40, 150, 24, "applies to");
  character_choice_->labelcolor(theme::dim_text);
  character_choice_->labelsize(12);
  character_choice_->textsize(13);
  character_choice_->color(theme::field);
  character_choice_->textcolor(theme::text);
  character_choice_->tooltip("In a scene: the parameters of every character, or of one");
  character_choice_->callback(character_cb, this);

  const int top = y + 72, bottom = y + h - 44;
  scroll_ = new Fl_Scroll(x, top, w, bottom - top);
  scroll_->type(Fl_Scroll::VERTICAL);
  scroll_->box(FL_FLAT_BOX);
  scroll_->color(theme::panel);
  scroll_->scrollbar_size(kScrollbar);
  const int row_w = w - 2 * kPad - kScrollbar;
  int cy = top;
  for (size_t i = 0; i < rows_.size(); ++i, cy += kRowH) {
    const ParamRow& r = rows_[i];
    auto* label = new Fl_Box(x + kPad, cy, row_w, 18);
    label->copy_label(r.label.c_str());
    label->align(FL_ALIGN_LEFT | FL_ALIGN_INSIDE | FL_ALIGN_CLIP);
    label->labelsize(12);
    label->labelcolor(theme::text);
    auto* s = new Fl_Slider(x + kPad, cy + 20, row_w - 76, 18);
    s->type(FL_HOR_NICE_SLIDER);
    s->bounds(r.lo, r.hi);
    s->step(r.step);
    s->color(theme::field);
    s->selection_color(theme::accent);
    s->copy_tooltip(r.tooltip.c_str());
    auto* in = new Fl_Value_Input(x + kPad + row_w - 68, cy + 18, 68, 22);
    in->bounds(r.lo, r.hi);
    in->step(r.step);
    in->textsize(12);
    in->color(theme::field);
    in->textcolor(theme::text);
    in->copy_tooltip(r.tooltip.c_str());
    in->when(FL_WHEN_ENTER_KEY | FL_WHEN_RELEASE);
    s->when(FL_WHEN_CHANGED | FL_WHEN_RELEASE_ALWAYS);  // the release ends the undo step
    s->callback(slider_cb, this);
    in->callback(input_cb, this);
    labels_.push_back(label);
    sliders_.push_back(s);
    inputs_.push_back(in);
  }
  scroll_->end();

  reset_ = new Fl_Button(x + kPad, bottom + 9, 140, 26, "Reset to defaults");
  reset_->labelsize(12);
  reset_->color(theme::field);
  reset_->labelcolor(theme::text);
  reset_->callback(reset_cb, this);
  resizable(scroll_);
  end();
  sync_from_model();
}

void ParamPanel::sync_from_model() {
  // The character list follows the loaded scene.
  const std::vector<std::string> names = model_.character_names();
  if (names != shown_characters_ || character_choice_->size() == 0) {
    shown_characters_ = names;
    character_choice_->clear();
    character_choice_->add(names.empty() ? "the character" : "all characters");
    for (const std::string& n : names) {
      // Menu text: '/' would open a submenu, '&' mark a shortcut, '_' draw a divider.
      std::string label;
      for (char ch : n) {
        if (ch == '/' || ch == '&' || ch == '_' || ch == '\\') label += '\\';
        label += ch;
      }
      character_choice_->add(label.c_str());
    }
  }
  character_choice_->value(model_.selected_character() + 1);
  names.empty() ? character_choice_->deactivate() : character_choice_->activate();
  const GazeParams& p = model_.params();
  model_choice_->value(p.model == GazeModel::thesis ? 0 : 1);
  for (size_t i = 0; i < rows_.size(); ++i) {
    const double v = rows_[i].get(p);
    sliders_[i]->value(v);
    inputs_[i]->value(v);
    const bool used = rows_[i].used_by(p.model);
    for (Fl_Widget* wdg :
         {labels_[i], static_cast<Fl_Widget*>(sliders_[i]), static_cast<Fl_Widget*>(inputs_[i])})
      used ? wdg->activate() : wdg->deactivate();
  }
}

void ParamPanel::apply(int i, double value, EditMerge merge) {
  const ParamRow& r = rows_[static_cast<size_t>(i)];
  value = std::clamp(value, r.lo, r.hi);
  if (r.step >= 1.0) value = std::round(value);
  GazeParams p = model_.params();
  r.set(p, value);
  if (r.get(p) != r.get(model_.params())) model_.set_params(p, merge);
  sliders_[static_cast<size_t>(i)]->value(r.get(model_.params()));
  inputs_[static_cast<size_t>(i)]->value(r.get(model_.params()));
  if (on_change) on_change();
}

int ParamPanel::index_of(const Fl_Widget* w) const {
  for (size_t i = 0; i < rows_.size(); ++i)
    if (w == sliders_[i] || w == inputs_[i]) return static_cast<int>(i);
  return -1;
}

void ParamPanel::slider_cb(Fl_Widget* w, void* data) {
  auto* panel = static_cast<ParamPanel*>(data);
  // A drag of the slider is one undo step: every change while the button is down joins it.
  const bool held = Fl::event() == FL_PUSH || Fl::event() == FL_DRAG;
  if (int i = panel->index_of(w); i >= 0)
    panel->apply(i, static_cast<Fl_Slider*>(w)->value(),
                 held ? EditMerge::continuing : EditMerge::separate);
  if (!held) panel->model_.end_merge();
}

void ParamPanel::input_cb(Fl_Widget* w, void* data) {
  auto* panel = static_cast<ParamPanel*>(data);
  if (int i = panel->index_of(w); i >= 0) panel->apply(i, static_cast<Fl_Value_Input*>(w)->value());
}

void ParamPanel::model_cb(Fl_Widget*, void* data) {
  auto* panel = static_cast<ParamPanel*>(data);
  GazeParams p = panel->model_.params();
  p.model = panel->model_choice_->value() == 1 ? GazeModel::natural : GazeModel::thesis;
  panel->model_.set_params(p);
  panel->sync_from_model();
  if (panel->on_change) panel->on_change();
}

void ParamPanel::character_cb(Fl_Widget*, void* data) {
  auto* panel = static_cast<ParamPanel*>(data);
  panel->model_.select_character(panel->character_choice_->value() - 1);
  panel->sync_from_model();
  if (panel->on_change) panel->on_change();
}

void ParamPanel::reset_cb(Fl_Widget*, void* data) {
  auto* panel = static_cast<ParamPanel*>(data);
  panel->model_.reset_params();
  panel->sync_from_model();
  if (panel->on_change) panel->on_change();
}

}  // namespace glance::ui
