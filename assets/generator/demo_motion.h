#pragma once
// Motions of the demo character as functions of time, and their AMC text.

#include <array>
#include <string>
#include <string_view>

namespace glance::demo {

inline constexpr double kFps = 120.0;  // CMU's capture rate
inline constexpr int kBoneCount = 30;

// One frame: the root's TX TY TZ RX RY RZ and each bone's values in its dof order
// (degrees, ASF units), bones indexed as demo_bones().
struct DemoFrame {
  std::array<double, 6> root{};
  std::array<std::array<double, 3>, kBoneCount> bone{};

  // Adds `a`, `b`, `c` to the values of bone `name`; an unknown name is a programming error.
  void add(std::string_view name, double a, double b = 0.0, double c = 0.0);
};

// A motion: fills `frame` (already holding zeros) for time `t` seconds.
using MotionFunction = void (*)(double t, DemoFrame& frame);

// The stick swing of thesis Fig. 3.3: the right arm sweeps a figure eight, the torso turns
// with it, neck and head stay fixed relative to the torso.
void stick_swing(double t, DemoFrame& frame);
// The still posture of Fig. 3.4: standing, breathing, a faint postural sway.
void still_standing(double t, DemoFrame& frame);
// Standing and shifting weight from foot to foot, head drifting a little.
void idle_shift(double t, DemoFrame& frame);
// Marching on the spot: knees lift in turn, arms swing opposite.
void walk_in_place(double t, DemoFrame& frame);

// AMC text for `frame_count` frames at kFps (frame numbers from 1), headed by a comment
// naming `title` (never the CMU "#!OML:ASF" line).
std::string amc_text(std::string_view title, int frame_count, MotionFunction motion);

}  // namespace glance::demo
