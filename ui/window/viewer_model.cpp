#include "ui/window/viewer_model.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/io/file_io.h"
#include "ui/scene/scene_export.h"

namespace glance::ui {

namespace {

bool file_exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

}  // namespace

ViewerModel::ViewerModel(Dialogs dialogs) : dialogs_(std::move(dialogs)) { prepare_evaluators(); }

void ViewerModel::prepare_evaluators() {
  if (scene_.is_multi()) {
    // A .scene: one view per character, all stepped together by one SceneEvaluator.
    views_.resize(scene_.world.characters.size());
    evaluators_.clear();
    if (!multi_) multi_ = std::make_unique<scene::SceneEvaluator>();
    character_params_.resize(scene_.world.characters.size(), params_);
    SceneGazeOptions options;
    options.character_targets = character_targets_;
    multi_->prepare(scene_, character_params_, options);
    return;
  }
  multi_.reset();
  views_.resize(static_cast<size_t>(requested_copies_));
  evaluators_.resize(views_.size());
  for (auto& e : evaluators_) {
    if (!e) e = std::make_unique<scene::FrameEvaluator>();
    e->prepare(scene_, params_);
  }
}

bool ViewerModel::open(const std::string& path) { return open_files({path}); }

bool ViewerModel::open_files(const std::vector<std::string>& paths) {
  scene::SceneFiles files = scene_.files;
  files.scene.clear();  // single files replace a loaded .scene
  bool new_motion = false;
  for (const std::string& p : paths) {
    switch (scene::file_kind(p)) {
      case scene::FileKind::scene:
        if (paths.size() != 1) {
          if (dialogs_.alert) dialogs_.alert(p + ": a scene file opens alone (it names its files)");
          return false;
        }
        files = scene::SceneFiles{"", "", "", p};
        new_motion = true;
        break;
      case scene::FileKind::skeleton:
        files.asf = p;
        break;
      case scene::FileKind::motion:
        files.amc = p;
        new_motion = true;
        break;
      case scene::FileKind::environment:
        files.environment = p;
        break;
      case scene::FileKind::unknown:
        if (dialogs_.alert)
          dialogs_.alert(p + ": not a Glance file (expected .asf, .amc, .environment or .scene)");
        return false;
    }
  }
  const bool ok = adopt(scene::load_scene(files, params_.fps));
  if (ok && new_motion) set_frame(0);
  return ok;
}

bool ViewerModel::adopt(Expected<scene::Scene> loaded) {
  if (!loaded) {
    if (dialogs_.alert) dialogs_.alert(loaded.error().str());
    return false;
  }
  const bool first_motion = !scene_.has_motion && loaded->has_motion;
  scene_ = std::move(loaded.value());
  selected_ = -1;  // a new scene starts with one set of parameters for everybody
  character_params_.clear();
  prepare_evaluators();
  scale_ = scene::draw_scale(scene_);
  for (scene::FrameView& v : views_) v = scene::FrameView{};
  frame_ = std::clamp(frame_, 0, std::max(frame_count() - 1, 0));
  clock_ = 0.0;
  dirty_ = false;
  stale_ = true;
  if (first_motion) reset_camera(16.0f / 9.0f);
  return true;
}

bool ViewerModel::set_params(const GazeParams& params) {
  if (std::string why = validate_params(params); !why.empty()) {
    if (dialogs_.alert) dialogs_.alert(why);
    return false;
  }
  const bool fps_changed = params.fps != params_.fps;
  if (selected_ >= 0) {
    // One character's parameters; the frame rate belongs to the whole scene.
    GazeParams& own = character_params_[static_cast<size_t>(selected_)];
    own = params;
    own.fps = params_.fps;
    params_.fps = params.fps;
    for (GazeParams& p : character_params_) p.fps = params.fps;
  } else {
    params_ = params;
    character_params_.assign(character_params_.size(), params);
  }
  if (fps_changed) scene::resample_environment(scene_, params_.fps);
  prepare_evaluators();
  dirty_ = dirty_ || scene_.has_motion;  // nothing to export yet: nothing unexported
  stale_ = true;
  return true;
}

void ViewerModel::reset_params() {
  GazeParams defaults;
  defaults.fps = params().fps;      // the clip's frame rate is not a gaze parameter
  defaults.model = params().model;  // the chosen model's parameters go back, the model stays
  set_params(defaults);
}

void ViewerModel::select_character(int c) {
  selected_ =
      c >= 0 && c < static_cast<int>(character_params_.size()) && scene_.is_multi() ? c : -1;
}

void ViewerModel::set_character_targets(bool on) {
  if (on == character_targets_) return;
  character_targets_ = on;
  prepare_evaluators();
  dirty_ = dirty_ || scene_.is_multi();
  stale_ = true;
}

std::vector<std::string> ViewerModel::character_names() const {
  std::vector<std::string> names;
  if (scene_.is_multi())
    for (const SceneCharacter& c : scene_.world.characters) names.push_back(c.name);
  return names;
}

void ViewerModel::set_frame(int frame) {
  const int n = frame_count();
  const int f = n > 0 ? std::clamp(frame, 0, n - 1) : 0;
  if (f != frame_) stale_ = true;
  frame_ = f;
}

void ViewerModel::step(int delta) {
  const int n = frame_count();
  if (n == 0) return;
  int f = frame_ + delta;
  if (loop_)
    f = ((f % n) + n) % n;
  else
    f = std::clamp(f, 0, n - 1);
  set_frame(f);
}

void ViewerModel::set_playing(bool on) {
  playing_ = on && frame_count() > 1;
  clock_ = 0.0;
  // Playing from the last frame of a clip that does not loop starts it over.
  if (playing_ && !loop_ && frame_ == frame_count() - 1) set_frame(0);
}

void ViewerModel::set_speed(double s) { speed_ = std::clamp(s, 0.01, 100.0); }

bool ViewerModel::advance(double seconds) {
  if (!playing_) return false;
  clock_ += seconds * params_.fps * speed_;
  // The epsilon keeps summed tick lengths (0.01 s x 50) from landing just short of a frame.
  const int whole = static_cast<int>(std::floor(clock_ + 1e-9));
  if (whole <= 0) return false;
  clock_ -= whole;
  const int n = frame_count();
  const int target = frame_ + whole;
  if (target >= n && !loop_) {
    set_frame(n - 1);
    playing_ = false;
    return true;
  }
  set_frame(target % n);
  return true;
}

void ViewerModel::frame_character(float aspect) {
  glm::vec3 lo, hi;
  if (scene::frame_bounds(view(), 0.0, lo, hi)) camera.frame(lo, hi, aspect);
  follow_anchor_ = glm::dvec3(camera.target);
}

void ViewerModel::frame_head(float aspect) {
  const scene::GazeView& g = view().gaze;
  if (!g.valid) return frame_character(aspect);
  const glm::vec3 c(g.head_origin), r(static_cast<float>(0.12 * scale_.height));
  camera.frame(c - r, c + r, aspect);
  follow_anchor_ = views_[0].pose.start.empty() ? glm::dvec3(0.0) : views_[0].pose.start[0];
}

void ViewerModel::reset_camera(float aspect) {
  camera = scene::default_camera(view(), aspect);
  if (copies() > 1) frame_all(aspect);  // same angle, backed off to show every copy
  follow_anchor_ = views_[0].pose.start.empty() ? glm::dvec3(0.0) : views_[0].pose.start[0];
}

void ViewerModel::update_follow() {
  if (!follow) return;
  const scene::FrameView& v = view();
  if (v.pose.start.empty()) return;
  const glm::dvec3 root = v.pose.start[0];
  // Keep the target's offset from the root; only the horizontal motion is followed, so a
  // jump does not bob the whole view.
  glm::dvec3 d = root - follow_anchor_;
  d.y = 0.0;
  camera.target += glm::vec3(d);
  follow_anchor_ = root;
}

const scene::FrameView& ViewerModel::view() {
  if (stale_) {
    const int n = std::max(frame_count(), 1);
    if (multi_) multi_->evaluate(scene_, frame_, views_);
    for (size_t c = 0; c < views_.size() && !multi_; ++c)
      evaluators_[c]->evaluate(scene_, (frame_ + static_cast<int>(c) * 37) % n, views_[c]);
    stale_ = false;
  }
  return views_[0];
}

void ViewerModel::set_copies(int n) {
  requested_copies_ = std::clamp(n, 1, 1024);
  prepare_evaluators();
  stale_ = true;
}

const scene::FrameView& ViewerModel::copy_view(int c) {
  view();
  return views_[static_cast<size_t>(c)];
}

glm::dvec3 ViewerModel::copy_offset(int c) const {
  // A scene places its characters itself; copies stand in a square grid on the ground,
  // about one character height apart.
  if (scene_.is_multi()) return glm::dvec3(0.0);
  const int n = copies();
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double gap = 1.1 * scale_.height;
  const int row = c / cols, col = c % cols;
  return {(col - (cols - 1) * 0.5) * gap, 0.0, -row * gap};
}

void ViewerModel::frame_all(float aspect) {
  glm::vec3 lo{0.0f}, hi{0.0f};
  bool any = false;
  for (int c = 0; c < copies(); ++c) {
    glm::vec3 a, b;
    if (!scene::frame_bounds(copy_view(c), 0.0, a, b)) continue;
    const glm::vec3 off(copy_offset(c));
    lo = any ? glm::min(lo, a + off) : a + off;
    hi = any ? glm::max(hi, b + off) : b + off;
    any = true;
  }
  if (any) camera.frame(lo, hi, aspect);
}

bool ViewerModel::check_output(const std::string& path) {
  if (path.empty()) return false;
  if (!scene_.has_motion) {
    if (dialogs_.alert) dialogs_.alert("Nothing to export: open a skeleton and a motion first.");
    return false;
  }
  const scene::SceneFiles& in = scene_.files;
  for (const std::string* input : {&in.asf, &in.amc, &in.environment}) {
    if (!input->empty() && same_file(path, *input)) {
      if (dialogs_.alert)
        dialogs_.alert(path + ": is an input of this scene; choose another file name.");
      return false;
    }
  }
  if (file_exists(path)) {
    if (!dialogs_.confirm || !dialogs_.confirm(path + " exists. Replace it?")) return false;
  }
  return true;
}

bool ViewerModel::write_output(const std::string& path, const std::string& data) {
  auto written = write_file_atomic(path, data);
  if (!written) {
    if (dialogs_.alert) dialogs_.alert(written.error().str());
    return false;
  }
  dirty_ = false;
  return true;
}

bool ViewerModel::export_scene(const std::string& dir) {
  namespace fs = std::filesystem;
  SceneGazeOptions options;
  options.character_targets = character_targets_;
  auto files = scene::scene_export_files(scene_, character_params_, options);
  if (!files) {
    if (dialogs_.alert) dialogs_.alert(files.error().str());
    return false;
  }
  std::vector<std::string> inputs = {scene_.files.scene, scene_.world.environment_path};
  for (const SceneCharacter& c : scene_.world.characters) {
    inputs.push_back(c.asf_path);
    inputs.push_back(c.amc_path);
  }
  int existing = 0;
  for (const auto& [name, text] : *files) {
    const std::string out = (fs::path(dir) / name).string();
    for (const std::string& in : inputs) {
      if (!in.empty() && same_file(out, in)) {
        if (dialogs_.alert)
          dialogs_.alert(out + ": is an input of this scene; choose another folder.");
        return false;
      }
    }
    existing += file_exists(out);
  }
  if (existing > 0 &&
      (!dialogs_.confirm ||
       !dialogs_.confirm(std::to_string(existing) + " of the " + std::to_string(files->size()) +
                         " files in " + dir + " exist. Replace them?")))
    return false;
  std::error_code ec;
  fs::create_directories(dir, ec);
  for (const auto& [name, text] : *files)
    if (!write_output((fs::path(dir) / name).string(), text)) return false;
  return true;
}

namespace {

// The folder a chosen file lies in: a scene exports one file per character there.
std::string folder_of(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? std::string(".") : parent;
}

}  // namespace

bool ViewerModel::export_amc(const std::string& path) {
  if (scene_.is_multi() && !path.empty()) return export_scene(folder_of(path));
  if (!check_output(path)) return false;
  auto text = scene::modified_amc_text(scene_, params_);
  if (!text) {
    if (dialogs_.alert) dialogs_.alert(text.error().str());
    return false;
  }
  return write_output(path, *text);
}

bool ViewerModel::export_eyes(const std::string& path) {
  if (scene_.is_multi() && !path.empty()) return export_scene(folder_of(path));
  if (!check_output(path)) return false;
  auto text = scene::eye_csv_text(scene_, params_);
  if (!text) {
    if (dialogs_.alert) dialogs_.alert(text.error().str());
    return false;
  }
  return write_output(path, *text);
}

bool ViewerModel::may_quit() {
  if (!dirty_) return true;
  return dialogs_.confirm &&
         dialogs_.confirm("The gaze parameters changed since the last export. Quit anyway?");
}

std::string ViewerModel::title() const {
  if (!scene_.has_motion) return "Glance";
  return "Glance \xe2\x80\x94 " +
         scene::base_name(scene_.is_multi() ? scene_.files.scene : scene_.files.amc);
}

std::string ViewerModel::status() const {
  char buf[256];
  const int n = frame_count();
  const double t = n > 0 ? frame_ / params_.fps : 0.0;
  int len = std::snprintf(buf, sizeof buf, "Frame %d / %d   %.3f s   ", n ? frame_ + 1 : 0, n, t);
  if (len > 0 && len < static_cast<int>(sizeof buf)) {
    const size_t room = sizeof buf - static_cast<size_t>(len);
    len += playing_ ? std::snprintf(buf + len, room, "playing %.0f fps", playback_fps_)
                    : std::snprintf(buf + len, room, "paused");
  }
  std::string s(buf, static_cast<size_t>(std::max(len, 0)));
  if (!views_[0].gaze.valid) {
    s += "   gaze: -";
  } else {
    const scene::GazeView& g = views_[0].gaze;
    s += g.fixated ? "   gaze: fixated on " + g.target_name : std::string("   gaze: idle");
    char head[64];
    std::snprintf(head, sizeof head, "   head %+.1f\xc2\xb0 yaw %+.1f\xc2\xb0 pitch",
                  g.head_yaw_deg, g.head_pitch_deg);
    s += head;
  }
  return s;
}

}  // namespace glance::ui
