#include "core/output/output_files.h"

#include <filesystem>
#include <string_view>

#include "core/io/file_io.h"
#include "core/util/parallel_for.h"

namespace glance {

std::string folder_file_path(const std::string& dir, const std::string& character,
                             const OutputFormat& format) {
  const std::string name =
      format.scope == OutputScope::scene ? format.suffix : character + format.suffix;
  return (std::filesystem::path(dir) / name).string();
}

std::vector<OutputFile> scene_output_files(const Scene& scene, const std::string& dir) {
  std::vector<OutputFile> files;
  for (std::size_t c = 0; c < scene.characters.size(); ++c)
    for (const OutputFormat& f : output_formats())
      if (f.in_folder && f.scope == OutputScope::character)
        files.push_back(
            {folder_file_path(dir, scene.characters[c].name, f), &f, static_cast<int>(c)});
  for (const OutputFormat& f : output_formats())
    if (f.in_folder && f.scope == OutputScope::scene)
      files.push_back({folder_file_path(dir, "", f), &f, -1});
  return files;
}

std::vector<OutputFile> clip_folder_files(const std::string& dir, const std::string& character,
                                          std::span<const OutputFormat* const> formats) {
  auto chosen = [&](const OutputFormat& row) {
    for (const OutputFormat* f : formats)
      if (f == &row || (f->folder_companion && row.name == std::string_view(f->folder_companion)))
        return true;
    return false;
  };
  std::vector<OutputFile> files;
  for (const OutputFormat& f : output_formats())
    if (f.scope == OutputScope::character && chosen(f))
      files.push_back({folder_file_path(dir, character, f), &f, 0});
  return files;
}

namespace {

std::string flag_or_name(const OutputFormat& f) { return f.flag ? f.flag : f.name; }

}  // namespace

Expected<void> guard_outputs(const std::vector<OutputFile>& outputs,
                             const std::vector<std::string>& inputs,
                             const ConfirmReplace& confirm) {
  std::vector<FileIdentity> out_id, in_id;
  out_id.reserve(outputs.size());
  in_id.reserve(inputs.size());
  for (const OutputFile& out : outputs) out_id.push_back(file_identity(out.path));
  for (const std::string& in : inputs)
    in_id.push_back(in.empty() ? FileIdentity{} : file_identity(in));
  for (std::size_t o = 0; o < outputs.size(); ++o)
    for (std::size_t i = 0; i < inputs.size(); ++i)
      if (!inputs[i].empty() && same_file(out_id[o], in_id[i]))
        return Error{"", 0, "output " + outputs[o].path + " is an input (" + inputs[i] + ")"};
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j)
      if (same_file(out_id[i], out_id[j]))
        return Error{"", 0,
                     "--" + flag_or_name(*outputs[i].format) + " and --" +
                         flag_or_name(*outputs[j].format) + " are the same file"};
  if (!confirm) return {};
  std::vector<std::string> existing;
  std::error_code ec;
  for (const OutputFile& out : outputs)
    if (std::filesystem::exists(out.path, ec)) existing.push_back(out.path);
  if (existing.empty()) return {};
  const std::string question =
      outputs.size() == 1
          ? existing.front() + " exists. Replace it?"
          : std::to_string(existing.size()) + " of the " + std::to_string(outputs.size()) +
                " files in " + std::filesystem::path(outputs.front().path).parent_path().string() +
                " exist. Replace them?";
  if (!confirm(question)) return Error{"", 0, "not replaced"};
  return {};
}

Expected<void> write_outputs(const Scene& scene, const std::vector<const Motion*>& motions,
                             const std::vector<const CharacterGaze*>& gaze,
                             const std::vector<OutputFile>& outputs, double metres_per_unit,
                             std::vector<FileWrite> extra, const GazeProgress* progress) {
  // The files are independent: each is made on its own core. The streamed ones first (they
  // are made as they are written), then the scene's own (the largest), so that no large file
  // is left to one core at the end.
  std::vector<std::size_t> order;
  order.reserve(outputs.size());
  auto rank = [](const OutputFile& o) {
    return o.format->streamed ? 0 : o.format->scope == OutputScope::scene ? 1 : 2;
  };
  for (int r = 0; r < 3; ++r)
    for (std::size_t i = 0; i < outputs.size(); ++i)
      if (rank(outputs[i]) == r) order.push_back(i);
  std::vector<FileWrite> files(outputs.size());
  parallel_for(order.size(), [&](std::size_t k) {
    const std::size_t i = order[k];
    const OutputFile& out = outputs[i];
    // A format made whole needs the whole run.
    if (progress && !out.format->streamed) progress->wait_all();
    const OutputContext context{scene,   out.character,   motions, gaze,
                                outputs, metres_per_unit, progress};
    files[i] = {out.path, out.format->write(context)};
  });
  for (FileWrite& f : extra) files.push_back(std::move(f));
  return write_files_atomic(files);
}

Expected<void> write_outputs(const Scene& scene, const std::vector<CharacterGaze>& gaze,
                             const std::vector<OutputFile>& outputs, double metres_per_unit,
                             std::vector<FileWrite> extra, const GazeProgress* progress) {
  std::vector<const Motion*> motions;
  std::vector<const CharacterGaze*> tracks;
  for (std::size_t c = 0; c < scene.characters.size() && c < gaze.size(); ++c) {
    motions.push_back(&scene.characters[c].motion);
    tracks.push_back(&gaze[c]);
  }
  return write_outputs(scene, motions, tracks, outputs, metres_per_unit, std::move(extra),
                       progress);
}

}  // namespace glance
