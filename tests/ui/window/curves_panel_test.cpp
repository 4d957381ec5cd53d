// The curves panel in the main window (under Xvfb): it shows under the viewport and toggles
// from View; a click seeks; its marker follows playback; its bars are the gaze track's; after
// Gaze > Infer From Motion it shades the detected shifts.

#include <FL/Fl.H>
#include <gtest/gtest.h>

#include "core/evaluate/augment.h"
#include "tests/app/recording_dialogs.h"
#include "tests/ui/scene/scene_test_paths.h"
#include "tests/ui/window/event_wait.h"
#include "ui/curves/curve_panel_draw.h"
#include "ui/window/main_window.h"
#include "ui/window/theme.h"

namespace glance::ui {
namespace {

class CurvesWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    theme::apply();
    Fl::visible_focus(0);
    ASSERT_TRUE(model.open_files({test::demo_asf(), test::demo_amc(), test::demo_env()}));
    win = std::make_unique<MainWindow>(1280 + 300, 720 + 94 + MainWindow::kCurvesSpace, model);
    win->show();
    panel = win->curves_panel();
    // Until the panel has its track and has drawn it.
    test::wait_until([&] { return model.curves().tracks_taken() > 0 && panel->draw_count() > 0; });
    ASSERT_EQ(panel->gl_error(), "");
    ASSERT_EQ(model.curves().track().frame_count, 600);
    drawn();
  }
  void TearDown() override {
    if (win) win->hide();
    win.reset();
    Fl::wait(0.0);
  }
  // Lets the panel draw again; returns what it drew.
  const render::PanelDrawList& drawn() {
    const long before = panel->draw_count();
    panel->redraw();
    test::wait_until([&] { return panel->draw_count() != before; });
    EXPECT_GT(panel->draw_count(), before);
    return panel->last_draw_list();
  }
  void mouse(int event, int x, int y, int button = FL_LEFT_MOUSE) {
    Fl::e_keysym = FL_Button + button;
    Fl::e_state = 0;
    Fl::e_x = x;
    Fl::e_y = y;
    panel->handle(event);
  }
  // The x of the current-frame marker the panel drew last (-1 when none).
  float marker_x() {
    for (const render::PanelLine& l : panel->last_draw_list().overlay.lines)
      if (l.color == curves::colors::marker && l.width == curves::kMarkerWidth && l.a.x == l.b.x)
        return l.a.x;
    return -1;
  }

  test::RecordingDialogs rec;
  ViewerSession model{rec.make()};
  std::unique_ptr<MainWindow> win;
  CurvesPanel* panel = nullptr;
};

TEST_F(CurvesWindow, DockedUnderTheViewportAndToggledFromView) {
  EXPECT_EQ(panel->y(), win->viewport()->y() + win->viewport()->h() + SplitView::kBarHeight);
  EXPECT_EQ(panel->w(), win->viewport()->w());
  EXPECT_EQ(panel->h(), MainWindow::kCurvesHeight);
  EXPECT_EQ(win->viewport()->h(), 720);
  ASSERT_TRUE(win->pick("View/Curves panel"));
  EXPECT_FALSE(panel->visible());
  EXPECT_EQ(win->viewport()->h(), 720 + MainWindow::kCurvesSpace);
  ASSERT_TRUE(win->pick("View/Curves panel"));
  EXPECT_TRUE(panel->visible());
  EXPECT_EQ(win->viewport()->h(), 720);
  // The split's bar moves it: the panel grows as the bar goes up.
  win->split()->set_bottom_height(300);
  EXPECT_EQ(panel->h(), 300);
  EXPECT_EQ(win->viewport()->h(), 720 + MainWindow::kCurvesHeight - 300);
}

