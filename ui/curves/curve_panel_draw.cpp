#include "ui/curves/curve_panel_draw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/render/panel_font.h"

namespace glance::curves {

namespace {

using render::PanelFont;
using render::PanelLayer;

constexpr float kTextH = PanelFont::kCellHeight;

void rect(PanelLayer& out, float x0, float y0, float x1, float y1, const glm::vec4& c) {
  out.rects.push_back({{x0, y0}, {x1, y1}, c});
}

void line(PanelLayer& out, float x0, float y0, float x1, float y1, const glm::vec4& c,
          float width = 1.0f) {
  out.lines.push_back({{x0, y0}, {x1, y1}, c, width});
}

void text(PanelLayer& out, float x, float y, std::string s, const glm::vec4& c) {
  out.texts.push_back({{x, y}, std::move(s), c});
}

// Clips segment a..b to x in [x0, x1]; false when nothing is left.
bool clip_x(glm::vec2& a, glm::vec2& b, float x0, float x1) {
  if ((a.x < x0 && b.x < x0) || (a.x > x1 && b.x > x1)) return false;
  const auto cut = [](glm::vec2& p, const glm::vec2& q, float x) {
    p = p + (q - p) * ((x - p.x) / (q.x - p.x));
  };
  if (a.x < x0) cut(a, b, x0);
  if (b.x < x0) cut(b, a, x0);
  if (a.x > x1) cut(a, b, x1);
  if (b.x > x1) cut(b, a, x1);
  return true;
}

// The frames whose samples are visible (with one more each side, so that lines reach the
// plot's edges).
void visible_frames(const CurveLayout& layout, int n, int& f0, int& f1) {
  f0 = std::max(0, static_cast<int>(std::floor(layout.span.first)) - 1);
  f1 = std::min(n - 1, static_cast<int>(std::ceil(layout.span.last)) + 1);
}

// One curve through `values` in `lane`: a polyline through every frame when frames are at
// least a pixel apart, else per pixel column a vertical stroke over the column's range joined
// to its neighbours (the same ink as the full polyline, a bounded number of segments).
void curve(PanelLayer& out, const CurveLayout& layout, const Lane& lane,
           const std::vector<double>& values, const glm::vec4& color) {
  const int n = static_cast<int>(values.size());
  if (n == 0) return;
  int f0 = 0, f1 = 0;
  visible_frames(layout, n, f0, f1);
  const float left = layout.plot_left, right = layout.plot_right;
  const double px_per_frame = (right - left) / (layout.span.last - layout.span.first);
  const auto point = [&](int f) {
    return glm::vec2(layout.x_of_frame(f), layout.y_of_value(lane, values[f]));
  };
  if (n == 1) {
    const glm::vec2 p = point(0);
    line(out, std::max(left, p.x - 3), p.y, std::min(right, p.x + 3), p.y, color, kCurveWidth);
    return;
  }
  if (px_per_frame >= 1.0) {
    for (int f = f0; f < f1; ++f) {
      glm::vec2 a = point(f), b = point(f + 1);
      if (clip_x(a, b, left, right)) out.lines.push_back({a, b, color, kCurveWidth});
    }
    return;
  }
  bool have = false;
  float last_y = 0, column_x = 0;
  int f = f0;
  while (f <= f1) {
    // The frames whose x falls in this pixel column.
    const float x = std::floor(layout.x_of_frame(f));
    float lo = 1e30f, hi = -1e30f, first_y = 0, end_y = 0;
    bool first = true;
    for (; f <= f1 && std::floor(layout.x_of_frame(f)) == x; ++f) {
      const float y = layout.y_of_value(lane, values[f]);
      if (first) first_y = y;
      first = false;
      lo = std::min(lo, y);
      hi = std::max(hi, y);
      end_y = y;
    }
    const float cx = x + 0.5f;
    if (cx < left || cx > right) {
      last_y = end_y;
      column_x = cx;
      have = false;
      continue;
    }
    if (have) out.lines.push_back({{column_x, last_y}, {cx, first_y}, color, kCurveWidth});
    if (hi - lo > 0.5f) out.lines.push_back({{cx, lo}, {cx, hi}, color, kCurveWidth});
    have = true;
    last_y = end_y;
    column_x = cx;
  }
}

// The x extent of frames first..last (their cells), clipped to the plot; false when hidden.
bool span_x(const CurveLayout& layout, const FrameSpan& s, float& x0, float& x1) {
  x0 = std::max(layout.x_of_frame(s.first - 0.5), layout.plot_left);
  x1 = std::min(layout.x_of_frame(s.last + 0.5), layout.plot_right);
  return x1 > x0;
}

// Diagonal hatching over x0..x1, y0..y1: '/' strokes, or '\' when `back`.
void hatch(PanelLayer& out, float x0, float y0, float x1, float y1, const glm::vec4& c, bool back) {
  constexpr float kSpacing = 6.0f;
  const float h = y1 - y0;
  // Strokes start on a grid fixed in the panel, so that panning moves them with the span.
  for (float k = std::floor((x0 - h) / kSpacing) * kSpacing; k < x1; k += kSpacing) {
    glm::vec2 a(k, back ? y0 : y1), b(k + h, back ? y1 : y0);
    if (clip_x(a, b, x0, x1)) out.lines.push_back({a, b, c, 1.0f});
  }
  line(out, x0 + 0.5f, y0, x0 + 0.5f, y1, c);
  line(out, x1 - 0.5f, y0, x1 - 0.5f, y1, c);
}

std::string fmt(const char* format, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// Value ticks of a curve lane, labelled right-aligned against the plot.
void value_axis(PanelLayer& out, const CurveLayout& layout, const Lane& lane, bool degrees) {
  const float h = lane.bottom - lane.top;
  if (h < 12) return;
  const double step = nice_step((lane.hi - lane.lo) * (kTextH + 2) / h);
  for (double v = std::ceil(lane.lo / step) * step; v <= lane.hi + 1e-9; v += step) {
    const float y = std::round(layout.y_of_value(lane, v)) + 0.5f;
    const bool zero = std::abs(v) < step * 1e-6;
    line(out, layout.plot_left, y, layout.plot_right, y, zero ? colors::zero : colors::grid);
    const std::string label = degrees ? format_degrees(zero ? 0.0 : v) : fmt("%g", zero ? 0 : v);
    const float ty = std::clamp(y - kTextH * 0.5f, lane.top - 2.0f, lane.bottom - kTextH + 2.0f);
    text(out, layout.plot_left - 4 - PanelFont::width(label), ty, label, colors::dim_text);
  }
}

// The time axis at the bottom and the matching vertical grid lines through the lanes.
void time_axis(PanelLayer& out, const CurveLayout& layout, const CurveTrack& track) {
  const float top = layout.axis_top;
  line(out, layout.plot_left, top + 0.5f, layout.plot_right, top + 0.5f, colors::dim_text);
  const double fps = track.fps > 0 ? track.fps : 120.0;
  const double s0 = layout.span.first / fps, s1 = layout.span.last / fps;
  const double px_per_s = (layout.plot_right - layout.plot_left) / (s1 - s0);
  const double step = nice_step(90.0 / px_per_s);
  const float lanes_bottom = layout.lanes.empty() ? top : layout.lanes.back().bottom;
  for (double s = std::ceil(s0 / step) * step; s <= s1 + 1e-9; s += step) {
    const float x = std::round(layout.x_of_frame(s * fps)) + 0.5f;
    if (x < layout.plot_left || x > layout.plot_right) continue;
    line(out, x, top, x, top + 5, colors::dim_text);
    line(out, x, 0, x, lanes_bottom, colors::grid);
    const std::string label = format_seconds(std::abs(s) < step * 1e-6 ? 0.0 : s);
    text(out, x - PanelFont::width(label) * 0.5f, top + 4, label, colors::dim_text);
  }
  text(out, 6, top + 4, "time (s)", colors::dim_text);
}

// A lane's title and the legend of its curves under it, in the label column.
void lane_title(PanelLayer& out, const Lane& lane, std::initializer_list<const char*> legend,
                std::initializer_list<glm::vec4> legend_colors) {
  text(out, 6, lane.top, lane.title, colors::text);
  if (lane.bottom - lane.top < 2 * kTextH) return;
  float x = 6;
  auto c = legend_colors.begin();
  for (const char* word : legend) {
    text(out, x, lane.top + kTextH, word, *c++);
    x += PanelFont::width(word) + PanelFont::kCellWidth;
  }
}

void eye_lane(PanelLayer& out, const CurveLayout& layout, const Lane& lane, const CurveTrack& track,
              int e) {
  // Beyond the eye's range, shaded (beyond the wider of its yaw and pitch limits on each side),
  // with each limit drawn in its curve's colour: where a curve touches its line the eye sits
  // at its limit on that axis.
  const double hi = std::max(track.eye_yaw_max[e], track.eye_pitch_max);
  const double lo = std::min(track.eye_yaw_min[e], track.eye_pitch_min);
  const float top = layout.y_of_value(lane, hi);
  const float bottom = layout.y_of_value(lane, lo);
  rect(out, layout.plot_left, lane.top, layout.plot_right, top, colors::limit_shade);
  rect(out, layout.plot_left, bottom, layout.plot_right, lane.bottom, colors::limit_shade);
  auto limit = [&](double value, const glm::vec4& colour) {
    const float y = std::round(layout.y_of_value(lane, value)) + (value >= 0.0 ? 0.5f : -0.5f);
    line(out, layout.plot_left, y, layout.plot_right, y, colour);
  };
  limit(track.eye_yaw_max[e], colors::yaw);
  limit(track.eye_yaw_min[e], colors::yaw);
  limit(track.eye_pitch_max, colors::pitch);
  limit(track.eye_pitch_min, colors::pitch);
  curve(out, layout, lane, track.eye_yaw[e], colors::yaw);
  curve(out, layout, lane, track.eye_pitch[e], colors::pitch);
}

void target_row(PanelLayer& out, const CurveLayout& layout, const Lane& lane, const TargetRow& row,
                int index) {
  rect(out, 0, lane.top, layout.plot_right, lane.bottom,
       index % 2 ? colors::row_odd : colors::row_even);
  const float h = lane.bottom - lane.top;
  // A swatch and the name in the object's colour; the name clipped to the label column.
  const float swatch = std::min(8.0f, h - 2);
  rect(out, 6, lane.top + (h - swatch) * 0.5f, 6 + swatch, lane.top + (h + swatch) * 0.5f,
       row.color);
  if (h >= kTextH - 4) {
    const int room = static_cast<int>((layout.plot_left - 24) / PanelFont::kCellWidth);
    std::string name = row.name;
    if (room > 1 && static_cast<int>(name.size()) > room) name = name.substr(0, room - 1) + "~";
    text(out, 18, lane.top + (h - kTextH) * 0.5f, name, row.color);
  }
  float x0 = 0, x1 = 0;
  const glm::vec4 look{row.color.x, row.color.y, row.color.z, 0.9f};
  for (const FrameSpan& s : row.look)
    if (span_x(layout, s, x0, x1)) hatch(out, x0, lane.top, x1, lane.bottom, look, false);
  for (const FrameSpan& s : row.ignore)
    if (span_x(layout, s, x0, x1))
      hatch(out, x0, lane.top, x1, lane.bottom, colors::ignore_hatch, true);
  // The fixated bars, inset so that hatching shows above and below them.
  const float inset = h >= 10 ? std::floor(h * 0.2f) : 1.0f;
  for (const FrameSpan& s : row.fixated)
    if (span_x(layout, s, x0, x1))
      rect(out, x0, lane.top + inset, x1, lane.bottom - inset, row.color);
}

// The inferred shifts as bands over every curve lane (drawn under the curves).
void shift_bands(PanelLayer& out, const CurveLayout& layout, const CurveTrack& t) {
  float top = 0, bottom = -1;
  for (const Lane& lane : layout.lanes) {
    if (lane.kind == LaneKind::target) continue;
    if (bottom < top) top = lane.top;
    bottom = lane.bottom;
  }
  if (bottom < top) return;
  float x0 = 0, x1 = 0;
  for (const ShiftBand& b : t.shifts)
    if (span_x(layout, b.frames, x0, x1)) rect(out, x0, top, x1, bottom, colors::shift_band);
}

// The speed lane: the detector's signal, its onset threshold, and each band's label (its target,
// or its number when it leads to none) where it has room.
void speed_lane(PanelLayer& out, const CurveLayout& layout, const Lane& lane, const CurveTrack& t) {
  value_axis(out, layout, lane, false);
  lane_title(out, lane, {"\xc2\xb0/s", "onset"}, {colors::shift_speed, colors::onset_threshold});
  const float y = std::round(layout.y_of_value(lane, t.onset_velocity)) + 0.5f;
  line(out, layout.plot_left, y, layout.plot_right, y, colors::onset_threshold);
  curve(out, layout, lane, t.shift_speed, colors::shift_speed);
  // Labels on the first free of two lines (one when the lane is low), else left out.
  const int lines = lane.bottom - lane.top >= 3 * kTextH ? 2 : 1;
  float free_x[2] = {layout.plot_left, layout.plot_left}, x0 = 0, x1 = 0;
  for (std::size_t k = 0; k < t.shifts.size(); ++k) {
    const ShiftBand& b = t.shifts[k];
    if (!span_x(layout, b.frames, x0, x1)) continue;
    const std::string label = b.target.empty() ? "#" + std::to_string(k + 1) : b.target;
    const float w = static_cast<float>(PanelFont::width(label));
    if (x0 + 2 + w > layout.plot_right) continue;
    for (int r = 0; r < lines; ++r) {
      if (x0 < free_x[r]) continue;
      text(out, x0 + 2, lane.top + 1 + r * kTextH, label, colors::shift_label);
      free_x[r] = x0 + 2 + w + PanelFont::kCellWidth;
      break;
    }
  }
}

// Which value of lane `kind` a hover reads, as text.
std::string lane_values(const CurveTrack& t, const Lane& lane, int f) {
  switch (lane.kind) {
    case LaneKind::head_added:
      return "added  yaw " + format_degrees(t.added_yaw[f]) + "  pitch " +
             format_degrees(t.added_pitch[f]);
    case LaneKind::world_yaw:
      return "heading " + format_degrees(t.world_yaw[1][f]) + "  captured " +
             format_degrees(t.world_yaw[0][f]);
    case LaneKind::world_pitch:
      return "pitch " + format_degrees(t.world_pitch[1][f]) + "  captured " +
             format_degrees(t.world_pitch[0][f]);
    case LaneKind::left_eye:
    case LaneKind::right_eye: {
      const int e = lane.kind == LaneKind::left_eye ? 0 : 1;
      // On the range's edge: the ellipse (natural) or the box (thesis) through the limits.
      const double y = t.eye_yaw[e][f], p = t.eye_pitch[e][f];
      const double ya = y >= 0.0 ? t.eye_yaw_max[e] : -t.eye_yaw_min[e];
      const double pa = p >= 0.0 ? t.eye_pitch_max : -t.eye_pitch_min;
      const bool at_limit = t.model == GazeModel::natural
                                ? (y / ya) * (y / ya) + (p / pa) * (p / pa) >= 0.995
                                : std::max(std::abs(y) - ya, std::abs(p) - pa) >= -0.05;
      return std::string(e == 0 ? "left" : "right") + " eye  yaw " +
             format_degrees(t.eye_yaw[e][f]) + "  pitch " + format_degrees(t.eye_pitch[e][f]) +
             (at_limit ? "  at its limit" : "");
    }
    case LaneKind::blink:
      return fmt("blink %.2f", t.blink[f]);
    case LaneKind::head_speed:
      return fmt("head speed on torso %.0f\xc2\xb0/s", t.shift_speed[f]) +
             fmt("  (onset above %.0f\xc2\xb0/s)", t.onset_velocity);
    case LaneKind::target: {
      const TargetRow& row = t.targets[static_cast<std::size_t>(lane.target)];
      std::string s = row.name + (t.target[f] == lane.target ? ": fixated" : ": not fixated");
      const auto in = [f](const std::vector<FrameSpan>& spans) {
        return std::any_of(spans.begin(), spans.end(),
                           [f](const FrameSpan& sp) { return f >= sp.first && f <= sp.last; });
      };
      if (in(row.look)) s += "  (look)";
      if (in(row.ignore)) s += "  (ignored)";
      return s;
    }
  }
  return "";
}

}  // namespace

std::string format_degrees(double v) {
  const double r = std::round(v * 10.0) / 10.0;
  if (r == 0.0) return "0\xc2\xb0";
  const bool whole = std::abs(r - std::round(r)) < 1e-9;
  return fmt(whole ? "%+.0f\xc2\xb0" : "%+.1f\xc2\xb0", r);
}

std::string format_seconds(double s) { return fmt("%g s", std::round(s * 1000.0) / 1000.0); }

int shift_at(const CurveTrack& t, int f) {
  const auto after = std::upper_bound(t.shifts.begin(), t.shifts.end(), f,
                                      [](int g, const ShiftBand& b) { return g < b.frames.first; });
  if (after == t.shifts.begin()) return -1;
  const auto k = after - t.shifts.begin() - 1;
  return f <= t.shifts[static_cast<std::size_t>(k)].frames.last ? static_cast<int>(k) : -1;
}

void draw_curve_base(const CurveTrack& t, const CurveLayout& layout, PanelLayer& out) {
  out.clear();
  if (t.empty()) return;
  for (const Lane& lane : layout.lanes) {
    if (lane.kind == LaneKind::target) continue;
    rect(out, layout.plot_left, lane.top, layout.plot_right, lane.bottom, colors::lane);
  }
  shift_bands(out, layout, t);
  time_axis(out, layout, t);
  for (const Lane& lane : layout.lanes) {
    switch (lane.kind) {
      case LaneKind::head_added:
        value_axis(out, layout, lane, true);
        lane_title(out, lane, {"yaw", "pitch"}, {colors::yaw, colors::pitch});
        curve(out, layout, lane, t.added_yaw, colors::yaw);
        curve(out, layout, lane, t.added_pitch, colors::pitch);
        break;
      case LaneKind::world_yaw:
        value_axis(out, layout, lane, true);
        lane_title(out, lane, {"gazed", "captured"}, {colors::yaw, colors::captured_yaw});
        curve(out, layout, lane, t.world_yaw[0], colors::captured_yaw);
        curve(out, layout, lane, t.world_yaw[1], colors::yaw);
        break;
      case LaneKind::world_pitch:
        value_axis(out, layout, lane, true);
        lane_title(out, lane, {"gazed", "captured"}, {colors::pitch, colors::captured_pitch});
        curve(out, layout, lane, t.world_pitch[0], colors::captured_pitch);
        curve(out, layout, lane, t.world_pitch[1], colors::pitch);
        break;
      case LaneKind::left_eye:
      case LaneKind::right_eye:
        value_axis(out, layout, lane, true);
        lane_title(out, lane, {"yaw", "pitch"}, {colors::yaw, colors::pitch});
        eye_lane(out, layout, lane, t, lane.kind == LaneKind::left_eye ? 0 : 1);
        break;
      case LaneKind::blink:
        value_axis(out, layout, lane, false);
        lane_title(out, lane, {}, {});
        curve(out, layout, lane, t.blink, colors::blink);
        break;
      case LaneKind::head_speed:
        speed_lane(out, layout, lane, t);
        break;
      case LaneKind::target:
        target_row(out, layout, lane, t.targets[static_cast<std::size_t>(lane.target)],
                   lane.target);
        break;
    }
  }
}

std::vector<std::string> hover_lines(const CurveTrack& t, const CurveLayout& layout, float x,
                                     float y) {
  const int l = layout.lane_at(y);
  if (t.empty() || l < 0 || !layout.in_plot(x, y)) return {};
  const int f = layout.frame_index_at(x, t.frame_count);
  const auto number = [&t](int g) {
    return g < static_cast<int>(t.frame_numbers.size()) ? t.frame_numbers[g] : g + 1;
  };
  const auto when = [&](int g) {
    return std::to_string(number(g)) + " (" + format_seconds(g / t.fps) + ")";
  };
  std::vector<std::string> lines = {"frame " + when(f),
                                    lane_values(t, layout.lanes[static_cast<std::size_t>(l)], f)};
  if (const int k = shift_at(t, f); k >= 0) {
    const ShiftBand& b = t.shifts[static_cast<std::size_t>(k)];
    lines.push_back("shift " + std::to_string(k + 1) + (b.target.empty() ? "" : " to " + b.target) +
                    ": onset " + when(b.frames.first) + ", end " + when(b.frames.last) + ", " +
                    fmt("%.1f\xc2\xb0", b.amplitude));
  }
  return lines;
}

void draw_curve_overlay(const CurveTrack& t, const CurveLayout& layout,
                        const CurvePanelState& state, PanelLayer& out) {
  out.clear();
  const float left = layout.plot_left, right = layout.plot_right;
  if (t.empty()) {
    if (!state.message.empty())
      text(out, left + 10, layout.height * 0.5f - kTextH * 0.5f, state.message, colors::dim_text);
  } else {
    if (state.selection_row >= 0) {
      const int l = layout.lane_of_target(state.selection_row);
      float x0 = 0, x1 = 0;
      if (l >= 0 && span_x(layout, state.selection, x0, x1)) {
        const Lane& lane = layout.lanes[static_cast<std::size_t>(l)];
        rect(out, x0, lane.top, x1, lane.bottom, colors::selection);
        line(out, x0, lane.top + 0.5f, x1, lane.top + 0.5f, colors::marker);
        line(out, x0, lane.bottom - 0.5f, x1, lane.bottom - 0.5f, colors::marker);
      }
    }
    const float mx = layout.x_of_frame(state.current_frame);
    if (mx >= left && mx <= right) {
      line(out, mx, 0, mx, layout.axis_top, colors::marker, kMarkerWidth);
      const int number = state.current_frame < static_cast<int>(t.frame_numbers.size())
                             ? t.frame_numbers[state.current_frame]
                             : state.current_frame + 1;
      const std::string label = std::to_string(number);
      const float w = PanelFont::width(label) + 6;
      const float bx = std::clamp(mx - w * 0.5f, left, right - w);
      rect(out, bx, layout.axis_top + 2, bx + w, layout.axis_top + 2 + kTextH, colors::marker);
      text(out, bx + 3, layout.axis_top + 2, label, colors::background);
    }
    if (state.hover) {
      const std::vector<std::string> lines = hover_lines(t, layout, state.hover_x, state.hover_y);
      if (!lines.empty()) {
        const float hx =
            std::round(layout.x_of_frame(layout.frame_index_at(state.hover_x, t.frame_count))) +
            0.5f;
        line(out, hx, 0, hx, layout.axis_top, colors::hover);
        float w = 0;
        for (const std::string& s : lines) w = std::max(w, static_cast<float>(PanelFont::width(s)));
        w += 10;
        const float h = kTextH * lines.size() + 6;
        float bx = state.hover_x + 14, by = state.hover_y + 12;
        if (bx + w > layout.width) bx = state.hover_x - 14 - w;
        if (by + h > layout.height) by = state.hover_y - 12 - h;
        bx = std::max(bx, 0.0f);
        by = std::max(by, 0.0f);
        rect(out, bx, by, bx + w, by + h, colors::tooltip);
        for (std::size_t i = 0; i < lines.size(); ++i)
          text(out, bx + 5, by + 3 + kTextH * i, lines[i],
               i == 0 ? colors::dim_text : colors::text);
      }
    }
  }
  if (state.progress >= 0.0) {
    const float w = std::min(260.0f, right - left - 20), x0 = right - w - 10, y0 = 6;
    rect(out, x0 - 4, y0 - 3, x0 + w + 4, y0 + kTextH + 9, colors::tooltip);
    rect(out, x0, y0 + kTextH + 1, x0 + w, y0 + kTextH + 5, colors::lane);
    rect(out, x0, y0 + kTextH + 1,
         x0 + w * static_cast<float>(std::clamp(state.progress, 0.0, 1.0)), y0 + kTextH + 5,
         colors::progress);
    text(out, x0, y0, fmt("computing gaze %.0f%%", 100.0 * std::clamp(state.progress, 0.0, 1.0)),
         colors::text);
  }
}

void draw_curve_panel(const CurveTrack& track, const CurveLayout& layout,
                      const CurvePanelState& state, render::PanelDrawList& out) {
  out.background = colors::background;
  draw_curve_base(track, layout, out.base);
  draw_curve_overlay(track, layout, state, out.overlay);
}

}  // namespace glance::curves
