#pragma once
// The timeline bar: first, step back, play/pause, step forward, last, the frame slider (with
// a tick above it at every key of the selected object), loop and speed. It changes the
// ViewerSession; `on_change` lets the window redraw.

#include <functional>
#include <vector>

#include <FL/Fl_Button.H>
#include <FL/Fl_Check_Button.H>
#include <FL/Fl_Choice.H>
#include <FL/Fl_Group.H>
#include <FL/Fl_Slider.H>

#include "ui/app/viewer_session.h"

namespace glance::ui {

class Timeline : public Fl_Group {
 public:
  Timeline(int x, int y, int w, int h, ViewerSession& model);

  // Shows the model's frame, clip length, playing state, loop, speed and key ticks.
  void sync_from_model();
  void draw() override;
  // The frames the key ticks mark, and the x pixel of frame f's tick.
  const std::vector<int>& key_ticks() const { return ticks_; }
  int tick_x(int frame) const;

  Fl_Slider* frame_slider() { return slider_; }
  Fl_Button* play_button() { return play_; }
  Fl_Check_Button* loop_button() { return loop_; }
  Fl_Choice* speed_choice() { return speed_; }

  // Called after any change this bar made to the model.
  std::function<void()> on_change;

 private:
  static void button_cb(Fl_Widget* w, void* data);
  void changed();

  ViewerSession& model_;
  Fl_Button* first_ = nullptr;
  Fl_Button* back_ = nullptr;
  Fl_Button* play_ = nullptr;
  Fl_Button* forward_ = nullptr;
  Fl_Button* last_ = nullptr;
  Fl_Slider* slider_ = nullptr;
  Fl_Check_Button* loop_ = nullptr;
  Fl_Choice* speed_ = nullptr;
  std::vector<int> ticks_;
  // What ticks_ was computed for: selected object, document and object revisions.
  long ticks_for_[3] = {-2, -1, -1};
};

// Playback speeds the speed menu offers, as multiples of the clip's frame rate.
inline constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0, 4.0};

}  // namespace glance::ui
