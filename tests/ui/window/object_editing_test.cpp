// Editing objects in the real main window (under Xvfb) with real FLTK events: mouse pushes,
// drags and releases and key presses go through Fl::handle() to the window, exactly as the
// X event loop delivers them, and the document, the panel, the timeline and the drawn list are
// checked afterwards.

#include <cstring>
#include <fstream>

#include <FL/Fl.H>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/io/environment_reader.h"
#include "core/io/environment_writer.h"
#include "tests/app/recording_dialogs.h"
#include "tests/ui/scene/scene_test_paths.h"
#include "tests/ui/window/event_wait.h"
#include "ui/scene/scene_draw.h"
#include "ui/window/event_recording.h"
#include "ui/window/main_window.h"
#include "ui/window/theme.h"

namespace glance::ui {
namespace {

class Editor : public ::testing::Test {
 protected:
  void SetUp() override {
    theme::apply();
    Fl::visible_focus(0);
    dir = test::temp_dir("editor_window");
    env_path = dir + "/objects.environment";
    std::ofstream(env_path) << "# objects for the editor test\n"
                               "1 lamp -26 34 42 3\n";
    ASSERT_TRUE(model.open_files({test::demo_asf(), test::demo_amc(), env_path}));
    win = std::make_unique<MainWindow>(1280 + 300, 720 + 94, model);
    // The character and the lamp in view.
    model.view_state().camera.frame({-40.0f, 0.0f, -30.0f}, {40.0f, 60.0f, 60.0f},
                                    win->viewport()->aspect());
    win->show();
    test::wait_until([&] { return win->viewport()->draw_count() > 0; });
    ASSERT_GT(win->viewport()->draw_count(), 0);
  }
  void TearDown() override {
    if (win) win->hide();
    win.reset();
    Fl::wait(0.0);
  }

  // One left-button mouse event at viewport pixel (x, y) with `state` modifiers, through
  // Fl::handle (as glance --benchmark-drag replays them).
  void mouse(int event, int x, int y, int state = 0) {
    replay_event(*win, {event, x, y, state, model.playback().frame()});
  }
  // A press, a drag through `steps` points to (x1, y1), and a release.
  void drag(int x0, int y0, int x1, int y1, int state, int steps = 12) {
    mouse(FL_PUSH, x0, y0, state);
    for (int i = 1; i <= steps; ++i)
      mouse(FL_DRAG, x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps, state);
    mouse(FL_RELEASE, x1, y1, state);
  }
  void click(int x, int y) {
    mouse(FL_PUSH, x, y);
    mouse(FL_RELEASE, x, y);
  }
  // A key press as X delivers it: to the focus, then as a shortcut to the menus.
  void key(int keysym, const char* text, int state = 0) {
    Fl::focus(win->viewport());  // as after a click in the viewport
    Fl::e_keysym = keysym;
    Fl::e_original_keysym = keysym;
    Fl::e_state = state;
    Fl::e_text = const_cast<char*>(text);
    Fl::e_length = static_cast<int>(std::strlen(text));
    Fl::handle(FL_KEYBOARD, win.get());
    Fl::e_text = const_cast<char*>("");
    Fl::e_length = 0;
  }
  void settle() {
    for (int i = 0; i < 5; ++i) Fl::wait(0.01);
  }
  // Viewport pixel where world point p is drawn.
  glm::ivec2 pixel_of(const glm::dvec3& p) {
    const render::OrbitCamera& cam = model.view_state().camera;
    const glm::vec4 clip =
        cam.projection(win->viewport()->aspect()) * cam.view() * glm::vec4(glm::vec3(p), 1.0f);
    const glm::vec2 ndc(clip.x / clip.w, clip.y / clip.w);
    return {static_cast<int>((ndc.x * 0.5f + 0.5f) * win->viewport()->w()),
            static_cast<int>((0.5f - ndc.y * 0.5f) * win->viewport()->h())};
  }
  const Environment& env() const { return model.document().state().environment; }
  ObjectEditor& ed() { return model.editor(); }

