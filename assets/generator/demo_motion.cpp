#include "assets/generator/demo_motion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "assets/generator/demo_skeleton.h"
#include "assets/generator/number_text.h"

namespace glance::demo {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double wave(double t, double period_s, double phase = 0.0) {
  return std::sin(kTwoPi * t / period_s + phase);
}

// 0 before `t0`, 1 after `t1`, a smooth (C1) ramp between.
double ramp(double t, double t0, double t1) {
  const double x = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// The relaxed standing posture every motion starts from.
void stand(DemoFrame& f) {
  f.root[1] = demo_standing_height();
  f.add("lhumerus", -4.0, 0.0, 6.0);
  f.add("rhumerus", -4.0, 0.0, -6.0);
  f.add("lradius", -12.0);
  f.add("rradius", -12.0);
  f.add("lfingers", -15.0);
  f.add("rfingers", -15.0);
}

// Breathing at 15 breaths a minute: the chest lifts and the shoulders rise a little. With
// `level_head` the lower neck takes the chest's tilt back so the head stays level; without,
// the head rides on the chest.
void breathe(double t, DemoFrame& f, bool level_head) {
  const double b = wave(t, 4.0);
  f.root[1] += 0.03 * b;
  f.add("lowerback", 0.6 * b);
  f.add("upperback", -0.5 * b);
  f.add("thorax", -0.7 * b);
  if (level_head) f.add("lowerneck", 0.6 * b);
  f.add("lclavicle", 0.0, 0.8 * b);
  f.add("rclavicle", 0.0, -0.8 * b);
}

}  // namespace

void DemoFrame::add(std::string_view name, double a, double b, double c) {
  const int index = demo_bone_index(name);
  // A misspelt bone in a motion above; stop even in release builds rather than write past
  // the array.
  if (index < 0) {
    std::fprintf(stderr, "glance-make-demo: no bone '%.*s'\n", static_cast<int>(name.size()),
                 name.data());
    std::abort();
  }
  bone[index][0] += a;
  bone[index][1] += b;
  bone[index][2] += c;
}

void stick_swing(double t, DemoFrame& f) {
  stand(f);
  breathe(t, f, false);
  // One figure eight every 2.5 s: a side-to-side sweep with an up-down at twice the rate.
  // The swing grows in over the first 0.75 s from the held pose.
  const double e = ramp(t, 0.0, 0.75);
  const double side = e * wave(t, 2.5);
  const double updown = e * wave(t, 1.25);
  f.add("rhumerus", 4.0 - 70.0 + 22.0 * updown, 36.0 * side, -4.0);
  f.add("rradius", -6.0 + 6.0 * e * wave(t, 1.25, 0.5));
  f.add("rhand", -8.0 * e * wave(t, 1.25, 0.3), 10.0 * e * wave(t, 2.5, 0.4));
  f.add("rfingers", -65.0);  // closed around the stick
  f.add("rthumb", 20.0, -10.0);
  f.add("rclavicle", 4.0 * side, -3.0 - 3.0 * updown);
  // The torso turns with the arm; the head rides on it without moving of its own.
  f.add("lowerback", 1.0, 4.0 * side);
  f.add("upperback", 1.0, 5.0 * side);
  f.add("thorax", 1.5 + 1.5 * updown, 6.0 * side);
  f.add("lhumerus", -5.0 * side);
  f.root[0] += 0.3 * side;
  f.root[4] += 3.0 * side;
  f.add("lfemur", 0.0, -3.0 * side);
  f.add("rfemur", 0.0, -3.0 * side);
}

void still_standing(double t, DemoFrame& f) {
  stand(f);
  breathe(t, f, true);
  const double sway = wave(t, 11.0, 0.7);
  f.root[0] += 0.12 * sway;
  f.root[2] += 0.10 * wave(t, 14.0);
  f.root[3] += 0.25 * wave(t, 14.0, 1.0);
  f.root[5] += 0.3 * sway;
}

void idle_shift(double t, DemoFrame& f) {
  stand(f);
  breathe(t, f, true);
  // The weight moves to the left foot and back every 6 s; the legs lean against the pelvis
  // so the feet stay where they are, the spine leans back so the shoulders stay level.
  const double w = wave(t, 6.0);
  const double left = w > 0.0 ? w * w : 0.0;
  const double right = w < 0.0 ? w * w : 0.0;
  f.root[0] += 0.9 * w;
  f.root[1] += 0.1 * std::abs(w);
  f.root[5] += 1.2 * w;
  f.add("lfemur", -3.0 * right, 0.0, -4.5 * w);
  f.add("rfemur", -3.0 * left, 0.0, -4.5 * w);
  f.add("ltibia", 6.0 * right);
  f.add("rtibia", 6.0 * left);
  f.add("lowerback", 0.0, 0.0, -1.8 * w);
  f.add("upperback", 0.0, 0.0, 0.4 * w);
  f.add("lhumerus", 2.0 * w, 0.0, 1.5 * w);
  f.add("rhumerus", -2.0 * w, 0.0, 1.5 * w);
  f.add("upperneck", 2.0 * wave(t, 5.0));
  f.add("head", 0.0, 4.0 * wave(t, 7.5, 0.3));
}

void walk_in_place(double t, DemoFrame& f) {
  stand(f);
  breathe(t, f, true);
  // A 1.1 s stride: the left knee rises while s > 0, the right one while s < 0.
  const double s = wave(t, 1.1);
  const double left = s > 0.0 ? s * s : 0.0;
  const double right = s < 0.0 ? s * s : 0.0;
  f.add("lfemur", -3.0 - 38.0 * left);
  f.add("rfemur", -3.0 - 38.0 * right);
  f.add("ltibia", 6.0 + 65.0 * left);
  f.add("rtibia", 6.0 + 65.0 * right);
  // The foot takes back the shin's tilt early in the lift so the toes clear the ground,
  // and hangs 30 degrees toes-down at the top.
  f.add("lfoot", -3.0 - 27.0 * left + 30.0 * left * left);
  f.add("rfoot", -3.0 - 27.0 * right + 30.0 * right * right);
  f.root[0] -= 0.35 * s;
  f.root[1] -= 0.02 * std::cos(2.0 * kTwoPi * t / 1.1);
  f.root[4] -= 3.0 * s;
  f.root[5] += 1.5 * s;
  // Arms swing against the legs and the shoulders turn with the arms.
  f.add("lhumerus", 22.0 * s);
  f.add("rhumerus", -22.0 * s);
  f.add("lradius", -12.0 - 8.0 * right);
  f.add("rradius", -12.0 - 8.0 * left);
  f.add("thorax", 0.0, 4.0 * s);
  f.add("lowerneck", 0.0, -1.0 * s);
}

std::string amc_text(std::string_view title, int frame_count, MotionFunction motion) {
  const auto& bones = demo_bones();
  std::ostringstream out;
  out << "# Glance demo motion '" << title << "' for glance-demo.asf, written by\n"
      << "# glance-make-demo (assets/generator): regenerate, do not edit. " << frame_count
      << " frames at " << kFps << " fps.\n"
      << ":FULLY-SPECIFIED\n:DEGREES\n";
  for (int i = 0; i < frame_count; ++i) {
    DemoFrame frame;
    motion(i / kFps, frame);
    out << i + 1 << "\nroot";
    for (int k = 0; k < 6; ++k) out << " " << number_text(frame.root[k], k < 3 ? 4 : 3);
    out << "\n";
    for (int b = 0; b < kBoneCount; ++b) {
      const int dofs = demo_bone_dof_count(b);
      if (dofs == 0) continue;
      out << bones[b].name;
      for (int k = 0; k < dofs; ++k) out << " " << number_text(frame.bone[b][k], 3);
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace glance::demo
