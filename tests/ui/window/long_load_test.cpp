// Opening a long clip in the window (under Xvfb): the load runs on the session's worker while
// the window keeps drawing and taking keys on the scene it shows, the load bar shows the
// progress, the new scene comes in whole at the end, and Esc cancels a load.

#include <FL/Fl.H>
#include <gtest/gtest.h>

#include "tests/app/recording_dialogs.h"
#include "tests/ui/scene/scene_test_paths.h"
#include "tests/ui/window/event_wait.h"
#include "ui/window/main_window.h"
#include "ui/window/theme.h"

namespace glance::ui {
namespace {

const std::string kMocap = std::string(GLANCE_SHARED_DIR) + "/mocap/";

// 100,000 frames of CMU 135_06 repeated (about 77 MB), made once for these tests.
const std::string& long_clip() {
  static const std::string path = [] {
    const std::string p = test::temp_dir("long_load") + "/long.amc";
    EXPECT_EQ(test::run("python3 '" + std::string(GLANCE_SOURCE_DIR) +
                        "/tests/scale/make_long_clip.py' '" + kMocap +
                        "135_06-martialArts.amc' 100000 '" + p + "'"),
              0);
    return p;
  }();
  return path;
}

class LongLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    theme::apply();
    ASSERT_TRUE(model.open_files({test::demo_asf(), test::demo_amc(), test::demo_env()}));
    win = std::make_unique<MainWindow>(1280 + 300, 720 + 94, model);
    win->show();
    test::wait_until([&] { return win->viewport()->draw_count() > 0; });
    ASSERT_GT(win->viewport()->draw_count(), 0);
  }
  void TearDown() override {
    win->hide();
    win.reset();
    Fl::wait(0.0);
  }
  // The right arrow, as FLTK delivers a key press to the window.
  void press_right() {
    Fl::e_keysym = FL_Right;
    Fl::e_state = 0;
    Fl::e_text = const_cast<char*>("");
    Fl::e_length = 0;
    Fl::handle(FL_KEYBOARD, win.get());
  }

  test::RecordingDialogs rec;
  ViewerSession model{rec.make()};
  std::unique_ptr<MainWindow> win;
};

TEST_F(LongLoad, WindowKeepsHandlingEventsAndShowsProgress) {
  const std::string clip = long_clip();
  win->open_paths({kMocap + "135-martialArts.asf", clip});
  ASSERT_TRUE(model.loading());
  LoadBar* bar = win->load_bar();
  EXPECT_TRUE(bar->visible());
  long draws = win->viewport()->draw_count();
  int keys_taken = 0, redraws = 0, rising = 0;
  float shown = 0.0f;
  std::string label;
  while (model.loading()) {
    // The demo scene is still the document, whole: keys step its frames.
    ASSERT_EQ(model.document().frame_count(), 600);
    const int before = model.playback().frame();
    press_right();
    keys_taken += model.playback().frame() == before + 1;
    win->viewport()->redraw();
    Fl::wait(0.01);
    redraws += win->viewport()->draw_count() > draws;
    draws = win->viewport()->draw_count();
    if (bar->progress()->value() > shown) {
      ++rising;
      shown = bar->progress()->value();
      label = bar->progress()->label();
    }
  }
  // Many keys and redraws went through during the load, and the bar moved several times.
  EXPECT_GE(keys_taken, 10);
  EXPECT_GE(redraws, 10);
  EXPECT_GE(rising, 3);
  EXPECT_NE(label.find("Loading 135-martialArts.asf, long.amc  "), std::string::npos) << label;
  EXPECT_NE(label.find('%'), std::string::npos) << label;
  // The load bar goes once the scene is in: the whole clip, from frame 0.
  test::wait_until([&] { return !bar->visible(); });
  EXPECT_FALSE(bar->visible());
  EXPECT_EQ(model.document().frame_count(), 100000);
  EXPECT_EQ(model.playback().frame(), 0);
  EXPECT_STREQ(win->label(), "Glance \xe2\x80\x94 long.amc");
  EXPECT_NE(std::string(win->status_text()).find("Frame 1 / 100000"), std::string::npos)
      << win->status_text();
  EXPECT_TRUE(rec.alerts.empty());
}

TEST_F(LongLoad, EscapeCancelsAndTheSceneStays) {
  win->open_paths({kMocap + "135-martialArts.asf", long_clip()});
  ASSERT_TRUE(win->load_bar()->visible());
  Fl::wait(0.05);
  Fl::e_keysym = FL_Escape;
  Fl::e_text = const_cast<char*>("\x1b");
  Fl::e_length = 1;
  Fl::handle(FL_SHORTCUT, win.get());
  test::wait_until([&] { return !win->load_bar()->visible(); });
  EXPECT_FALSE(win->load_bar()->visible());
  EXPECT_FALSE(model.loading());
  EXPECT_TRUE(win->shown());  // Esc cancelled the load, it did not close the window
  EXPECT_EQ(model.document().frame_count(), 600);
  EXPECT_STREQ(win->label(), "Glance \xe2\x80\x94 stick-swing.amc");
  EXPECT_TRUE(rec.alerts.empty());
}

}  // namespace
}  // namespace glance::ui