  test::RecordingDialogs rec;
  ViewerSession model{rec.make()};
  std::unique_ptr<MainWindow> win;
  std::string dir, env_path;
};

TEST_F(Editor, ClickSelectsAnObjectAndThePanelShowsIt) {
  const glm::ivec2 at = pixel_of({-26.0, 34.0, 42.0});
  ASSERT_TRUE(at.x > 0 && at.y > 0 && at.x < win->viewport()->w() && at.y < win->viewport()->h())
      << at.x << " " << at.y;
  click(at.x, at.y);
  ASSERT_EQ(ed().selected(), 0);
  settle();
  EXPECT_STREQ(win->object_panel()->name_input()->value(), "lamp");
  EXPECT_EQ(win->object_panel()->position_input(0)->value(), -26.0);
  EXPECT_EQ(win->object_panel()->position_input(1)->value(), 34.0);
  EXPECT_EQ(win->object_panel()->size_input()->value(), 3.0);
  EXPECT_NE(std::string(win->object_panel()->kind_box()->label()).find("static"),
            std::string::npos);
  // It is drawn with the selection rings.
  int rings = 0;
  for (const auto& l : win->viewport()->last_draw_list().lines)
    rings += l.color == scene::colors::selected;
  win->viewport()->build_draw_list();
  for (const auto& l : win->viewport()->last_draw_list().lines)
    rings += l.color == scene::colors::selected;
  EXPECT_GT(rings, 0);
  // A click on empty sky clears the selection.
  click(5, 5);
  EXPECT_EQ(ed().selected(), -1);
}

TEST_F(Editor, CtrlDragMovesTheObjectInThePlaneFacingTheCamera) {
  const glm::dvec3 start(-26.0, 34.0, 42.0);
  const glm::ivec2 a = pixel_of(start);
  const glm::ivec2 b = a + glm::ivec2(120, -60);
  model.playback().set_frame(0);
  drag(a.x, a.y, b.x, b.y, FL_CTRL);
  ASSERT_EQ(ed().selected(), 0);
  // Expected: the grab point's ray-plane offset carried to the ray at the release pixel.
  const render::OrbitCamera& cam = model.view_state().camera;
  const glm::dvec3 normal = glm::normalize(glm::dvec3(cam.target) - glm::dvec3(cam.eye_position()));
  const auto hit0 = render::ray_plane(win->viewport()->ray_at(a.x, a.y), start, normal);
  const auto hit1 = render::ray_plane(win->viewport()->ray_at(b.x, b.y), start, normal);
  ASSERT_TRUE(hit0 && hit1);
  const glm::dvec3 expected = *hit1 + (start - *hit0);
  ASSERT_EQ(env().objects[0].keys.size(), 1u);  // moved at its own key's frame: still static
  const glm::dvec3 got = env().objects[0].keys[0].position;
  EXPECT_NEAR(got.x, expected.x, 1e-9);
  EXPECT_NEAR(got.y, expected.y, 1e-9);
  EXPECT_NEAR(got.z, expected.z, 1e-9);
  EXPECT_NEAR(glm::dot(got - start, normal), 0.0, 1e-9);  // stayed in the plane
  EXPECT_GT(glm::length(got - start), 5.0);
  // The whole drag is one undo step.
  EXPECT_EQ(model.document().undo_label(), "Move Object");
  key('z', "z", FL_CTRL);
  EXPECT_EQ(env().objects[0].keys[0].position, start);
  EXPECT_FALSE(model.document().can_undo());
  key('y', "y", FL_CTRL);  // Ctrl+Y redoes
  EXPECT_EQ(env().objects[0].keys[0].position, got);
}

TEST_F(Editor, CtrlShiftDragMovesAlongTheGroundAndAPlainDragOrbits) {
  const glm::dvec3 start(-26.0, 34.0, 42.0);
  const glm::ivec2 a = pixel_of(start);
  const float yaw = model.view_state().camera.yaw;
  drag(a.x, a.y, a.x + 80, a.y + 40, FL_CTRL | FL_SHIFT);
  const glm::dvec3 got = env().objects[0].keys[0].position;
  EXPECT_EQ(got.y, start.y);  // the height stays
  const auto hit0 = render::ray_plane(win->viewport()->ray_at(a.x, a.y), start, {0, 1, 0});
  const auto hit1 =
      render::ray_plane(win->viewport()->ray_at(a.x + 80, a.y + 40), start, {0, 1, 0});
  ASSERT_TRUE(hit0 && hit1);
  EXPECT_NEAR(got.x, hit1->x + start.x - hit0->x, 1e-9);
  EXPECT_NEAR(got.z, hit1->z + start.z - hit0->z, 1e-9);
  EXPECT_EQ(model.view_state().camera.yaw, yaw);  // no orbit while moving
  // Without Ctrl the same drag orbits and the object stays.
  const glm::ivec2 b = pixel_of(got);
  drag(b.x, b.y, b.x + 80, b.y, 0);
  EXPECT_NE(model.view_state().camera.yaw, yaw);
  EXPECT_EQ(env().objects[0].keys[0].position, got);
}

TEST_F(Editor, KeyAAddsAnObjectOnTheGroundUnderTheMouse) {
  // A point on the ground in front of the character.
  const glm::ivec2 at = pixel_of({30.0, 0.0, 30.0});
  mouse(FL_MOVE, at.x, at.y);
  key('a', "a");
  ASSERT_EQ(env().objects.size(), 2u);
  const EnvironmentObject& made = env().objects[1];
  EXPECT_EQ(made.name, "object1");
  EXPECT_EQ(ed().selected(), 1);
  const double r = made.keys[0].radius;
  EXPECT_GT(r, 0.0);
  // Resting on the ground where the ray under the mouse meets it.
  const auto t = render::ray_ground(win->viewport()->ray_at(at.x, at.y));
  ASSERT_TRUE(t);
  const glm::dvec3 ground = win->viewport()->ray_at(at.x, at.y).at(*t);
  EXPECT_NEAR(made.keys[0].position.x, ground.x, 1e-9);
  EXPECT_NEAR(made.keys[0].position.y, r, 1e-9);
  EXPECT_NEAR(made.keys[0].position.z, ground.z, 1e-9);
  // Delete removes it; Ctrl+Z brings it back.
  key(FL_Delete, "");
  EXPECT_EQ(env().objects.size(), 1u);
  key('z', "z", FL_CTRL);
  EXPECT_EQ(env().objects.size(), 2u);
}

TEST_F(Editor, AutoKeyTicksAndTheKeyShortcuts) {
  ed().select(0);
  // Moving at frame 200 keys the static lamp; the timeline shows its keys.
  model.playback().set_frame(200);
  const glm::ivec2 a = pixel_of({-26.0, 34.0, 42.0});
  drag(a.x, a.y, a.x + 50, a.y, FL_CTRL);
  settle();
  const std::vector<int> keys = win->timeline()->key_ticks();
  EXPECT_EQ(keys, (std::vector<int>{0, 200, 599}));
  EXPECT_LT(win->timeline()->tick_x(0), win->timeline()->tick_x(200));
  EXPECT_LT(win->timeline()->tick_x(200), win->timeline()->tick_x(599));
  EXPECT_EQ(win->object_panel()->key_list()->size(), 3);
  // ',' and '.' go to the previous and next key.
  model.playback().set_frame(100);
  key('.', ".");
  EXPECT_EQ(model.playback().frame(), 200);
  key('.', ".");
  EXPECT_EQ(model.playback().frame(), 599);
  key(',', ",");
  key(',', ",");
  EXPECT_EQ(model.playback().frame(), 0);
  // Delete Key on frame 200 (from the menu).
  model.playback().set_frame(200);
  ASSERT_TRUE(win->pick("Edit/Delete Key"));
  settle();
  EXPECT_EQ(win->timeline()->key_ticks(), (std::vector<int>{0, 599}));
}

TEST_F(Editor, AttachToBoneByClickingTheBone) {
  ed().select(0);
  ASSERT_TRUE(win->pick("Edit/Attach to Bone..."));
  EXPECT_TRUE(win->viewport()->picking_bone());
  EXPECT_NE(std::string(win->status_text()).find("Click the bone"), std::string::npos);
  // The middle of the head bone, as drawn on this frame.
  const scene::FrameView& v = model.frames().view(0);
  const int head = model.scene().characters[0].skeleton.find("head");
  const glm::ivec2 at = pixel_of(0.5 * (v.pose.start[head] + v.pose.end[head]));
  const glm::dvec3 before = model.scene().objects.frame(0).position[0];
  click(at.x, at.y);
  EXPECT_FALSE(win->viewport()->picking_bone());
  ASSERT_TRUE(env().objects[0].attached());
  EXPECT_EQ(env().objects[0].attachment->bone, "head");
  const glm::dvec3 after = model.scene().objects.frame(0).position[0];
  EXPECT_NEAR(glm::length(after - before), 0.0, 1e-9);  // kept where it was
  settle();
  EXPECT_EQ(win->object_panel()->bone_choice()->value(), head + 1);
  // Detach from the panel's list: "(keyed)".
  win->object_panel()->bone_choice()->value(0);
  win->object_panel()->bone_choice()->do_callback();
  EXPECT_FALSE(env().objects[0].attached());
  EXPECT_EQ(env().objects[0].keys.size(), 1u);
}

TEST_F(Editor, CtrlSSavesTheEnvironmentAndItReadsBack) {
  const glm::ivec2 a = pixel_of({-26.0, 34.0, 42.0});
  drag(a.x, a.y, a.x + 40, a.y - 30, FL_CTRL);
  const glm::dvec3 moved = env().objects[0].keys[0].position;
  rec.answer = true;
  key('s', "s", FL_CTRL);
  ASSERT_EQ(rec.questions.size(), 1u);  // replacing the file it was loaded from asks once
  EXPECT_FALSE(model.document().environment_modified());
  auto back = load_environment(env_path);
  ASSERT_TRUE(back) << back.error().str();
  ASSERT_EQ(back->objects.size(), 1u);
  EXPECT_EQ(back->objects[0].keys[0].position, moved);
  EXPECT_EQ(back->header, "# objects for the editor test\n");
  // Saving again does not ask.
  drag(a.x + 40, a.y - 30, a.x, a.y, FL_CTRL);
  key('s', "s", FL_CTRL);
  EXPECT_EQ(rec.questions.size(), 1u);
  // Reloading the saved file gives the document that was saved.
  const std::string saved = format_environment(env());
  ASSERT_TRUE(model.open_files({env_path}));
  EXPECT_EQ(format_environment(env()), saved);
  EXPECT_FALSE(model.document().environment_modified());
}

TEST_F(Editor, UndoAndRedoChainsThroughTheKeyboard) {
  const std::string loaded = format_environment(env());
  // Five edits by mouse and keys: add, move it, move the lamp, key at another frame, delete.
  const glm::ivec2 ground = pixel_of({30.0, 0.0, 30.0});
  mouse(FL_MOVE, ground.x, ground.y);
  key('a', "a");
  const glm::ivec2 made = pixel_of(env().objects[1].keys[0].position);
  drag(made.x, made.y, made.x + 30, made.y - 20, FL_CTRL);
  const glm::ivec2 lamp = pixel_of({-26.0, 34.0, 42.0});
  drag(lamp.x, lamp.y, lamp.x - 25, lamp.y + 10, FL_CTRL);
  model.playback().set_frame(300);
  key('k', "k");
  key(FL_Delete, "");
  ASSERT_EQ(env().objects.size(), 1u);
  const std::string edited = format_environment(env());
  int undone = 0;
  while (model.document().can_undo()) {
    key('z', "z", FL_CTRL);
    ++undone;
  }
  EXPECT_EQ(undone, 5);
  EXPECT_EQ(format_environment(env()), loaded);
  EXPECT_FALSE(model.document().environment_modified());
  // Redo by Ctrl+Shift+Z and Ctrl+Y in turn.
  for (int i = 0; i < 5; ++i)
    key(i % 2 ? 'y' : 'z', i % 2 ? "y" : "Z", i % 2 ? FL_CTRL : FL_CTRL | FL_SHIFT);
  EXPECT_FALSE(model.document().can_redo());
  EXPECT_EQ(format_environment(env()), edited);
}

TEST_F(Editor, RenameFromTheMenuAsksForTheName) {
  ed().select(0);
  rec.next_text = "streetlight";
  ASSERT_TRUE(win->pick("Edit/Rename Object..."));
  EXPECT_EQ(env().objects[0].name, "streetlight");
  settle();
  EXPECT_STREQ(win->object_panel()->name_input()->value(), "streetlight");
}

}  // namespace
}  // namespace glance::ui

