#include "ui/app/exports.h"

#include <filesystem>
#include <system_error>

#include "core/evaluate/augment.h"
#include "core/output/output_files.h"

namespace glance::ui {

namespace {

// The folder a chosen file lies in: a scene exports one file per character there.
std::string folder_of(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? std::string(".") : parent;
}

}  // namespace

void Exports::alert(const std::string& message) const {
  if (dialogs_.alert) dialogs_.alert(message);
}

bool Exports::export_format(const OutputFormat& format, const std::string& path) {
  if (path.empty()) return false;
  if (document_.scene().is_multi()) return export_scene(folder_of(path));
  const int character = format.scope == OutputScope::scene ? -1 : 0;
  std::vector<OutputFile> outputs{OutputFile{path, &format, character}};
  // A file that needs another's (the ASF with eye bones, its AMC) gets it beside it: the
  // chosen name's stem with the other's suffix, through the same guard.
  if (format.needs)
    if (const OutputFormat* other = find_output_format(format.needs))
      outputs.push_back(
          {std::filesystem::path(path).replace_extension("").string() + other->suffix, other, 0});
  return write(outputs, "");
}

bool Exports::export_scene(const std::string& dir) {
  if (dir.empty()) return false;
  return write(scene_output_files(document_.scene(), dir), dir);
}

bool Exports::write(const std::vector<OutputFile>& outputs, const std::string& dir) {
  const Scene& scene = document_.scene();
  if (!document_.has_motion()) {
    alert("Nothing to export: open a skeleton and a motion first.");
    return false;
  }
  const ConfirmReplace confirm = [this](const std::string& question) {
    return dialogs_.confirm && dialogs_.confirm(question);
  };
  if (auto guard = guard_outputs(outputs, scene.input_paths(), confirm); !guard) {
    if (guard.error().message != "not replaced") alert(guard.error().str());
    return false;
  }
  auto results = augment_scene(scene);
  if (!results) {
    alert(results.error().str());
    return false;
  }
  if (!dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
  }
  std::vector<const Motion*> motions;
  std::vector<const CharacterGaze*> gaze;
  for (const SceneCharacterGaze& r : *results) {
    motions.push_back(&r.motion);
    gaze.push_back(&r);
  }
  if (auto written = write_outputs(scene, motions, gaze, outputs); !written) {
    alert(written.error().str());
    return false;
  }
  document_.mark_saved();
  return true;
}

}  // namespace glance::ui
