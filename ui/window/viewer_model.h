#pragma once
// The viewer's state, outside the widgets: the loaded scene, gaze parameters, current
// frame, playback, camera and layer toggles, and whether the parameters changed since the
// last export. Widgets only call these methods and ask for a redraw; tests drive it alone.

#include <memory>
#include <string>
#include <vector>

#include "core/gaze/gaze_params.h"
#include "ui/render/camera.h"
#include "ui/scene/frame_evaluator.h"
#include "ui/scene/frame_view.h"
#include "ui/scene/scene.h"
#include "ui/scene/scene_draw.h"
#include "ui/scene/scene_evaluator.h"
#include "ui/window/dialogs.h"

namespace glance::ui {

class ViewerModel {
 public:
  explicit ViewerModel(Dialogs dialogs);

  // --- Loading: the one path used by the menu, the command line and drag and drop. ---
  // Opens one file, its kind taken from the extension (.asf, .amc, .environment, .scene).
  // Opening a skeleton reloads the current motion against it; a .scene replaces everything. On any
  // error the dialog shows it, the previous scene stays loaded and the result is false.
  bool open(const std::string& path);
  // Opens several files as one scene change (all or nothing), e.g. `glance A.asf M.amc E.env`.
  bool open_files(const std::vector<std::string>& paths);
  const scene::Scene& scene() const { return scene_; }
  bool has_motion() const { return scene_.has_motion; }
  int frame_count() const { return scene_.frame_count(); }

  // --- Gaze parameters. ---
  // The parameters the panel shows: the selected character's, or those for all.
  const GazeParams& params() const {
    return selected_ >= 0 ? character_params_[static_cast<size_t>(selected_)] : params_;
  }
  // Replaces the parameters (after validation; an invalid set is refused and returns
  // false), recomputes the current frame's gaze and marks them as not yet exported.
  bool set_params(const GazeParams& params);
  // Back to the defaults (the chosen model and the clip frame rate stay).
  void reset_params();
  // With a .scene: which character the parameters apply to, -1 for all of them (setting
  // parameters for all replaces every character's). Out-of-range values select all.
  void select_character(int c);
  int selected_character() const { return selected_; }
  // The scene's character names (empty without a .scene).
  std::vector<std::string> character_names() const;
  // Whether a scene's characters are attention targets for each other (their heads); as
  // glance-cli augment --scene without --no-character-targets when on (the default).
  bool character_targets() const { return character_targets_; }
  void set_character_targets(bool on);
  // True when the parameters changed since the last successful export (or load).
  bool unexported_changes() const { return dirty_; }

  // --- Frame and playback. ---
  int frame() const { return frame_; }
  void set_frame(int frame);  // clamped to the clip
  void step(int delta);       // wraps when looping, else stops at the ends
  void first() { set_frame(0); }
  void last() { set_frame(frame_count() - 1); }
  bool playing() const { return playing_; }
  void set_playing(bool on);
  void toggle_playing() { set_playing(!playing_); }
  bool loop() const { return loop_; }
  void set_loop(bool on) { loop_ = on; }
  double speed() const { return speed_; }
  void set_speed(double s);
  double fps() const { return params_.fps; }
  // Advances playback by `seconds` of real time at fps x speed; returns true when the frame
  // changed. At the end it wraps (loop) or stops playing.
  bool advance(double seconds);
  // Measured redraws per second while playing (set by the window's timer).
  double playback_fps() const { return playback_fps_; }
  void set_playback_fps(double f) { playback_fps_ = f; }

  // --- View. ---
  scene::Layers layers;
  bool follow = false;  // keep the camera target on the character while playing
  render::OrbitCamera camera;
  // Frames the character of the current frame for a viewport of this aspect ratio.
  void frame_character(float aspect);
  // Frames the head and eyes closely (the character's eyes are small at full-body zoom).
  void frame_head(float aspect);
  // The default view (also glance-cli render's).
  void reset_camera(float aspect);
  // Moves the camera target with the character when following.
  void update_follow();

  // --- The current frame, evaluated (cached until frame, scene or parameters change). ---
  const scene::FrameView& view();
  const scene::DrawScale& draw_scale() const { return scale_; }
  // Evaluates the current frame again even if nothing changed (benchmarks).
  void recompute() { stale_ = true; }

  // --- Side-by-side copies of the character (benchmarks and crowd previews): copy c shows
  // its own frame, offset in a grid, with its gaze computed separately. With a .scene
  // loaded, the "copies" are its characters, where the scene places them. ---
  void set_copies(int n);
  int copies() const { return static_cast<int>(views_.size()); }
  // Copy 0 is view(); evaluated together with it.
  const scene::FrameView& copy_view(int c);
  glm::dvec3 copy_offset(int c) const;
  // Frames every copy (benchmarks); like reset_camera() for one.
  void frame_all(float aspect);

  // --- Exports: the same bytes glance-cli augment writes for these parameters. Refuse an
  // input path, ask before replacing another file, write atomically; false on any failure
  // or refusal (the dialog says why). ---
  // With a .scene loaded, either export writes every character's files into the folder of
  // `path`, named as glance-cli augment --scene --out-dir names them.
  bool export_amc(const std::string& path);
  bool export_eyes(const std::string& path);
  // Every character's "<name>.amc" and "<name>-eyes.csv" into `dir` (created if missing);
  // asks once before replacing existing files.
  bool export_scene(const std::string& dir);

  // Asks before quitting with unexported changes; true means quitting is fine.
  bool may_quit();

  // "Glance — walk.amc", or "Glance" with no motion loaded.
  std::string title() const;
  // "Frame 12 / 240   0.092 s   playing 60 fps   gaze: fixated on ball   head +3.1° yaw
  // -0.4° pitch" (the turn the gaze added to the head this frame).
  std::string status() const;

  Dialogs& dialogs() { return dialogs_; }

 private:
  bool adopt(Expected<scene::Scene> loaded);
  bool check_output(const std::string& path);
  bool write_output(const std::string& path, const std::string& data);

  Dialogs dialogs_;
  scene::Scene scene_;
  // One evaluator per copy, so each steps its own frames in order (stateful models).
  std::vector<std::unique_ptr<scene::FrameEvaluator>> evaluators_;
  std::unique_ptr<scene::SceneEvaluator> multi_;  // set while a .scene is loaded
  int requested_copies_ = 1;
  void prepare_evaluators();
  std::vector<scene::FrameView> views_ = std::vector<scene::FrameView>(1);
  scene::DrawScale scale_;
  GazeParams params_;                         // for all characters
  std::vector<GazeParams> character_params_;  // per character of a .scene
  int selected_ = -1;
  bool character_targets_ = true;
  int frame_ = 0;
  bool playing_ = false;
  bool loop_ = true;
  double speed_ = 1.0;
  double clock_ = 0.0;  // fractional frames accumulated by advance()
  double playback_fps_ = 0.0;
  bool dirty_ = false;
  bool stale_ = true;
  glm::dvec3 follow_anchor_{0.0};
};

}  // namespace glance::ui
