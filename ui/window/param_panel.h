#pragma once
// The gaze parameter panel: the model (thesis or natural), then one slider with a numeric
// entry per parameter, in a scrolling list, and Reset. Rows the chosen model ignores are
// greyed out. Each change goes to the ViewerSession at once; `on_change` then lets the window
// redraw.

#include <functional>
#include <string>
#include <vector>

#include <FL/Fl_Button.H>
#include <FL/Fl_Choice.H>
#include <FL/Fl_Group.H>
#include <FL/Fl_Scroll.H>
#include <FL/Fl_Slider.H>
#include <FL/Fl_Value_Input.H>

#include "core/gaze/gaze_params.h"
#include "ui/app/viewer_session.h"

namespace glance::ui {

// One row of the panel: a field of GazeParams or of its NaturalParams.
struct ParamRow {
  std::string label;
  std::string tooltip;
  double lo = 0.0, hi = 1.0, step = 0.01;
  double GazeParams::*field = nullptr;       // set for GazeParams fields
  double NaturalParams::*natural = nullptr;  // set for NaturalParams fields
  bool thesis_only = false;                  // the natural model ignores it (k, eye limit)

  double get(const GazeParams& p) const { return field ? p.*field : p.natural.*natural; }
  void set(GazeParams& p, double v) const { (field ? p.*field : p.natural.*natural) = v; }
  // Whether `model` reads this row.
  bool used_by(GazeModel model) const {
    return model == GazeModel::thesis ? field != nullptr : !thesis_only;
  }
};

// Every row: the slider rows of thesis_param_table(), then natural_param_table(), each in its
// order.
std::vector<ParamRow> param_rows();

class ParamPanel : public Fl_Group {
 public:
  ParamPanel(int x, int y, int w, int h, ViewerSession& model);

  // Shows the model's current values and model choice (after a reset or a load).
  void sync_from_model();
  int row_count() const { return static_cast<int>(rows_.size()); }
  const ParamRow& row(int i) const { return rows_[static_cast<size_t>(i)]; }
  // The widgets of row `i` (param_rows() order), for tests and keyboard users.
  Fl_Slider* slider(int i) { return sliders_[static_cast<size_t>(i)]; }
  Fl_Value_Input* input(int i) { return inputs_[static_cast<size_t>(i)]; }
  Fl_Choice* model_choice() { return model_choice_; }
  // "All characters" then each character of a .scene; inactive for a single character.
  Fl_Choice* character_choice() { return character_choice_; }
  Fl_Button* reset_button() { return reset_; }

  std::function<void()> on_change;

 private:
  static void slider_cb(Fl_Widget* w, void* data);
  static void input_cb(Fl_Widget* w, void* data);
  static void model_cb(Fl_Widget* w, void* data);
  static void character_cb(Fl_Widget* w, void* data);
  static void reset_cb(Fl_Widget* w, void* data);
  void apply(int i, double value, EditMerge merge = EditMerge::separate);
  // The row whose slider or entry `w` is; -1 for none.
  int index_of(const Fl_Widget* w) const;

  ViewerSession& model_;
  std::vector<ParamRow> rows_;
  std::vector<Fl_Slider*> sliders_;
  std::vector<Fl_Value_Input*> inputs_;
  std::vector<Fl_Widget*> labels_;
  Fl_Choice* model_choice_ = nullptr;
  Fl_Choice* character_choice_ = nullptr;
  std::vector<std::string> shown_characters_;  // what character_choice_ lists
  Fl_Scroll* scroll_ = nullptr;
  Fl_Button* reset_ = nullptr;
};

}  // namespace glance::ui
