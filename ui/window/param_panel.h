#pragma once
// The gaze parameter panel: one slider with a numeric entry per parameter, and Reset. Each
// change goes to the ViewerModel at once; `on_change` then lets the window redraw.

#include <functional>

#include <FL/Fl_Button.H>
#include <FL/Fl_Group.H>
#include <FL/Fl_Slider.H>
#include <FL/Fl_Value_Input.H>

#include "core/gaze/gaze_params.h"
#include "ui/window/viewer_model.h"

namespace glance::ui {

// One tunable parameter: its label, range and where it lives in GazeParams.
struct ParamSpec {
  const char* label;
  const char* tooltip;
  double lo, hi, step;
  double GazeParams::*field;
};

// The thesis model's parameters, in panel order.
inline constexpr int kParamCount = 7;
extern const ParamSpec kParamSpecs[kParamCount];

class ParamPanel : public Fl_Group {
 public:
  ParamPanel(int x, int y, int w, int h, ViewerModel& model);

  // Shows the model's current values (after a reset or a load).
  void sync_from_model();
  // The widgets of parameter `i` (kParamSpecs order), for tests and keyboard users.
  Fl_Slider* slider(int i) { return sliders_[i]; }
  Fl_Value_Input* input(int i) { return inputs_[i]; }
  Fl_Button* reset_button() { return reset_; }

  std::function<void()> on_change;

 private:
  static void slider_cb(Fl_Widget* w, void* data);
  static void input_cb(Fl_Widget* w, void* data);
  static void reset_cb(Fl_Widget* w, void* data);
  void apply(int i, double value);

  ViewerModel& model_;
  Fl_Slider* sliders_[kParamCount]{};
  Fl_Value_Input* inputs_[kParamCount]{};
  Fl_Button* reset_ = nullptr;
};

}  // namespace glance::ui
