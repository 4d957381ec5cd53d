// The main window in-process (under Xvfb): widgets driven through their API, callbacks
// fired as FLTK would, and the model and the drawn DrawList checked afterwards.

#include <chrono>
#include <cmath>
#include <fstream>

#include <FL/Fl.H>
#include <FL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/gaze/natural/natural_params.h"
#include "core/gaze/thesis_params.h"
#include "tests/app/recording_dialogs.h"
#include "tests/ui/scene/scene_test_paths.h"
#include "tests/ui/window/event_wait.h"
#include "ui/scene/scene_draw.h"
#include "ui/window/main_window.h"
#include "ui/window/theme.h"

namespace glance::ui {
namespace {

using test::demo;
using test::demo_amc;
using test::demo_asf;
using test::demo_env;

// The thesis rows the panel shows: the table's rows with a slider (the frame rate has none).
int thesis_slider_count() {
  int n = 0;
  for (const ThesisParamInfo& info : thesis_param_table()) n += info.slider;
  return n;
}

class Window : public ::testing::Test {
 protected:
  void SetUp() override {
    theme::apply();
    Fl::visible_focus(0);
    ASSERT_TRUE(model.open_files({demo_asf(), demo_amc(), demo_env()}));
    win = std::make_unique<MainWindow>(1280 + 300, 720 + 94, model);
    model.view_state().reset_camera(model.frames(), win->viewport()->aspect());
    win->show();
    // Until the viewport's GL context exists and it has drawn once.
    test::wait_until([&] { return win->viewport()->draw_count() > 0; });
    ASSERT_EQ(win->viewport()->gl_error(), "");
    ASSERT_GT(win->viewport()->draw_count(), 0);
  }
  void TearDown() override {
    if (win) win->hide();
    win.reset();
    Fl::wait(0.0);
  }
  // Runs the event loop until the load the window started (menu, drop) has ended.
  void wait_for_load() {
    test::wait_until([&] { return !model.loading() && !win->load_bar()->visible(); });
    ASSERT_FALSE(model.loading());
  }
  // Lets FLTK redraw what changed; returns the list the viewport drew.
  const render::DrawList& drawn() {
    const long before = win->viewport()->draw_count();
    win->viewport()->redraw();
    test::wait_until([&] { return win->viewport()->draw_count() != before; });
    EXPECT_GT(win->viewport()->draw_count(), before);
    return win->viewport()->last_draw_list();
  }
  std::vector<render::DrawLine> lines_of(const glm::vec4& color) {
    std::vector<render::DrawLine> out;
    for (const auto& l : drawn().lines)
      if (l.color == color) out.push_back(l);
    return out;
  }
  // Moves the timeline slider to the first frame where the character fixates something.
  int go_to_fixated_frame() {
    for (int f = 0; f < model.playback().frame_count(); ++f) {
      model.playback().set_frame(f);
      if (model.view().gaze.fixated) {
        Fl_Slider* s = win->timeline()->frame_slider();
        s->value(f);
        s->do_callback();
        return f;
      }
    }
    return -1;
  }

