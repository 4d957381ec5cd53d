#pragma once
// Draws the curves panel into a render::PanelDrawList: the same list the viewer's panel and
// glance-cli plot hand to PanelRenderer. The base layer (lanes, axes in degrees and seconds,
// curves, target bars, hatched look/ignore spans, the inferred gaze shifts as bands) changes only
// with the track, the size or the visible span; the overlay (current-frame line, hover read-out,
// selection, progress) changes every frame and is cheap.

#include <string>

#include <glm/vec4.hpp>

#include "ui/curves/curve_layout.h"
#include "ui/curves/curve_track.h"
#include "ui/render/panel_draw_list.h"

namespace glance::curves {

// Colours, named once so that tests can look for them.
namespace colors {
inline constexpr glm::vec4 background{0.13f, 0.14f, 0.16f, 1.0f};
inline constexpr glm::vec4 lane{0.17f, 0.18f, 0.21f, 1.0f};
inline constexpr glm::vec4 row_even{0.16f, 0.17f, 0.20f, 1.0f};
inline constexpr glm::vec4 row_odd{0.19f, 0.20f, 0.23f, 1.0f};
inline constexpr glm::vec4 text{0.86f, 0.88f, 0.91f, 1.0f};
inline constexpr glm::vec4 dim_text{0.60f, 0.62f, 0.67f, 1.0f};
inline constexpr glm::vec4 grid{1.0f, 1.0f, 1.0f, 0.07f};
inline constexpr glm::vec4 zero{1.0f, 1.0f, 1.0f, 0.20f};
inline constexpr glm::vec4 yaw{0.36f, 0.70f, 1.00f, 1.0f};
inline constexpr glm::vec4 pitch{1.00f, 0.62f, 0.24f, 1.0f};
inline constexpr glm::vec4 captured_yaw{0.52f, 0.60f, 0.70f, 1.0f};
inline constexpr glm::vec4 captured_pitch{0.70f, 0.62f, 0.52f, 1.0f};
inline constexpr glm::vec4 blink{0.80f, 0.78f, 1.00f, 1.0f};
inline constexpr glm::vec4 limit_shade{0.90f, 0.22f, 0.22f, 0.20f};
inline constexpr glm::vec4 limit_line{0.95f, 0.35f, 0.35f, 0.70f};
inline constexpr glm::vec4 ignore_hatch{0.95f, 0.30f, 0.30f, 0.85f};
inline constexpr glm::vec4 marker{1.0f, 1.0f, 1.0f, 0.90f};
inline constexpr glm::vec4 hover{1.0f, 1.0f, 1.0f, 0.35f};
inline constexpr glm::vec4 selection{1.0f, 1.0f, 1.0f, 0.22f};
inline constexpr glm::vec4 tooltip{0.02f, 0.02f, 0.03f, 0.85f};
inline constexpr glm::vec4 progress{0.36f, 0.70f, 1.00f, 1.0f};
// The inferred gaze: each detected shift shaded across the curve lanes (violet, as the
// viewport draws inferred targets), its label, the detector's speed and its onset threshold.
inline constexpr glm::vec4 shift_band{0.66f, 0.38f, 0.95f, 0.25f};
inline constexpr glm::vec4 shift_label{0.84f, 0.70f, 1.00f, 1.0f};
inline constexpr glm::vec4 shift_speed{0.92f, 0.92f, 0.95f, 1.0f};
inline constexpr glm::vec4 onset_threshold{0.95f, 0.35f, 0.35f, 0.85f};
}  // namespace colors

// Line widths in pixels.
inline constexpr float kCurveWidth = 1.5f;
inline constexpr float kMarkerWidth = 2.0f;

// What changes without the track changing.
struct CurvePanelState {
  int current_frame = 0;  // the marker (scene frame)
  bool hover = false;     // the mouse is over the panel, at (hover_x, hover_y)
  float hover_x = 0, hover_y = 0;
  int selection_row = -1;  // the target row a span is selected on, -1 none
  FrameSpan selection;
  double progress = -1.0;  // 0..1 while the track is being computed, < 0 otherwise
  std::string message;     // shown when there is no track (no motion, a gaze error)
};

// The base layer of `track` laid out as `layout`.
void draw_curve_base(const CurveTrack& track, const CurveLayout& layout, render::PanelLayer& out);
// The overlay: marker, hover read-out, selection, progress, message.
void draw_curve_overlay(const CurveTrack& track, const CurveLayout& layout,
                        const CurvePanelState& state, render::PanelLayer& out);
// Both, with the background (what glance-cli plot draws).
void draw_curve_panel(const CurveTrack& track, const CurveLayout& layout,
                      const CurvePanelState& state, render::PanelDrawList& out);

// What hovering at (x, y) reads out: "frame 123 (1.02 s)" then the lane's values at that
// frame, then, within an inferred shift, its onset, end and amplitude; one line each; empty
// outside the lanes.
std::vector<std::string> hover_lines(const CurveTrack& track, const CurveLayout& layout, float x,
                                     float y);

// "+12.5°", "0°", "-3°": degrees with up to one decimal.
std::string format_degrees(double v);
// "1.5 s".
std::string format_seconds(double s);

// The inferred shift whose band covers frame f, -1 when none.
int shift_at(const CurveTrack& track, int f);

}  // namespace glance::curves
