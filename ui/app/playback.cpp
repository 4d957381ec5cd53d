#include "ui/app/playback.h"

#include <algorithm>
#include <cmath>

namespace glance::ui {

void Playback::set_clip(int frame_count, double fps) {
  frame_count_ = std::max(frame_count, 0);
  fps_ = fps;
  frame_ = std::clamp(frame_, 0, std::max(frame_count_ - 1, 0));
  clock_ = 0.0;
  playing_ = playing_ && frame_count_ > 1;
}

void Playback::set_frame(int frame) {
  frame_ = frame_count_ > 0 ? std::clamp(frame, 0, frame_count_ - 1) : 0;
}

void Playback::step(int delta) {
  const int n = frame_count_;
  if (n == 0) return;
  int f = frame_ + delta;
  f = loop_ ? ((f % n) + n) % n : std::clamp(f, 0, n - 1);
  set_frame(f);
}

void Playback::set_playing(bool on) {
  playing_ = on && frame_count_ > 1;
  clock_ = 0.0;
  // Playing from the last frame of a clip that does not loop starts it over.
  if (playing_ && !loop_ && frame_ == frame_count_ - 1) set_frame(0);
}

void Playback::set_speed(double s) { speed_ = std::clamp(s, 0.01, 100.0); }

bool Playback::advance(double seconds) {
  if (!playing_) return false;
  clock_ += seconds * fps_ * speed_;
  // The epsilon keeps summed tick lengths (0.01 s x 50) from landing just short of a frame.
  const int whole = static_cast<int>(std::floor(clock_ + 1e-9));
  if (whole <= 0) return false;
  clock_ -= whole;
  const int n = frame_count_;
  const int target = frame_ + whole;
  if (target >= n && !loop_) {
    set_frame(n - 1);
    playing_ = false;
    return true;
  }
  set_frame(target % n);
  return true;
}

}  // namespace glance::ui
