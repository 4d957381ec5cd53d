#include "ui/window/param_panel.h"

#include <algorithm>

#include <FL/Fl_Box.H>

#include "ui/window/theme.h"

namespace glance::ui {

const ParamSpec kParamSpecs[kParamCount] = {
    {"k  head share", "Fraction of the gaze shift the head takes (eq. 3.2)", 0.0, 1.0, 0.01,
     &GazeParams::k},
    {"k1  size weight", "Weight of the object size term m (eq. 2.1)", 0.0, 5.0, 0.05,
     &GazeParams::k1},
    {"k2  nearness weight", "Weight of the nearness term d (eq. 2.1)", 0.0, 5.0, 0.05,
     &GazeParams::k2},
    {"k3  speed weight", "Weight of the speed term v (eq. 2.1)", 0.0, 5.0, 0.05, &GazeParams::k3},
    {"Field of view, horizontal (\xc2\xb1\xc2\xb0)",
     "Half-angle left and right of the head's forward axis", 0.0, 180.0, 1.0, &GazeParams::fov_h},
    {"Field of view, vertical (\xc2\xb1\xc2\xb0)",
     "Half-angle up and down from the head's forward axis", 0.0, 90.0, 1.0, &GazeParams::fov_v},
    {"Eye limit (\xc2\xb0)", "Largest eye yaw and pitch relative to the head", 0.0, 90.0, 1.0,
     &GazeParams::eye_limit},
};

ParamPanel::ParamPanel(int x, int y, int w, int h, ViewerModel& model)
    : Fl_Group(x, y, w, h), model_(model) {
  box(FL_FLAT_BOX);
  color(theme::panel);
  const int pad = 12, row = 50;
  auto* title = new Fl_Box(x + pad, y + 8, w - 2 * pad, 24, "Gaze \xe2\x80\x94 thesis model");
  title->labelfont(FL_HELVETICA_BOLD);
  title->labelsize(15);
  title->labelcolor(theme::text);
  title->align(FL_ALIGN_LEFT | FL_ALIGN_INSIDE);
  int cy = y + 44;
  for (int i = 0; i < kParamCount; ++i, cy += row) {
    const ParamSpec& spec = kParamSpecs[i];
    auto* label = new Fl_Box(x + pad, cy, w - 2 * pad, 18, spec.label);
    label->align(FL_ALIGN_LEFT | FL_ALIGN_INSIDE);
    label->labelsize(12);
    label->labelcolor(theme::text);
    auto* s = new Fl_Slider(x + pad, cy + 21, w - 2 * pad - 76, 20);
    s->type(FL_HOR_NICE_SLIDER);
    s->bounds(spec.lo, spec.hi);
    s->step(spec.step);
    s->color(theme::field);
    s->selection_color(theme::accent);
    s->tooltip(spec.tooltip);
    auto* in = new Fl_Value_Input(x + w - pad - 68, cy + 20, 68, 22);
    in->bounds(spec.lo, spec.hi);
    in->step(spec.step);
    in->textsize(12);
    in->color(theme::field);
    in->textcolor(theme::text);
    in->tooltip(spec.tooltip);
    in->when(FL_WHEN_ENTER_KEY | FL_WHEN_RELEASE);
    // The widget's argument is its parameter index; its parent is this panel.
    s->callback(slider_cb);
    in->callback(input_cb);
    s->argument(i);
    in->argument(i);
    sliders_[i] = s;
    inputs_[i] = in;
  }
  reset_ = new Fl_Button(x + pad, cy + 6, 140, 26, "Reset to defaults");
  reset_->labelsize(12);
  reset_->color(theme::field);
  reset_->labelcolor(theme::text);
  reset_->callback(reset_cb, this);
  auto* filler = new Fl_Box(x, cy + 40, w, std::max(1, y + h - cy - 40));
  resizable(filler);
  end();
  sync_from_model();
}

void ParamPanel::sync_from_model() {
  const GazeParams& p = model_.params();
  for (int i = 0; i < kParamCount; ++i) {
    sliders_[i]->value(p.*kParamSpecs[i].field);
    inputs_[i]->value(p.*kParamSpecs[i].field);
  }
}

void ParamPanel::apply(int i, double value) {
  const ParamSpec& spec = kParamSpecs[i];
  value = std::clamp(value, spec.lo, spec.hi);
  GazeParams p = model_.params();
  p.*spec.field = value;
  model_.set_params(p);
  sliders_[i]->value(value);
  inputs_[i]->value(value);
  if (on_change) on_change();
}

void ParamPanel::slider_cb(Fl_Widget* w, void*) {
  static_cast<ParamPanel*>(w->parent())
      ->apply(static_cast<int>(w->argument()), static_cast<Fl_Slider*>(w)->value());
}

void ParamPanel::input_cb(Fl_Widget* w, void*) {
  static_cast<ParamPanel*>(w->parent())
      ->apply(static_cast<int>(w->argument()), static_cast<Fl_Value_Input*>(w)->value());
}

void ParamPanel::reset_cb(Fl_Widget*, void* data) {
  auto* panel = static_cast<ParamPanel*>(data);
  panel->model_.reset_params();
  panel->sync_from_model();
  if (panel->on_change) panel->on_change();
}

}  // namespace glance::ui
