#include "ui/curves/curve_layout.h"

#include <algorithm>
#include <cmath>

namespace glance::curves {

namespace {

// [lo, hi] widened by a margin and to whole `step`s, at least `min_extent` apart.
void padded(double& lo, double& hi, double min_extent) {
  if (hi - lo < min_extent) {
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * min_extent;
    hi = mid + 0.5 * min_extent;
  }
  const double margin = 0.08 * (hi - lo);
  lo -= margin;
  hi += margin;
}

// The symmetric range +-m covering both arrays.
double symmetric_extent(const std::vector<double>& a, const std::vector<double>& b, int n) {
  double lo = 0, hi = 0, lo2 = 0, hi2 = 0;
  CurveTrack::range(a, 0, n - 1, lo, hi);
  CurveTrack::range(b, 0, n - 1, lo2, hi2);
  return std::max({std::abs(lo), std::abs(hi), std::abs(lo2), std::abs(hi2)});
}

void range_of_pair(const std::vector<double>& a, const std::vector<double>& b, int n, double& lo,
                   double& hi) {
  double lo2 = 0, hi2 = 0;
  CurveTrack::range(a, 0, n - 1, lo, hi);
  CurveTrack::range(b, 0, n - 1, lo2, hi2);
  lo = std::min(lo, lo2);
  hi = std::max(hi, hi2);
}

}  // namespace

double nice_step(double minimum) {
  if (!(minimum > 0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(minimum)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= minimum * (1 - 1e-12)) return m * p;
  return 10.0 * p;
}

float CurveLayout::x_of_frame(double f) const {
  const double t = (f - span.first) / (span.last - span.first);
  return static_cast<float>(plot_left + t * (plot_right - plot_left));
}

double CurveLayout::frame_at(float x) const {
  return span.first + (x - plot_left) / (plot_right - plot_left) * (span.last - span.first);
}

int CurveLayout::frame_index_at(float x, int frame_count) const {
  const int f = static_cast<int>(std::lround(frame_at(x)));
  return std::clamp(f, 0, std::max(frame_count - 1, 0));
}

float CurveLayout::y_of_value(const Lane& lane, double v) const {
  const double t = std::clamp((v - lane.lo) / (lane.hi - lane.lo), 0.0, 1.0);
  return static_cast<float>(lane.bottom - t * (lane.bottom - lane.top));
}

double CurveLayout::value_at(const Lane& lane, float y) const {
  return lane.lo + (lane.bottom - y) / (lane.bottom - lane.top) * (lane.hi - lane.lo);
}

int CurveLayout::lane_at(float y) const {
  for (std::size_t i = 0; i < lanes.size(); ++i)
    if (y >= lanes[i].top && y < lanes[i].bottom) return static_cast<int>(i);
  return -1;
}

int CurveLayout::lane_of_target(int t) const {
  for (std::size_t i = 0; i < lanes.size(); ++i)
    if (lanes[i].kind == LaneKind::target && lanes[i].target == t) return static_cast<int>(i);
  return -1;
}

int CurveLayout::lane_of(LaneKind kind) const {
  for (std::size_t i = 0; i < lanes.size(); ++i)
    if (lanes[i].kind == kind) return static_cast<int>(i);
  return -1;
}

bool CurveLayout::in_plot(float x, float y) const {
  return x >= plot_left && x < plot_right && y >= 0 && y < height;
}

void layout_curves(const CurveTrack& track, const TimeSpan& span, int width, int height,
                   CurveLayout& out, const LayoutSizes& sizes) {
  out.width = width;
  out.height = height;
  out.span = span;
  out.plot_left = std::min(sizes.label_width, 0.4f * static_cast<float>(width));
  out.plot_right = static_cast<float>(width) - 8.0f;
  out.axis_top = static_cast<float>(height) - sizes.axis_height;
  out.lanes.clear();
  const int n = track.frame_count;

  const auto add = [&out](LaneKind kind, const char* title, double lo, double hi, int target) {
    Lane lane;
    lane.kind = kind;
    lane.title = title;
    lane.lo = lo;
    lane.hi = hi;
    lane.target = target;
    out.lanes.push_back(std::move(lane));
  };
  const double added = std::max(symmetric_extent(track.added_yaw, track.added_pitch, n), 5.0);
  add(LaneKind::head_added, "head turn added", -added * 1.08, added * 1.08, -1);
  double lo = 0, hi = 0;
  range_of_pair(track.world_yaw[0], track.world_yaw[1], n, lo, hi);
  padded(lo, hi, 20.0);
  add(LaneKind::world_yaw, "head heading", lo, hi, -1);
  range_of_pair(track.world_pitch[0], track.world_pitch[1], n, lo, hi);
  padded(lo, hi, 20.0);
  add(LaneKind::world_pitch, "head pitch", lo, hi, -1);
  const double eye = std::max(track.eye_limit, 1.0) * 1.25;
  add(LaneKind::left_eye, "left eye", -eye, eye, -1);
  add(LaneKind::right_eye, "right eye", -eye, eye, -1);
  if (track.model == GazeModel::natural) add(LaneKind::blink, "blink", -0.05, 1.05, -1);
  if (track.inferred) {
    // From zero to the fastest frame, with the onset threshold well inside.
    CurveTrack::range(track.shift_speed, 0, n - 1, lo, hi);
    add(LaneKind::head_speed, "head speed on torso", 0.0,
        std::max({hi, 2.0 * track.onset_velocity, 10.0}) * 1.08, -1);
  }
  const std::size_t curve_lanes = out.lanes.size();
  for (std::size_t t = 0; t < track.targets.size(); ++t)
    add(LaneKind::target, "", 0, 1, static_cast<int>(t));

  // Target rows get their height first (shrinking when many), curve lanes share the rest.
  const float body = std::max(out.axis_top - sizes.lane_gap, 0.0f);
  const float rows = static_cast<float>(track.targets.size());
  float row_h = sizes.target_row_height;
  if (rows > 0 && rows * row_h > 0.45f * body)
    row_h = std::max(sizes.min_target_row_height, 0.45f * body / rows);
  const float curves_h = std::max(body - rows * row_h, 0.0f);
  const float lane_h = curves_h / static_cast<float>(curve_lanes);
  float y = sizes.lane_gap;
  for (std::size_t i = 0; i < out.lanes.size(); ++i) {
    Lane& lane = out.lanes[i];
    const float h = i < curve_lanes ? lane_h : row_h;
    lane.top = std::round(y);
    y += h;
    // Curve lanes keep a gap below them; target rows sit edge to edge.
    lane.bottom = std::round(i < curve_lanes ? y - sizes.lane_gap : y);
  }
}

}  // namespace glance::curves