TEST_F(CurvesWindow, AClickSeeksAndTheMarkerFollowsPlayback) {
  const curves::CurveLayout& layout = panel->layout();
  const int x = static_cast<int>(layout.x_of_frame(300));
  const int y = static_cast<int>(0.5f * (layout.lanes[0].top + layout.lanes[0].bottom));
  mouse(FL_PUSH, x, y);
  mouse(FL_RELEASE, x, y);
  const int f = model.playback().frame();
  EXPECT_NEAR(f, 300, 1);
  EXPECT_NE(std::string(win->status_text()).find("Frame " + std::to_string(f + 1) + " / 600"),
            std::string::npos)
      << win->status_text();
  drawn();
  EXPECT_NEAR(marker_x(), layout.x_of_frame(f), 0.01);
  // A drag scrubs.
  mouse(FL_PUSH, x, y);
  mouse(FL_DRAG, static_cast<int>(layout.x_of_frame(450)), y);
  EXPECT_NEAR(model.playback().frame(), 450, 1);
  mouse(FL_RELEASE, static_cast<int>(layout.x_of_frame(450)), y);

  // Playback: the marker moves with the frame.
  model.playback().set_frame(0);
  ASSERT_TRUE(win->pick("Playback/Play or Pause"));
  ASSERT_TRUE(model.playback().playing());
  for (int i = 0; i < 50; ++i) Fl::wait(0.01);
  ASSERT_TRUE(win->pick("Playback/Play or Pause"));
  const int played = model.playback().frame();
  EXPECT_GT(played, 10);
  drawn();
  EXPECT_NEAR(marker_x(), layout.x_of_frame(played), 0.01);
}

TEST_F(CurvesWindow, BarsAreTheGazeTracksFixations) {
  auto augmented = augment_scene(model.scene());
  ASSERT_TRUE(augmented.ok());
  const GazeTrack& g = augmented->front().track;
  const curves::CurveLayout& layout = panel->layout();
  const render::PanelDrawList& list = drawn();
  const curves::CurveTrack& track = model.curves().track();
  int bars = 0;
  for (std::size_t t = 0; t < track.targets.size(); ++t) {
    const int lane = layout.lane_of_target(static_cast<int>(t));
    ASSERT_GE(lane, 0);
    const curves::Lane& row = layout.lanes[static_cast<std::size_t>(lane)];
    // The bars drawn on this row, left to right, as frame spans.
    std::vector<curves::FrameSpan> drawn_spans;
    for (const render::PanelRect& r : list.base.rects) {
      if (r.color != track.targets[t].color || r.min.y <= row.top || r.max.y >= row.bottom ||
          r.min.x < layout.plot_left)
        continue;
      drawn_spans.push_back({static_cast<int>(std::lround(layout.frame_at(r.min.x) + 0.5)),
                             static_cast<int>(std::lround(layout.frame_at(r.max.x) - 0.5))});
    }
    std::vector<curves::FrameSpan> expected;
    for (int f = 0; f < g.frame_count; ++f) {
      if (g.state[f] != GazeState::fixated || g.target[f] != static_cast<int>(t)) continue;
      if (!expected.empty() && expected.back().last == f - 1)
        expected.back().last = f;
      else
        expected.push_back({f, f});
    }
    EXPECT_EQ(drawn_spans, expected) << track.targets[t].name;
    bars += static_cast<int>(expected.size());
  }
  EXPECT_GE(bars, 2);
}

TEST_F(CurvesWindow, InferFromMotionShadesTheDetectedShifts) {
  const std::string mocap = std::string(GLANCE_SHARED_DIR) + "/mocap/";
  ASSERT_TRUE(model.open_files({mocap + "07-walk.asf", mocap + "07_05-walk.amc"}));
  win->refresh();
  const auto wait_for = [&](auto done) { test::wait_until(done); };
  const auto bands = [&] {
    int n = 0;
    for (const render::PanelRect& r : drawn().base.rects)
      n += r.color == curves::colors::shift_band;
    return n;
  };
  // The walk's track, then with its gaze inferred, then undone.
  wait_for([&] { return model.curves().track().frame_count == model.scene().frame_count(); });
  EXPECT_FALSE(model.curves().track().inferred);
  EXPECT_EQ(bands(), 0);
  ASSERT_TRUE(win->pick("Gaze/Infer From Motion"));
  wait_for([&] { return model.curves().track().inferred; });
  const curves::CurveTrack& track = model.curves().track();
  ASSERT_TRUE(track.inferred);
  ASSERT_FALSE(track.shifts.empty());
  EXPECT_EQ(bands(), static_cast<int>(track.shifts.size()));
  EXPECT_GE(panel->layout().lane_of(curves::LaneKind::head_speed), 0);
  ASSERT_TRUE(win->pick("Edit/Undo"));
  wait_for([&] { return !model.curves().track().inferred; });
  EXPECT_FALSE(model.curves().track().inferred);
  EXPECT_EQ(bands(), 0);
}