  test::RecordingDialogs rec;
  ViewerSession model{rec.make()};
  std::unique_ptr<MainWindow> win;
};

TEST_F(Window, TitleAndStatusShowTheScene) {
  EXPECT_STREQ(win->label(), "Glance \xe2\x80\x94 stick-swing.amc");
  EXPECT_NE(std::string(win->status_text()).find("Frame 1 / 600"), std::string::npos)
      << win->status_text();
  EXPECT_NE(win->viewport()->renderer().context_description().find("3."), std::string::npos);
}

TEST_F(Window, TimelineSliderSetsTheFrame) {
  Fl_Slider* s = win->timeline()->frame_slider();
  EXPECT_EQ(s->maximum(), 599.0);
  s->value(250);
  s->do_callback();
  EXPECT_EQ(model.playback().frame(), 250);
  EXPECT_NE(std::string(win->status_text()).find("Frame 251 / 600"), std::string::npos);
}

TEST_F(Window, HeadShareSliderTurnsTheDrawnHeadAtOnce) {
  ASSERT_GE(go_to_fixated_frame(), 0);
  const auto forward_before = lines_of(scene::colors::axis_forward);
  ASSERT_EQ(forward_before.size(), 1u);
  // k is the first parameter; move its slider to 1 as a drag would, then fire the callback.
  ASSERT_EQ(win->panel()->row(0).field, &GazeParams::k);
  ASSERT_EQ(win->panel()->row(0).label, "k  head share");
  Fl_Slider* k = win->panel()->slider(0);
  k->value(1.0);
  k->do_callback();
  EXPECT_EQ(model.params().k, 1.0);
  EXPECT_EQ(win->panel()->input(0)->value(), 1.0);
  EXPECT_TRUE(model.document().modified());
  // With k = 1 the drawn forward axis points straight at the fixation point (eq. 3.2).
  const auto forward = lines_of(scene::colors::axis_forward);
  ASSERT_EQ(forward.size(), 1u);
  EXPECT_GT(glm::distance(forward[0].b, forward_before[0].b), 1e-3f);
  const glm::vec3 axis = glm::normalize(forward[0].b - forward[0].a);
  const glm::vec3 to_target = glm::normalize(glm::vec3(model.view().gaze.fixation) - forward[0].a);
  EXPECT_GT(glm::dot(axis, to_target), std::cos(glm::radians(0.5f)));
}

TEST_F(Window, EditMenuUndoesAndRedoesASliderChange) {
  ASSERT_GE(go_to_fixated_frame(), 0);
  const auto forward_before = lines_of(scene::colors::axis_forward);
  Fl_Slider* k = win->panel()->slider(0);
  k->value(1.0);
  k->do_callback();
  ASSERT_EQ(model.params().k, 1.0);
  const auto forward_turned = lines_of(scene::colors::axis_forward);

  ASSERT_TRUE(win->pick("Edit/Undo"));
  EXPECT_EQ(model.params().k, GazeParams{}.k);
  EXPECT_EQ(k->value(), GazeParams{}.k);  // the panel shows the undone value
  EXPECT_FALSE(model.document().modified());
  ASSERT_EQ(lines_of(scene::colors::axis_forward).size(), 1u);
  EXPECT_EQ(lines_of(scene::colors::axis_forward)[0].b, forward_before[0].b);

  ASSERT_TRUE(win->pick("Edit/Redo"));
  EXPECT_EQ(model.params().k, 1.0);
  EXPECT_EQ(win->panel()->input(0)->value(), 1.0);
  EXPECT_EQ(lines_of(scene::colors::axis_forward)[0].b, forward_turned[0].b);
  EXPECT_TRUE(model.document().modified());
}

TEST_F(Window, ExportEntriesComeFromTheOutputList) {
  for (const OutputFormat& f : output_formats()) {
    const std::string path = std::string("&File/") + f.menu_label;
    EXPECT_NE(win->menu()->find_item(path.c_str()), nullptr) << path;
  }
}

TEST_F(Window, EyeLimitEntryClampsTheDrawnEyes) {
  ASSERT_GE(go_to_fixated_frame(), 0);
  // Typed into the numeric field: the eyes may not leave the head's forward axis.
  Fl_Value_Input* in = win->panel()->input(6);
  ASSERT_EQ(win->panel()->row(6).field, &GazeParams::eye_limit);
  in->value(0.0);
  in->do_callback();
  EXPECT_EQ(model.params().eye_limit, 0.0);
  EXPECT_EQ(win->panel()->slider(6)->value(), 0.0);
  const render::DrawList& list = drawn();
  const glm::vec3 forward(model.view().gaze.head_forward);
  ASSERT_EQ(list.eyes.size(), 2u);
  for (const auto& e : list.eyes) EXPECT_GT(glm::dot(e.gaze, forward), 1.0f - 1e-5f);
  // Reset brings back the defaults, in the widgets too.
  win->panel()->reset_button()->do_callback();
  EXPECT_EQ(model.params().eye_limit, GazeParams{}.eye_limit);
  EXPECT_EQ(win->panel()->slider(6)->value(), GazeParams{}.eye_limit);
}

TEST_F(Window, ThesisRowsAreTheTablesSliderRows) {
  ParamPanel* panel = win->panel();
  int i = 0;
  for (const ThesisParamInfo& info : thesis_param_table()) {
    if (!info.slider) {
      for (int j = 0; j < panel->row_count(); ++j) EXPECT_NE(panel->row(j).field, info.member);
      continue;
    }
    const ParamRow& r = panel->row(i);
    EXPECT_EQ(r.field, info.member) << info.flag;
    EXPECT_EQ(r.label, info.label);
    EXPECT_EQ(r.tooltip, info.tooltip);
    EXPECT_EQ(r.thesis_only, info.natural_ignores) << info.flag;
    EXPECT_EQ(panel->slider(i)->minimum(), info.slider_min) << info.flag;
    EXPECT_EQ(panel->slider(i)->maximum(), info.slider_max) << info.flag;
    EXPECT_EQ(panel->slider(i)->step(), info.slider_step) << info.flag;
    EXPECT_EQ(panel->slider(i)->value(), info.default_value) << info.flag;
    ++i;
  }
  EXPECT_EQ(i, 7);  // k, k1, k2, k3, both fields of view, the eye limit
}

TEST_F(Window, GazeInferFromMotionAddsVioletTargetsAndSwitchesToTheCapturedHead) {
  // The walk, with the demo's environment kept (a new motion keeps the loaded objects).
  const std::string mocap = std::string(GLANCE_SHARED_DIR) + "/mocap/";
  ASSERT_TRUE(model.open_files({mocap + "07-walk.asf", mocap + "07_05-walk.amc"}));
  win->refresh();
  const std::size_t before = model.scene().environment.objects.size();
  ASSERT_TRUE(win->pick("Gaze/Infer From Motion"));
  EXPECT_TRUE(rec.alerts.empty());
  ASSERT_GT(model.scene().environment.objects.size(), before);
  const EnvironmentObject& gaze1 = model.scene().environment.objects[before];
  ASSERT_EQ(gaze1.name, "gaze1");
  ASSERT_EQ(gaze1.keys.size(), 2u);
  EXPECT_EQ(model.params().natural.keep_head, 1.0);
  // On gaze1's last frame it is drawn, in the inferred targets' colour.
  model.playback().set_frame(model.scene().characters[0].motion.find_frame(gaze1.keys[1].frame));
  win->refresh();
  int violet = 0;
  for (const auto& s : drawn().spheres)
    violet += s.color == scene::colors::inferred || s.color == scene::colors::inferred_attended;
  EXPECT_EQ(violet, 1);
  ASSERT_TRUE(win->pick("Edit/Undo"));
  EXPECT_EQ(model.scene().environment.objects.size(), before);
}

TEST_F(Window, OpenFromTheMenuUsesTheChooserAndTheModel) {
  rec.next_file = demo("still.amc");
  ASSERT_TRUE(win->pick("File/Open Motion (AMC)..."));
  wait_for_load();
  EXPECT_EQ(rec.file_saves, std::vector<bool>{false});
  EXPECT_STREQ(win->label(), "Glance \xe2\x80\x94 still.amc");
  EXPECT_EQ(model.document().files().amc, demo("still.amc"));
  rec.next_file = demo("bee.environment");
  ASSERT_TRUE(win->pick("&File/Open &Environment..."));
  wait_for_load();
  EXPECT_EQ(model.document().files().environment, demo("bee.environment"));
  EXPECT_TRUE(rec.alerts.empty());
}

TEST_F(Window, BadFileFromTheMenuAlertsAndKeepsTheScene) {
  const std::string dir = test::temp_dir("menu_bad");
  rec.next_file = dir + "/broken.amc";
  std::ofstream(rec.next_file) << ":DEGREES\n1\nroot 0 0 zero 0 0 0\n";
  ASSERT_TRUE(win->pick("File/Open Motion (AMC)..."));
  wait_for_load();
  ASSERT_EQ(rec.alerts.size(), 1u);
  EXPECT_NE(rec.alerts[0].find("broken.amc"), std::string::npos) << rec.alerts[0];
  EXPECT_STREQ(win->label(), "Glance \xe2\x80\x94 stick-swing.amc");
  EXPECT_EQ(model.playback().frame_count(), 600);
  EXPECT_FALSE(drawn().bones.empty());
}

TEST_F(Window, ExportFromTheMenuWritesWhatGlanceCliWrites) {
  // Parameters set through the widgets, files written through the File menu.
  win->panel()->input(0)->value(0.9);
  win->panel()->input(0)->do_callback();
  win->panel()->slider(3)->value(2.0);  // k3
  win->panel()->slider(3)->do_callback();
  const std::string dir = test::temp_dir("menu_export");
  rec.next_file = dir + "/viewer.amc";
  ASSERT_TRUE(win->pick("File/Export Modified AMC..."));
  rec.next_file = dir + "/viewer.csv";
  ASSERT_TRUE(win->pick("File/Export Eye File..."));
  EXPECT_EQ(rec.file_saves, (std::vector<bool>{true, true}));
  EXPECT_TRUE(rec.alerts.empty());
  EXPECT_FALSE(model.document().modified());
  const std::string cmd = std::string(GLANCE_CLI) + " augment --asf '" + demo_asf() + "' --amc '" +
                          demo_amc() + "' --env '" + demo_env() + "' --k 0.9 --k3 2 --out-amc '" +
                          dir + "/cli.amc' --out-eyes '" + dir + "/cli.csv'";
  ASSERT_EQ(test::run(cmd), 0) << cmd;
  EXPECT_TRUE(test::slurp(dir + "/cli.amc") == test::slurp(dir + "/viewer.amc"));
  EXPECT_TRUE(test::slurp(dir + "/cli.csv") == test::slurp(dir + "/viewer.csv"));
  EXPECT_GT(test::slurp(dir + "/viewer.csv").size(), 600u * 24u);
}

TEST_F(Window, NaturalModelPanelDrivesTheExportLikeTheCli) {
  ParamPanel* panel = win->panel();
  ASSERT_EQ(panel->row_count(),
            thesis_slider_count() + static_cast<int>(natural_param_table().size()));
  panel->model_choice()->value(1);
  panel->model_choice()->do_callback();
  EXPECT_EQ(model.params().model, GazeModel::natural);
  // k and the eye limit are the thesis model's; the natural model greys them out.
  EXPECT_FALSE(panel->slider(0)->active());
  EXPECT_FALSE(panel->input(6)->active());
  EXPECT_TRUE(panel->slider(1)->active());  // k1 weighs attention in both models
  int alpha = -1, dwell = -1;
  for (int i = 0; i < panel->row_count(); ++i) {
    if (panel->row(i).natural == &NaturalParams::alpha_h) alpha = i;
    if (panel->row(i).natural == &NaturalParams::min_dwell) dwell = i;
  }
  ASSERT_GE(alpha, 0);
  ASSERT_GE(dwell, 0);
  EXPECT_TRUE(panel->slider(alpha)->active());
  panel->slider(alpha)->value(0.8);
  panel->slider(alpha)->do_callback();
  panel->input(dwell)->value(0.6);
  panel->input(dwell)->do_callback();
  EXPECT_EQ(model.params().natural.alpha_h, 0.8);
  EXPECT_EQ(model.params().natural.min_dwell, 0.6);

  const std::string dir = test::temp_dir("natural_export");
  rec.next_file = dir + "/viewer.amc";
  ASSERT_TRUE(win->pick("File/Export Modified AMC..."));
  rec.next_file = dir + "/viewer.csv";
  ASSERT_TRUE(win->pick("File/Export Eye File..."));
  ASSERT_TRUE(rec.alerts.empty()) << rec.alerts[0];
  const std::string cmd = std::string(GLANCE_CLI) + " augment --asf '" + demo_asf() + "' --amc '" +
                          demo_amc() + "' --env '" + demo_env() +
                          "' --model natural --alpha-h 0.8 --min-dwell 0.6 --out-amc '" + dir +
                          "/cli.amc' --out-eyes '" + dir + "/cli.csv'";
  ASSERT_EQ(test::run(cmd), 0) << cmd;
  EXPECT_TRUE(test::slurp(dir + "/cli.amc") == test::slurp(dir + "/viewer.amc"));
  EXPECT_TRUE(test::slurp(dir + "/cli.csv") == test::slurp(dir + "/viewer.csv"));

  // Reset keeps the model and restores its defaults.
  panel->reset_button()->do_callback();
  EXPECT_EQ(model.params().model, GazeModel::natural);
  EXPECT_EQ(model.params().natural.alpha_h, NaturalParams{}.alpha_h);
  EXPECT_EQ(panel->slider(alpha)->value(), NaturalParams{}.alpha_h);
}

TEST_F(Window, SceneFileShowsEveryCharacterAndExportsLikeTheCli) {
  rec.next_file = demo("rolling-spheres.scene");
  ASSERT_TRUE(win->pick("File/Open Scene (several characters)..."));
  wait_for_load();
  ASSERT_TRUE(rec.alerts.empty()) << rec.alerts[0];
  EXPECT_STREQ(win->label(), "Glance \xe2\x80\x94 rolling-spheres.scene");
  EXPECT_EQ(model.frames().count(), 5);
  EXPECT_EQ(drawn().eyes.size(), 10u);  // five characters, two eyes each
  win->panel()->slider(0)->value(0.7);
  win->panel()->slider(0)->do_callback();

  const std::string dir = test::temp_dir("scene_export");
  rec.next_file = dir + "/viewer/anything.amc";  // the folder of the chosen file receives them
  ASSERT_TRUE(win->pick("File/Export Modified AMC..."));
  ASSERT_TRUE(rec.alerts.empty()) << rec.alerts[0];
  const std::string cmd = std::string(GLANCE_CLI) + " augment --scene '" +
                          demo("rolling-spheres.scene") + "' --k 0.7 --out-dir '" + dir + "/cli'";
  ASSERT_EQ(test::run(cmd), 0) << cmd;
  for (const char* name : {"ana", "ben", "cleo", "dev", "eli"}) {
    for (const std::string suffix : {".amc", "-eyes.csv"}) {
      const std::string cli = test::slurp(dir + "/cli/" + name + suffix);
      ASSERT_GT(cli.size(), 100u) << name << suffix;
      EXPECT_TRUE(cli == test::slurp(dir + "/viewer/" + name + suffix)) << name << suffix;
    }
  }
  // Without character targets the export matches --no-character-targets.
  ASSERT_TRUE(win->pick("View/Characters look at each other (scenes)"));
  EXPECT_FALSE(model.document().state().character_targets);
  rec.next_file = dir + "/viewer2/x.csv";
  ASSERT_TRUE(win->pick("File/Export Eye File..."));
  const std::string cmd2 = std::string(GLANCE_CLI) + " augment --scene '" +
                           demo("rolling-spheres.scene") + "' --k 0.7 --no-character-targets" +
                           " --out-dir '" + dir + "/cli2'";
  ASSERT_EQ(test::run(cmd2), 0) << cmd2;
  for (const char* name : {"ana", "eli"})
    EXPECT_TRUE(test::slurp(dir + "/cli2/" + name + "-eyes.csv") ==
                test::slurp(dir + "/viewer2/" + name + "-eyes.csv"))
        << name;
  // Exporting again asks once before replacing the ten files.
  rec.answer = false;
  ASSERT_TRUE(win->pick("File/Export Eye File..."));
  EXPECT_EQ(rec.questions.size(), 1u);
}

TEST_F(Window, SceneParametersApplyToOneSelectedCharacter) {
  rec.next_file = demo("rolling-spheres.scene");
  ASSERT_TRUE(win->pick("File/Open Scene (several characters)..."));
  wait_for_load();
  Fl_Choice* who = win->panel()->character_choice();
  ASSERT_TRUE(who->active());
  ASSERT_EQ(who->size() - 1, 6);  // "all characters" and five names (size() counts the end)
  who->value(3);                  // cleo, the third character
  who->do_callback();
  EXPECT_EQ(model.selected_character(), 2);
  win->panel()->slider(0)->value(1.0);  // k for cleo only
  win->panel()->slider(0)->do_callback();
  EXPECT_EQ(model.params().k, 1.0);
  who->value(0);
  who->do_callback();
  EXPECT_EQ(model.params().k, GazeParams{}.k);  // the others keep theirs
  EXPECT_EQ(win->panel()->slider(0)->value(), GazeParams{}.k);

  const std::string dir = test::temp_dir("scene_select");
  rec.next_file = dir + "/viewer/x.amc";
  ASSERT_TRUE(win->pick("File/Export Modified AMC..."));
  ASSERT_TRUE(rec.alerts.empty()) << rec.alerts[0];
  const std::string cmd = std::string(GLANCE_CLI) + " augment --scene '" +
                          demo("rolling-spheres.scene") + "' --out-dir '" + dir + "/cli'";
  ASSERT_EQ(test::run(cmd), 0) << cmd;
  for (const char* name : {"ana", "ben", "dev", "eli"})
    EXPECT_TRUE(test::slurp(dir + "/cli/" + name + ".amc") ==
                test::slurp(dir + "/viewer/" + name + ".amc"))
        << name;
  EXPECT_FALSE(test::slurp(dir + "/cli/cleo.amc") == test::slurp(dir + "/viewer/cleo.amc"));
}

TEST_F(Window, ViewMenuTogglesLayers) {
  ASSERT_GE(go_to_fixated_frame(), 0);
  EXPECT_EQ(lines_of(scene::colors::gaze_ray).size(), 2u);
  ASSERT_TRUE(win->pick("View/Gaze rays"));
  EXPECT_FALSE(model.view_state().layers.gaze_rays);
  EXPECT_EQ(lines_of(scene::colors::gaze_ray).size(), 0u);
  const size_t bones = drawn().bones.size();
  ASSERT_TRUE(win->pick("View/Ghost of original motion"));
  EXPECT_TRUE(model.view_state().layers.ghost);
  // The ghost: the captured head where the gaze turned it.
  EXPECT_GT(drawn().bones.size(), bones);
  EXPECT_LT(drawn().bones.size(), bones + 5);
  ASSERT_TRUE(win->pick("View/Grid"));
  EXPECT_FALSE(drawn().show_grid);
  EXPECT_FALSE(win->pick("View/No such layer"));
}

TEST_F(Window, PlayFromThePlaybackMenuAdvancesInRealTime) {
  ASSERT_TRUE(win->pick("Playback/Play or Pause"));
  EXPECT_TRUE(model.playback().playing());
  const auto t0 = std::chrono::steady_clock::now();
  double s = 0;
  while (s < 0.5) {
    Fl::wait(0.01);
    s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  ASSERT_TRUE(win->pick("Playback/Play or Pause"));
  EXPECT_FALSE(model.playback().playing());
  // 120 frames per second of real time (a slow draw skips frames, it does not slow down).
  EXPECT_NEAR(model.playback().frame(), 120.0 * s, 20.0);
  EXPECT_NE(std::string(win->status_text()).find("paused"), std::string::npos);
  ASSERT_TRUE(win->pick("Playback/First frame"));
  EXPECT_EQ(model.playback().frame(), 0);
  ASSERT_TRUE(win->pick("Playback/Last frame"));
  EXPECT_EQ(model.playback().frame(), 599);
  ASSERT_TRUE(win->pick("Playback/Step forward"));
  EXPECT_EQ(model.playback().frame(), 0);  // loops by default
}

TEST_F(Window, MouseOrbitsAndWheelZooms) {
  Viewport* vp = win->viewport();
  const render::OrbitCamera before = model.view_state().camera;
  Fl::e_keysym = FL_Button + FL_LEFT_MOUSE;
  Fl::e_state = 0;
  Fl::e_x = 100;
  Fl::e_y = 100;
  vp->handle(FL_PUSH);
  Fl::e_x = 160;
  vp->handle(FL_DRAG);
  vp->handle(FL_RELEASE);
  EXPECT_NEAR(model.view_state().camera.yaw, before.yaw - 60 * 0.005f,
              1e-5f);  // 0.005 rad per pixel
  Fl::e_dy = -1;
  vp->handle(FL_MOUSEWHEEL);
  EXPECT_NEAR(model.view_state().camera.distance, before.distance / 1.15f, 1e-3f);
  ASSERT_TRUE(win->pick("View/Reset camera"));
  EXPECT_NEAR(model.view_state().camera.yaw, before.yaw, 1e-6f);
  EXPECT_NEAR(model.view_state().camera.distance, before.distance, 1e-3f);
}

TEST_F(Window, DroppedFilesOpenThroughTheSamePath) {
  std::string uri = "file://" + demo("still.amc") + "\r\n";
  Fl::e_text = uri.data();
  Fl::e_length = static_cast<int>(uri.size());
  win->viewport()->handle(FL_PASTE);
  wait_for_load();
  EXPECT_STREQ(win->label(), "Glance \xe2\x80\x94 still.amc");
}

TEST_F(Window, ViewportHasASingleSampleCoreContext) {
  win->viewport()->make_current();
  GLint samples = -1, mask = 0, major = 0, minor = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  EXPECT_EQ(samples, 0);  // see single_sample_gl.h
  EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_GE(major * 10 + minor, 33);
}

// Yellow pixels (gaze rays and the fixation ball) in what the viewport draws.
int yellow_pixels(Viewport* vp) {
  vp->make_current();
  vp->draw();  // into the back buffer, read before any swap
  const int w = vp->pixel_w(), h = vp->pixel_h();
  std::vector<unsigned char> rgba(static_cast<size_t>(w) * h * 4);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  int n = 0;
  for (size_t i = 0; i < rgba.size(); i += 4) {
    const int r = rgba[i], g = rgba[i + 1], b = rgba[i + 2];
    n += r > 180 && g > 150 && b < 120 && r - b > 100;
  }
  return n;
}

TEST_F(Window, GazeRaysAndFixationBallShowOnScreen) {
  ASSERT_GE(go_to_fixated_frame(), 0);
  const int with_gaze = yellow_pixels(win->viewport());
  EXPECT_GT(with_gaze, 100);
  ASSERT_TRUE(win->pick("View/Gaze rays"));
  ASSERT_TRUE(win->pick("View/Fixation point"));
  const int without = yellow_pixels(win->viewport());
  EXPECT_LT(without, with_gaze / 10) << with_gaze;
}

TEST_F(Window, GlResourcesAreRebuiltForANewContext) {
  // Hiding destroys the GL context; showing again makes a new one (!context_valid()), and the
  // renderer must be rebuilt in it before drawing.
  ASSERT_GE(go_to_fixated_frame(), 0);
  const int before = yellow_pixels(win->viewport());
  win->hide();
  Fl::wait(0.05);
  win->show();
  const long draws = win->viewport()->draw_count();
  test::wait_until([&] { return win->viewport()->draw_count() != draws; });
  ASSERT_GT(win->viewport()->draw_count(), draws);
  EXPECT_EQ(win->viewport()->gl_error(), "");
  EXPECT_EQ(yellow_pixels(win->viewport()), before);
}

TEST(DroppedPaths, UrisAndPlainPaths) {
  EXPECT_EQ(dropped_paths("file:///a/b%20c.amc\r\nfile://host/x.asf\n/plain/e.environment\n"),
            (std::vector<std::string>{"/a/b c.amc", "/x.asf", "/plain/e.environment"}));
  EXPECT_TRUE(dropped_paths("# comment\n\n").empty());
}

}  // namespace
}  // namespace glance::ui
