#include "ui/window/timeline.h"

#include <algorithm>
#include <cmath>

#include "ui/window/theme.h"

namespace glance::ui {

namespace {

Fl_Button* bar_button(int x, int y, int w, int h, const char* label, const char* tip) {
  auto* b = new Fl_Button(x, y, w, h, label);
  b->labelsize(13);
  b->color(theme::field);
  b->labelcolor(theme::text);
  b->tooltip(tip);
  return b;
}

}  // namespace

Timeline::Timeline(int x, int y, int w, int h, ViewerSession& model)
    : Fl_Group(x, y, w, h), model_(model) {
  box(FL_FLAT_BOX);
  color(theme::panel);
  const int by = y + (h - 26) / 2, bw = 34;
  int cx = x + 8;
  first_ = bar_button(cx, by, bw, 26, "@|<", "First frame (Home)");
  back_ = bar_button(cx += bw + 2, by, bw, 26, "@<|", "Step back (Left)");
  play_ = bar_button(cx += bw + 2, by, 44, 26, "@>", "Play / pause (Space)");
  forward_ = bar_button(cx += 46, by, bw, 26, "@|>", "Step forward (Right)");
  last_ = bar_button(cx += bw + 2, by, bw, 26, "@>|", "Last frame (End)");
  cx += bw + 12;
  const int right = 190;
  slider_ = new Fl_Slider(cx, by + 3, x + w - right - cx, 20);
  slider_->type(FL_HOR_NICE_SLIDER);
  slider_->step(1.0);
  slider_->color(theme::field);
  slider_->selection_color(theme::accent);
  slider_->tooltip("Frame");
  loop_ = new Fl_Check_Button(x + w - right + 10, by, 64, 26, "Loop");
  loop_->labelcolor(theme::text);
  loop_->labelsize(13);
  loop_->selection_color(theme::accent);
  speed_ = new Fl_Choice(x + w - 100, by, 90, 26);
  speed_->tooltip("Playback speed");
  speed_->color(theme::field);
  speed_->textcolor(theme::text);
  speed_->textsize(13);
  for (double s : kSpeeds) {
    char label[16];
    std::snprintf(label, sizeof label, "%gx", s);
    speed_->add(label);
  }
  for (Fl_Widget* wdg : {static_cast<Fl_Widget*>(first_), static_cast<Fl_Widget*>(back_),
                         static_cast<Fl_Widget*>(play_), static_cast<Fl_Widget*>(forward_),
                         static_cast<Fl_Widget*>(last_), static_cast<Fl_Widget*>(slider_),
                         static_cast<Fl_Widget*>(loop_), static_cast<Fl_Widget*>(speed_)})
    wdg->callback(button_cb, this);
  resizable(slider_);
  end();
  sync_from_model();
}

void Timeline::sync_from_model() {
  const int n = model_.playback().frame_count();
  slider_->bounds(0, std::max(n - 1, 0));
  slider_->value(model_.playback().frame());
  play_->label(model_.playback().playing() ? "@||" : "@>");
  loop_->value(model_.playback().loop() ? 1 : 0);
  int best = 0;
  for (int i = 0; i < static_cast<int>(std::size(kSpeeds)); ++i)
    if (std::abs(kSpeeds[i] - model_.playback().speed()) <
        std::abs(kSpeeds[best] - model_.playback().speed()))
      best = i;
  speed_->value(best);
}

void Timeline::button_cb(Fl_Widget* w, void* data) {
  auto* t = static_cast<Timeline*>(data);
  ViewerSession& m = t->model_;
  if (w == t->first_) m.playback().first();
  if (w == t->back_) m.playback().step(-1);
  if (w == t->play_) m.playback().toggle_playing();
  if (w == t->forward_) m.playback().step(1);
  if (w == t->last_) m.playback().last();
  if (w == t->slider_) m.playback().set_frame(static_cast<int>(std::lround(t->slider_->value())));
  if (w == t->loop_) m.playback().set_loop(t->loop_->value() != 0);
  if (w == t->speed_ && t->speed_->value() >= 0)
    m.playback().set_speed(kSpeeds[t->speed_->value()]);
  t->changed();
}

void Timeline::changed() {
  sync_from_model();
  if (on_change) on_change();
}

}  // namespace glance::ui
