#include "augment_scene.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "clip_loader.h"
#include "core/augment/scene_augment.h"
#include "core/io/amc_writer.h"
#include "core/io/eye_csv_writer.h"
#include "core/io/file_io.h"
#include "core/io/scene_reader.h"

namespace glance::cli {

namespace {

int usage_error(const std::string& message) {
  report("augment: " + message);
  std::fputs("(glance-cli augment --help for usage)\n", stderr);
  return 2;
}

}  // namespace

int run_augment_scene(const Args& args, const GazeParams& params) {
  for (const char* single : {"asf", "amc", "env", "out-amc", "out-eyes"})
    if (args.get(single))
      return usage_error(std::string("--") + single +
                         " cannot be used with --scene (the scene file names the files)");
  if (!args.get("out-dir")) return usage_error("--scene needs --out-dir");
  const std::string scene_path = *args.get("scene");
  const std::string out_dir = *args.get("out-dir");
  SceneGazeOptions options;
  options.character_targets = !args.has("no-character-targets");

  auto scene = load_scene_file(scene_path);
  if (!scene) {
    report(scene.error().str());
    return 2;
  }
  for (const SceneCharacter& c : scene->characters)
    for (const std::string& w : c.motion.warnings)
      std::fprintf(stderr, "glance-cli: %s: warning: %s\n", c.amc_path.c_str(), w.c_str());

  // Every output, checked against every input before anything is computed or written.
  namespace fs = std::filesystem;
  std::vector<std::string> inputs = {scene_path};
  if (!scene->environment_path.empty()) inputs.push_back(scene->environment_path);
  for (const SceneCharacter& c : scene->characters) {
    inputs.push_back(c.asf_path);
    inputs.push_back(c.amc_path);
  }
  std::vector<std::string> amc_out, eyes_out;
  for (const SceneCharacter& c : scene->characters) {
    amc_out.push_back((fs::path(out_dir) / (c.name + ".amc")).string());
    eyes_out.push_back((fs::path(out_dir) / (c.name + "-eyes.csv")).string());
  }
  for (const std::vector<std::string>* outs : {&amc_out, &eyes_out})
    for (const std::string& out : *outs)
      for (const std::string& in : inputs)
        if (same_file(out, in)) return usage_error("output " + out + " is an input (" + in + ")");

  // The scene was loaded for this run only: its motions are rewritten in place.
  auto results = augment_scene_in_place(*scene, params, options);
  if (!results) {
    report("augment: " + results.error().str());
    return 2;
  }

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir, ec)) {
    report(out_dir + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));
    return 1;
  }
  for (size_t c = 0; c < results->size(); ++c) {
    const SceneCharacterTrack& r = (*results)[c];
    const SceneCharacter& sc = scene->characters[c];
    auto w1 = write_amc_file(amc_out[c], sc.motion, sc.skeleton);
    if (!w1) {
      report(w1.error().str());
      return 1;
    }
    auto w2 = write_file_atomic(eyes_out[c],
                                format_eye_csv(r.track, sc.motion.frame_numbers, r.target_names,
                                               eye_csv_has_blink(params.model)));
    if (!w2) {
      report(w2.error().str());
      return 1;
    }
  }
  return 0;
}

}  // namespace glance::cli
