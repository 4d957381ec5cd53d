#include "ui/app/document.h"

#include <algorithm>
#include <cctype>
#include <utility>

#include "core/io/environment_writer.h"
#include "core/io/file_io.h"
#include "core/scene/scene_environment.h"

namespace glance::ui {

namespace {

bool same_attachment(const std::optional<EnvironmentAttachment>& a,
                     const std::optional<EnvironmentAttachment>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return a->bone == b->bone && a->offset == b->offset && a->radius == b->radius &&
         a->ranged == b->ranged && (!a->ranged || (a->first == b->first && a->last == b->last));
}

// The same directives in the same order (line numbers aside).
bool same_directives(const Environment& a, const Environment& b) {
  if (a.directives.size() != b.directives.size()) return false;
  for (std::size_t i = 0; i < a.directives.size(); ++i) {
    const GazeDirective& x = a.directives[i];
    const GazeDirective& y = b.directives[i];
    if (x.kind != y.kind || x.name != y.name || x.first != y.first || x.last != y.last ||
        x.factor != y.factor || x.who != y.who)
      return false;
  }
  return true;
}

// The same objects, keys, attachments and directives (file names and line numbers aside).
bool same_objects(const Environment& a, const Environment& b) {
  if (a.objects.size() != b.objects.size() || !same_directives(a, b)) return false;
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const EnvironmentObject& x = a.objects[i];
    const EnvironmentObject& y = b.objects[i];
    if (x.name != y.name || x.keys.size() != y.keys.size() ||
        !same_attachment(x.attachment, y.attachment))
      return false;
    for (std::size_t k = 0; k < x.keys.size(); ++k)
      if (x.keys[k].frame != y.keys[k].frame || x.keys[k].position != y.keys[k].position ||
          x.keys[k].radius != y.keys[k].radius)
        return false;
  }
  return true;
}

// Whether `a` and `b` list the same objects by name, in order (the evaluators only depend on
// that, not on where the objects are).
bool same_object_names(const Environment& a, const Environment& b) {
  if (a.objects.size() != b.objects.size()) return false;
  for (std::size_t i = 0; i < a.objects.size(); ++i)
    if (a.objects[i].name != b.objects[i].name) return false;
  return true;
}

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

Expected<LoadedFiles> load_document_files(const std::vector<std::string>& paths,
                                          const SceneFiles& current, const GazeParams& params,
                                          LoadProgress* progress) {
  SceneFiles files = current;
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
  auto loaded = load_scene(files, SceneLoadOptions{params, FileAccess::copy, progress});
  if (!loaded) return loaded.error();
  for (const SceneCharacter& c : loaded->characters)
    if (c.has_motion && c.motion.frame_count() == 0)
      return Error{c.amc_path, 0, "the motion has no frames"};
  return LoadedFiles{std::move(*loaded), std::move(files)};
}

Expected<void> Document::open_files(const std::vector<std::string>& paths) {
  auto loaded = load_document_files(paths, files_, state_.all_params);
  if (!loaded) return loaded.error();
  adopt(std::move(*loaded));
  return {};
}

void Document::adopt(LoadedFiles loaded) {
  scene_ = std::move(loaded.scene);
  files_ = std::move(loaded.files);
  const GazeParams& params = state_.all_params;
  for (SceneCharacter& c : scene_.characters) c.params = params;
  if (scene_.fps != params.fps) {
    scene_.fps = params.fps;
    sample_scene_environment(scene_);
  }
  // A new scene starts with one set of parameters for everybody.
  state_.params.assign(scene_.characters.size(), params);
  state_.character_targets = scene_.options.character_targets;
  state_.environment = scene_.environment;
  environment_path_ = scene_.environment_path;
  previewing_ = false;
  reset_history();
  ++revision_;
}

void Document::reset_history() {
  history_.clear();
  undo_at_ = 0;
  merge_open_ = false;
  saved_params_ = state_;
  saved_environment_ = state_.environment;
}

bool Document::params_modified() const {
  return has_motion() &&
         !(state_.all_params == saved_params_.all_params && state_.params == saved_params_.params &&
           state_.character_targets == saved_params_.character_targets);
}

bool Document::environment_modified() const {
  return !same_objects(state_.environment, saved_environment_);
}

void Document::mark_saved() { saved_params_ = state_; }

Expected<void> Document::save_environment(const std::string& path) {
  Environment env = state_.environment;
  env.file = path;
  if (env.header.empty())
    env.header =
        "# Glance environment, saved by the viewer.\n"
        "# <frame> <name> <x> <y> <z> <size>   a key (world ASF units; size is the radius)\n"
        "# attach <name> <bone> <dx> <dy> <dz> <size> [<first> <last>]   carried by a bone\n";
  if (auto written = write_file_atomic(path, format_environment(env)); !written)
    return written.error();
  environment_path_ = path;
  saved_environment_ = state_.environment;
  return {};
}

Expected<void> Document::new_environment() {
  auto made = edit("New Environment", [](DocumentState& s) -> Expected<void> {
    s.environment = Environment{};
    return {};
  });
  if (made) environment_path_.clear();
  return made;
}

void Document::preview_object(int o, const EnvironmentObject& object) {
  if (o < 0 || o >= static_cast<int>(scene_.environment.objects.size())) return;
  scene_.environment.objects[static_cast<std::size_t>(o)] = object;
  sample_scene_object(scene_, o);
  previewing_ = true;
  ++objects_revision_;
}

void Document::end_preview() {
  if (!previewing_) return;
  previewing_ = false;
  apply(state_);
}

const GazeParams& Document::params(int c) const {
  return c >= 0 && c < static_cast<int>(state_.params.size())
             ? state_.params[static_cast<std::size_t>(c)]
             : state_.all_params;
}

void Document::apply(const DocumentState& state) {
  // The evaluators resolve the directives when they are built.
  const bool rebuild = !same_object_names(state.environment, scene_.environment) ||
                       !same_directives(state.environment, scene_.environment) ||
                       !(state.all_params == state_.all_params && state.params == state_.params &&
                         state.character_targets == state_.character_targets) ||
                       state.all_params.fps != scene_.fps;
  previewing_ = false;
  state_ = state;
  for (std::size_t c = 0; c < scene_.characters.size(); ++c)
    scene_.characters[c].params = state_.params[c];
  scene_.options.character_targets = state_.character_targets;
  scene_.environment = state_.environment;
  scene_.fps = state_.all_params.fps;
  sample_scene_environment(scene_);
  if (rebuild)
    ++revision_;
  else
    ++objects_revision_;
}

Expected<void> Document::edit(const std::string& label,
                              const std::function<Expected<void>(DocumentState&)>& change,
                              EditMerge merge) {
  DocumentState next = state_;
  if (auto changed = change(next); !changed) return changed;
  if (std::string why = validate_params(next.all_params); !why.empty()) return Error{"", 0, why};
  for (const GazeParams& p : next.params)
    if (std::string why = validate_params(p); !why.empty()) return Error{"", 0, why};
  const bool fold = merge == EditMerge::continuing && merge_open_ && undo_at_ > 0 &&
                    undo_at_ == history_.size() && history_.back().label == label;
  if (fold) {
    history_.back().after = next;
  } else {
    history_.resize(undo_at_);
    history_.push_back({label, state_, next});
    if (history_.size() > kUndoDepth) history_.erase(history_.begin());
    undo_at_ = history_.size();
  }
  merge_open_ = merge == EditMerge::continuing;
  apply(next);
  return {};
}

Expected<void> Document::set_params(int c, const GazeParams& params, EditMerge merge) {
  return edit(
      "Change Parameters",
      [&](DocumentState& s) -> Expected<void> {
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
      },
      merge);
}

Expected<void> Document::set_character_targets(bool on) {
  return edit(on ? "Characters Look at Each Other" : "Characters Ignore Each Other",
              [&](DocumentState& s) -> Expected<void> {
                s.character_targets = on;
                return {};
              });
}

Expected<void> Document::add_look(int first, int last, const std::string& name) {
  if (first > last)
    return Error{"", 0,
                 "a look needs its first frame before its last, got " + std::to_string(first) +
                     " > " + std::to_string(last)};
  bool known = scene_.is_multi() && scene_.find(name) >= 0;
  for (const EnvironmentObject& o : state_.environment.objects) known = known || o.name == name;
  if (!known) return Error{"", 0, "nothing called '" + name + "' to look at"};
  return edit("Look at " + name, [&](DocumentState& s) -> Expected<void> {
    GazeDirective d;
    d.kind = DirectiveKind::look;
    d.first = first;
    d.last = last;
    d.name = name;
    s.environment.directives.push_back(std::move(d));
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
  merge_open_ = false;
  --undo_at_;
  apply(history_[undo_at_].before);
  return true;
}

bool Document::redo() {
  if (!can_redo()) return false;
  merge_open_ = false;
  apply(history_[undo_at_].after);
  ++undo_at_;
  return true;
}

}  // namespace glance::ui