namespace glance::ui {
namespace {

TEST(EventRecording, ReadsWhatItWritesAndNamesBadLines) {
  const std::vector<RecordedEvent> events = {{FL_PUSH, 10, 20, FL_CTRL, 42},
                                             {FL_DRAG, 11, 19, FL_CTRL | FL_SHIFT, 42},
                                             {FL_RELEASE, 12, 18, 0, 43},
                                             {FL_MOVE, -3, 7, FL_ALT, 43}};
  std::string text = "# a drag\n";
  int shown = -1;
  for (const RecordedEvent& e : events) {
    if (e.frame != shown) text += "frame " + std::to_string(shown = e.frame) + "\n";
    text += format_event(e) + "\n";
  }
  EXPECT_EQ(format_event(events[1]), "drag 11 19 ctrl shift");
  auto rec = parse_event_recording(text, "drag.events");
  ASSERT_TRUE(rec) << rec.error().str();
  ASSERT_EQ(rec->events.size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(rec->events[i].event, events[i].event);
    EXPECT_EQ(rec->events[i].x, events[i].x);
    EXPECT_EQ(rec->events[i].y, events[i].y);
    EXPECT_EQ(rec->events[i].state, events[i].state);
    EXPECT_EQ(rec->events[i].frame, events[i].frame);
  }
  auto bad = parse_event_recording("frame 1\npush 1 2\nwiggle 3 4\n", "drag.events");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().str(),
            "drag.events:3: unknown event 'wiggle' (expected push, drag, release, move or frame)");
  EXPECT_EQ(parse_event_recording("push 1\n", "d").error().str(),
            "d:1: expected 'push <x> <y> [ctrl] [shift] [alt]'");
  EXPECT_EQ(parse_event_recording("push 1 2 meta\n", "d").error().str(),
            "d:1: unknown modifier 'meta'");
  EXPECT_EQ(parse_event_recording("frame -1\n", "d").error().str(),
            "d:1: expected 'frame <n>' with n >= 0");
}

}  // namespace
}  // namespace glance::ui

