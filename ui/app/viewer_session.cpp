#include "ui/app/viewer_session.h"

#include <cstdio>

namespace glance::ui {

ViewerSession::ViewerSession(Dialogs dialogs) : dialogs_(std::move(dialogs)) { sync(); }

void ViewerSession::sync() {
  if (prepared_revision_ == document_.revision()) return;
  prepared_revision_ = document_.revision();
  playback_.set_clip(document_.frame_count(), document_.fps());
  frames_.prepare(document_.scene());
}

bool ViewerSession::open_files(const std::vector<std::string>& paths) {
  bool new_motion = false;
  for (const std::string& p : paths)
    new_motion = new_motion || file_kind(p) == FileKind::motion || file_kind(p) == FileKind::scene;
  const bool first_motion = !document_.has_motion();
  if (auto opened = document_.open_files(paths); !opened) {
    if (dialogs_.alert) dialogs_.alert(opened.error().str());
    return false;
  }
  selected_ = -1;
  sync();
  if (new_motion) playback_.set_frame(0);
  if (first_motion && document_.has_motion()) view_.reset_camera(frames(), 16.0f / 9.0f);
  return true;
}

bool ViewerSession::set_params(const GazeParams& params) {
  if (auto set = document_.set_params(selected_, params); !set) {
    if (dialogs_.alert) dialogs_.alert(set.error().str());
    return false;
  }
  sync();
  return true;
}

void ViewerSession::reset_params() {
  GazeParams defaults;
  defaults.fps = params().fps;      // the clip's frame rate is not a gaze parameter
  defaults.model = params().model;  // the chosen model's parameters go back, the model stays
  set_params(defaults);
}

void ViewerSession::select_character(int c) {
  selected_ =
      c >= 0 && c < static_cast<int>(scene().characters.size()) && scene().is_multi() ? c : -1;
}

std::vector<std::string> ViewerSession::character_names() const {
  std::vector<std::string> names;
  if (scene().is_multi())
    for (const SceneCharacter& c : scene().characters) names.push_back(c.name);
  return names;
}

void ViewerSession::set_character_targets(bool on) {
  if (on == document_.state().character_targets) return;
  document_.set_character_targets(on);
  sync();
}

bool ViewerSession::undo() {
  const bool done = document_.undo();
  sync();
  return done;
}

bool ViewerSession::redo() {
  const bool done = document_.redo();
  sync();
  return done;
}

const FrameCache& ViewerSession::frames() {
  sync();
  frames_.evaluate(playback_.frame(), force_);
  force_ = false;
  return frames_;
}

const scene::FrameView& ViewerSession::view() { return frames().view(0); }

void ViewerSession::set_copies(int n) {
  frames_.set_copies(n);
  force_ = true;
}

bool ViewerSession::may_quit() {
  if (!document_.modified()) return true;
  return dialogs_.confirm &&
         dialogs_.confirm("The gaze parameters changed since the last export. Quit anyway?");
}

std::string ViewerSession::title() const {
  if (!document_.has_motion()) return "Glance";
  const SceneFiles& f = document_.files();
  return "Glance \xe2\x80\x94 " + base_name(scene().is_multi() ? f.scene : f.amc);
}

std::string ViewerSession::status() {
  char buf[256];
  const int n = document_.frame_count();
  const int frame = playback_.frame();
  const double t = n > 0 ? frame / document_.fps() : 0.0;
  int len = std::snprintf(buf, sizeof buf, "Frame %d / %d   %.3f s   ", n ? frame + 1 : 0, n, t);
  if (len > 0 && len < static_cast<int>(sizeof buf)) {
    const std::size_t room = sizeof buf - static_cast<std::size_t>(len);
    len += playback_.playing()
               ? std::snprintf(buf + len, room, "playing %.0f fps", playback_.playback_fps())
               : std::snprintf(buf + len, room, "paused");
  }
  std::string s(buf, static_cast<std::size_t>(std::max(len, 0)));
  const scene::GazeView& g = view().gaze;
  if (!g.valid) {
    s += "   gaze: -";
  } else {
    s += g.fixated ? "   gaze: fixated on " + g.target_name : std::string("   gaze: idle");
    char head[64];
    std::snprintf(head, sizeof head, "   head %+.1f\xc2\xb0 yaw %+.1f\xc2\xb0 pitch",
                  g.head_yaw_deg, g.head_pitch_deg);
    s += head;
  }
  return s;
}

}  // namespace glance::ui
