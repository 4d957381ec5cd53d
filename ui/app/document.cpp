#include "ui/app/document.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace glance::ui {

namespace {

std::string lower_extension(const std::string& path) {
  std::string name = base_name(path);
  auto dot = name.rfind('.');
  if (dot == std::string::npos) return {};
  std::string ext = name.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

FileKind file_kind(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "asf") return FileKind::skeleton;
  if (ext == "amc") return FileKind::motion;
  if (ext == "environment" || ext == "env") return FileKind::environment;
  if (ext == "scene") return FileKind::scene;
  return FileKind::unknown;
}

std::string base_name(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

Document::Document() { sample_scene_environment(scene_); }

Expected<void> Document::open_files(const std::vector<std::string>& paths) {
  SceneFiles files = files_;
  files.scene.clear();  // single files replace a loaded .scene
  for (const std::string& p : paths) {
    switch (file_kind(p)) {
      case FileKind::scene:
        if (paths.size() != 1) return Error{p, 0, "a scene file opens alone (it names its files)"};
        files = SceneFiles{"", "", "", p};
        break;
      case FileKind::skeleton:
        files.asf = p;
        break;
      case FileKind::motion:
        files.amc = p;
        break;
      case FileKind::environment:
        files.environment = p;
        break;
      case FileKind::unknown:
        return Error{p, 0, "not a Glance file (expected .asf, .amc, .environment or .scene)"};
    }
  }
  GazeParams params = state_.all_params;
  auto loaded = load_scene(files, SceneLoadOptions{params, FileAccess::copy});
  if (!loaded) return loaded.error();
  for (const SceneCharacter& c : loaded->characters)
    if (c.has_motion && c.motion.frame_count() == 0)
      return Error{c.amc_path, 0, "the motion has no frames"};
  scene_ = std::move(*loaded);
  files_ = files;
  // A new scene starts with one set of parameters for everybody.
  state_.params.assign(scene_.characters.size(), params);
  state_.character_targets = scene_.options.character_targets;
  state_.environment = scene_.environment;
  history_.clear();
  undo_at_ = saved_at_ = 0;
  ++revision_;
  return {};
}

const GazeParams& Document::params(int c) const {
  return c >= 0 && c < static_cast<int>(state_.params.size())
             ? state_.params[static_cast<std::size_t>(c)]
             : state_.all_params;
}

void Document::apply(const DocumentState& state) {
  state_ = state;
  for (std::size_t c = 0; c < scene_.characters.size(); ++c)
    scene_.characters[c].params = state_.params[c];
  scene_.options.character_targets = state_.character_targets;
  scene_.environment = state_.environment;
  scene_.fps = state_.all_params.fps;
  sample_scene_environment(scene_);
  ++revision_;
}

Expected<void> Document::edit(const std::string& label,
                              const std::function<Expected<void>(DocumentState&)>& change) {
  DocumentState next = state_;
  if (auto changed = change(next); !changed) return changed;
  if (std::string why = validate_params(next.all_params); !why.empty()) return Error{"", 0, why};
  for (const GazeParams& p : next.params)
    if (std::string why = validate_params(p); !why.empty()) return Error{"", 0, why};
  history_.resize(undo_at_);
  if (saved_at_ > undo_at_) saved_at_ = kNever;
  history_.push_back({label, state_, next});
  if (history_.size() > kUndoDepth) {
    history_.erase(history_.begin());
    saved_at_ = saved_at_ == 0 || saved_at_ == kNever ? kNever : saved_at_ - 1;
  }
  undo_at_ = history_.size();
  apply(next);
  return {};
}

Expected<void> Document::set_params(int c, const GazeParams& params) {
  return edit("Change Parameters", [&](DocumentState& s) -> Expected<void> {
    const double fps = params.fps;
    if (c >= 0 && c < static_cast<int>(s.params.size())) {
      s.params[static_cast<std::size_t>(c)] = params;
    } else {
      s.all_params = params;
      s.params.assign(s.params.size(), params);
    }
    // The frame rate belongs to the whole scene.
    s.all_params.fps = fps;
    for (GazeParams& p : s.params) p.fps = fps;
    return {};
  });
}

Expected<void> Document::set_character_targets(bool on) {
  return edit(on ? "Characters Look at Each Other" : "Characters Ignore Each Other",
              [&](DocumentState& s) -> Expected<void> {
                s.character_targets = on;
                return {};
              });
}

std::string Document::undo_label() const {
  return can_undo() ? history_[undo_at_ - 1].label : std::string();
}

std::string Document::redo_label() const {
  return can_redo() ? history_[undo_at_].label : std::string();
}

bool Document::undo() {
  if (!can_undo()) return false;
  --undo_at_;
  apply(history_[undo_at_].before);
  return true;
}

bool Document::redo() {
  if (!can_redo()) return false;
  apply(history_[undo_at_].after);
  ++undo_at_;
  return true;
}

}  // namespace glance::ui