namespace glance::ui {
namespace {

TEST(WarningsLog, TheStatusBarCountsThemAndTheLogListsThemWithFileAndLine) {
  theme::apply();
  const std::string dir = test::temp_dir("warnings_log");
  std::string amc = test::slurp(test::demo("still.amc"));
  const std::size_t last = amc.rfind("\n720\n");
  ASSERT_NE(last, std::string::npos);
  amc.resize(amc.find('\n', amc.find("root", last)) + 1);  // frame 720: the root only
  std::ofstream(dir + "/cut.amc") << amc;
  test::RecordingDialogs rec;
  ViewerSession model(rec.make());
  ASSERT_TRUE(model.open_files({test::demo_asf(), dir + "/cut.amc"}));
  const std::size_t n = model.warnings().size();
  ASSERT_GT(n, 20u);
  EXPECT_EQ(model.warnings()[0].rfind(dir + "/cut.amc:", 0), 0u) << model.warnings()[0];
  MainWindow win(1280 + 300, 720 + 94, model);
  win.show();
  for (int i = 0; i < 50; ++i) Fl::wait(0.01);
  EXPECT_NE(std::string(win.status_text()).find(std::to_string(n) + " warnings (View > Warnings)"),
            std::string::npos)
      << win.status_text();
  ASSERT_TRUE(win.pick("View/Warnings..."));
  ASSERT_NE(win.warnings_window(), nullptr);
  ASSERT_EQ(win.warnings_window()->list()->size(), static_cast<int>(n));
  for (int i = 1; i <= static_cast<int>(n); ++i)
    EXPECT_EQ(win.warnings_window()->list()->text(i), model.warnings()[i - 1]);
  EXPECT_TRUE(win.warnings_window()->shown());
  // A clean file: no badge.
  ASSERT_TRUE(model.open_files({test::demo_amc()}));
  win.refresh();
  EXPECT_EQ(std::string(win.status_text()).find("warning"), std::string::npos);
  win.hide();
}

}  // namespace
}  // namespace glance::ui
