#pragma once
// The viewer's clock: the current frame, play/pause, loop and speed, paced in real time at the
// clip's frame rate. No FLTK; the window's timer calls advance().

namespace glance::ui {

class Playback {
 public:
  // The clip it plays: its frame count and frame rate (after every load or fps change). The
  // current frame is clamped into the new clip.
  void set_clip(int frame_count, double fps);
  int frame_count() const { return frame_count_; }
  double fps() const { return fps_; }

  int frame() const { return frame_; }
  void set_frame(int frame);  // clamped to the clip
  void step(int delta);       // wraps when looping, else stops at the ends
  void first() { set_frame(0); }
  void last() { set_frame(frame_count_ - 1); }
  bool playing() const { return playing_; }
  void set_playing(bool on);
  void toggle_playing() { set_playing(!playing_); }
  bool loop() const { return loop_; }
  void set_loop(bool on) { loop_ = on; }
  double speed() const { return speed_; }
  void set_speed(double s);  // clamped to [0.01, 100]
  // Advances by `seconds` of real time at fps x speed; true when the frame changed. At the
  // end it wraps (loop) or stops playing.
  bool advance(double seconds);
  // Measured redraws per second while playing (set by the window's timer).
  double playback_fps() const { return playback_fps_; }
  void set_playback_fps(double f) { playback_fps_ = f; }

 private:
  int frame_count_ = 0;
  double fps_ = 120.0;
  int frame_ = 0;
  bool playing_ = false;
  bool loop_ = true;
  double speed_ = 1.0;
  double clock_ = 0.0;  // fractional frames accumulated by advance()
  double playback_fps_ = 0.0;
};

}  // namespace glance::ui
