#pragma once
// Where everything of the curves panel sits for a given size and visible time span: the
// lanes top to bottom (head turn added, the head's world heading and pitch, each eye, the
// blink, the head's speed on the torso where the gaze was inferred, one row per target), the label
// column, the time axis, and the mappings between pixels and frames or values. Shared by the
// drawing (curve_panel_draw.h), the mouse handling (curve_panel_control.h) and the tests, so that a
// click lands where the drawing put things.

#include <string>
#include <vector>

#include "ui/curves/curve_track.h"

namespace glance::curves {

enum class LaneKind {
  head_added,
  world_yaw,
  world_pitch,
  left_eye,
  right_eye,
  blink,
  head_speed,  // the inference's shift signal (CurveTrack::shift_speed), deg/s
  target
};

struct Lane {
  LaneKind kind = LaneKind::head_added;
  int target = -1;            // LaneKind::target: the target row's index
  float top = 0, bottom = 0;  // pixels
  double lo = 0, hi = 1;      // the values at bottom and top (curve lanes; degrees, blink 0..1)
  std::string title;
};

// The frames the plot spans, as a continuous range: frame f's sample sits at f, its cell
// spans [f - 0.5, f + 0.5]; the whole clip is [-0.5, frame_count - 0.5].
struct TimeSpan {
  double first = -0.5;
  double last = 0.5;
};

struct CurveLayout {
  int width = 0, height = 0;
  float plot_left = 0, plot_right = 0;  // the plot area's x extent (pixels)
  float axis_top = 0;                   // the time axis runs from here to the bottom
  TimeSpan span;
  std::vector<Lane> lanes;

  // Pixel x of (continuous) frame f, and back.
  float x_of_frame(double f) const;
  double frame_at(float x) const;
  // The nearest whole frame at pixel x, clamped to [0, frame_count - 1].
  int frame_index_at(float x, int frame_count) const;
  // Pixel y of value v in `lane` (clamped to the lane), and back.
  float y_of_value(const Lane& lane, double v) const;
  double value_at(const Lane& lane, float y) const;
  // The lane at pixel y, -1 above, below or between them.
  int lane_at(float y) const;
  // The lane showing target row t, -1 when none.
  int lane_of_target(int t) const;
  // The first lane of `kind`, -1 when none.
  int lane_of(LaneKind kind) const;
  bool in_plot(float x, float y) const;
};

// Heights: the time axis and target rows have fixed heights (rows shrink when many), the curve
// lanes share the rest. Value ranges cover the whole clip, so they stay put while zooming.
struct LayoutSizes {
  float label_width = 150;
  float axis_height = 20;
  float target_row_height = 16;
  float min_target_row_height = 7;
  float lane_gap = 3;
};

// Lays out `track` at width x height pixels showing `span`.
void layout_curves(const CurveTrack& track, const TimeSpan& span, int width, int height,
                   CurveLayout& out, const LayoutSizes& sizes = {});

// A step for axis ticks: 1, 2 or 5 times a power of ten, the smallest at least `minimum`.
double nice_step(double minimum);

}  // namespace glance::curves
