#include "ui/window/timeline.h"

#include <algorithm>
#include <cmath>

#include <FL/Fl.H>
#include <FL/fl_draw.H>

#include "ui/window/theme.h"

namespace glance::ui {

Timeline::Timeline(int x, int y, int w, int h, ViewerSession& model)
    : Fl_Group(x, y, w, h), model_(model) {
  box(FL_FLAT_BOX);
  color(theme::panel);
  const int by = y + (h - 26) / 2, bw = 34;
  int cx = x + 8;
  first_ = theme::button(cx, by, bw, 26, "@|<", "First frame (Home)");
  back_ = theme::button(cx += bw + 2, by, bw, 26, "@<|", "Step back (Left)");
  play_ = theme::button(cx += bw + 2, by, 44, 26, "@>", "Play / pause (Space)");
  forward_ = theme::button(cx += 46, by, bw, 26, "@|>", "Step forward (Right)");
  last_ = theme::button(cx += bw + 2, by, bw, 26, "@>|", "Last frame (End)");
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
  const long key[3] = {model_.editor().selected(), model_.document().revision(),
                       model_.document().objects_revision()};
  if (!std::equal(key, key + 3, ticks_for_)) {
    std::copy(key, key + 3, ticks_for_);
    std::vector<int> ticks = model_.editor().key_frames();
    if (ticks != ticks_) {
      ticks_ = std::move(ticks);
      damage(FL_DAMAGE_ALL);
    }
  }
}

int Timeline::tick_x(int frame) const {
  // Where Fl_Slider draws its knob's centre for this value (Fl_Slider::draw, a nice slider).
  const Fl_Slider* s = slider_;
  const int W = s->w() - Fl::box_dw(s->box()), H = s->h() - Fl::box_dh(s->box());
  const double lo = s->minimum(), hi = s->maximum();
  const double v = hi > lo ? std::clamp((frame - lo) / (hi - lo), 0.0, 1.0) : 0.5;
  int S = static_cast<int>(s->slider_size() * W + 0.5);
  const int T = H / 2 + 1 + 4;
  if (S < T) S = T;
  return s->x() + Fl::box_dx(s->box()) + static_cast<int>(v * (W - S) + 0.5) + S / 2;
}

void Timeline::draw() {
  Fl_Group::draw();
  if (ticks_.empty()) return;
  fl_color(theme::accent);
  const int top = slider_->y() - 9;
  for (int f : ticks_) {
    const int x = tick_x(f);
    fl_polygon(x - 3, top, x + 3, top, x, top + 6);
  }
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