TEST_F(CurvesWindow, ASpanOnARowBecomesALookThatUndoes) {
  // Wait until the panel holds the track of the document as it is now.
  const auto settle = [&](long taken) {
    test::wait_until([&] { return model.curves().tracks_taken() != taken; });
    drawn();
  };
  const curves::CurveLayout& layout = panel->layout();
  const curves::CurveTrack& track = model.curves().track();
  int pot = -1;
  for (std::size_t t = 0; t < track.targets.size(); ++t)
    if (track.targets[t].name == "pot") pot = static_cast<int>(t);
  ASSERT_GE(pot, 0);
  const curves::Lane& row = layout.lanes[static_cast<std::size_t>(layout.lane_of_target(pot))];
  const int y = static_cast<int>(0.5f * (row.top + row.bottom));
  // Drag along the pot's row from frame 350 to frame 250, then choose the menu's look entry.
  mouse(FL_PUSH, static_cast<int>(layout.x_of_frame(350)), y);
  mouse(FL_DRAG, static_cast<int>(layout.x_of_frame(300)), y);
  mouse(FL_DRAG, static_cast<int>(layout.x_of_frame(250)), y);
  mouse(FL_RELEASE, static_cast<int>(layout.x_of_frame(250)), y);
  const curves::FrameSpan span = model.curves().control().state().selection;
  EXPECT_NEAR(span.first, 250, 1);
  EXPECT_NEAR(span.last, 350, 1);
  const auto items = panel->menu_at(400, y);
  ASSERT_FALSE(items.empty());
  ASSERT_EQ(items[0].kind, curves::PanelMenuItem::Kind::look_here);
  EXPECT_EQ(items[0].label.rfind("Look at pot here (frames ", 0), 0u) << items[0].label;
  const long taken = model.curves().tracks_taken();
  panel->choose(items[0]);
  // One edit: the directive, with the AMC numbers of the span's frames.
  const auto& directives = model.document().state().environment.directives;
  ASSERT_EQ(directives.size(), 1u);
  EXPECT_EQ(directives[0].kind, DirectiveKind::look);
  EXPECT_EQ(directives[0].name, "pot");
  EXPECT_EQ(directives[0].first, model.scene().frame_numbers()[span.first]);
  EXPECT_EQ(directives[0].last, model.scene().frame_numbers()[span.last]);
  EXPECT_TRUE(model.document().environment_modified());
  EXPECT_EQ(model.document().undo_label(), "Look at pot");
  EXPECT_EQ(model.curves().control().state().selection_row, -1);
  settle(taken);
  // The curves show it: hatching on the pot's row, and the pot fixated within the span once the
  // shift into it is done (the viewer's default, the natural model).
  ASSERT_EQ(model.curves().track().targets[pot].look, (std::vector<curves::FrameSpan>{span}));
  int hatch = 0;
  for (const render::PanelLine& l : panel->last_draw_list().base.lines)
    hatch += l.a.x != l.b.x && l.a.y != l.b.y && std::min(l.a.y, l.b.y) >= row.top - 0.5f &&
             std::max(l.a.y, l.b.y) <= row.bottom + 0.5f;
  EXPECT_GT(hatch, 5);
  int fixated = 0;
  for (int f = span.first + 30; f <= span.last; ++f)
    fixated += model.curves().track().target[f] == pot;
  EXPECT_EQ(fixated, span.last - span.first - 29);
  // Undo takes it away again, in the document and in the curves.
  const long before_undo = model.curves().tracks_taken();
  ASSERT_TRUE(win->pick("Edit/Undo"));
  EXPECT_TRUE(model.document().state().environment.directives.empty());
  EXPECT_FALSE(model.document().environment_modified());
  settle(before_undo);
  EXPECT_TRUE(model.curves().track().targets[pot].look.empty());
}

// A parameter change redraws the curves with no other event: the debounce and the worker's
// run follow on their own (how soon is BM_CurvesAfterSliderMove135Natural's figure, not a
// bound a shared test machine could trip).
TEST_F(CurvesWindow, AParameterChangeRedrawsTheCurves) {
  const long before = model.curves().tracks_taken();
  const std::vector<double> yaw = model.curves().track().added_yaw;
  GazeParams p = model.params();
  p.model = GazeModel::thesis;
  p.k = 1.0;
  ASSERT_TRUE(model.set_params(p));
  win->refresh();
  test::wait_until([&] { return model.curves().tracks_taken() != before; }, 60.0, 0.005);
  ASSERT_GT(model.curves().tracks_taken(), before);
  EXPECT_NE(model.curves().track().added_yaw, yaw);
}

}  // namespace
}  // namespace glance::ui
