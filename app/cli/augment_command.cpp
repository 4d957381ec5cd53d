// glance-cli augment: adds head and eye gaze to a clip or to every character of a scene, and
// writes the outputs of the core's output list.

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "args.h"
#include "clip_loader.h"
#include "commands.h"
#include "core/evaluate/augment.h"
#include "core/gaze/gaze_params.h"
#include "core/gaze/thesis_params.h"
#include "core/output/output_files.h"
#include "core/output/output_formats.h"
#include "gaze_flags.h"
#include "scene_args.h"

namespace glance::cli {

namespace {

const char* kUsage =
    "usage: glance-cli augment --asf A.asf --amc M.amc [--env E.environment]\n"
    "                          (--out-amc O.amc | --out-eyes O.csv | other --out-* ...) [options]\n"
    "       glance-cli augment --scene S.scene --out-dir D [options]\n"
    "\n"
    "Adds head and eye gaze toward the objects of an environment file to a clip: the output\n"
    "AMC differs from the input only on the head bone's lines (natural model: the neck\n"
    "chain's, lowerneck/upperneck/head); the eye CSV has one row per\n"
    "frame (angles in degrees, yaw positive to the character's left, pitch positive up).\n"
    "Without --env, or with nothing ever in view, the output AMC equals the input.\n"
    "\n"
    "  --env FILE         objects: '<frame> <name> <x> <y> <z> <size>' lines (keys), or\n"
    "                     'attach <name> <bone> <dx> <dy> <dz> <size> [<first> <last>]' (carried\n"
    "                     by a bone: its end plus the offset in its axis frame; in a scene's\n"
    "                     environment <character>/<bone>); '#' comments\n";

const char* kGazeOptions =
    "  --model thesis     gaze model: thesis, or natural (its options are listed below)\n"
    "  --head-forward V   override the head's forward axis in its local frame: x,y,z or +z, -x..\n"
    "  --head-up V        override the head's up axis in its local frame (same forms)\n";

const char* kScenes =
    "\n"
    "Scenes: glance-cli augment --scene S.scene --out-dir D [options]\n"
    "  runs the model for every character of the scene, with the options above, and writes\n"
    "  every output below as D/<character><suffix>: D/<character>.amc (the character's clip,\n"
    "  gaze applied) and D/<character>-eyes.csv (the eye CSV; positions in the scene's world\n"
    "  coordinates); D is created if missing. Other characters' heads are attention\n"
    "  targets, named after them in the target column.\n"
    "  --no-character-targets   only the environment's objects are targets\n";

const char* kExit =
    "\n"
    "Outputs are written atomically; an output path equal to an input is refused.\n"
    "Exit status: 0 done, 1 a write failed, 2 bad usage or bad input.\n";

// The --out-* lines, from the output list.
std::string outputs_help() {
  std::string out = "\nOutputs (a lone clip needs at least one):\n";
  char line[256];
  for (const OutputFormat& f : output_formats()) {
    const bool in_folder = f.in_folder;
    const std::string folder_name = f.scope == OutputScope::scene
                                        ? std::string("D/") + f.suffix
                                        : std::string("D/<character>") + f.suffix;
    if (f.flag)
      std::snprintf(line, sizeof line, "  --%-16s %s%s%s\n", (std::string(f.flag) + " F").c_str(),
                    f.help, in_folder ? "; in a scene " : "", in_folder ? folder_name.c_str() : "");
    else
      std::snprintf(line, sizeof line, "  %-18s %s (scenes only)\n", folder_name.c_str(), f.help);
    out += line;
  }
  out +=
      "  --metres-per-unit X  metres per ASF length unit in the BVH and glTF files\n"
      "                     (default 0.0254 / the ASF's ':units length', the CMU convention)\n";
  return out;
}

int usage_error(const std::string& message) {
  report("augment: " + message);
  std::fputs("(glance-cli augment --help for usage)\n", stderr);
  return 2;
}

// A lone clip's outputs: the --out-* flags given.
std::vector<OutputFile> clip_outputs(const Args& args) {
  std::vector<OutputFile> outputs;
  for (const OutputFormat& f : output_formats())
    if (f.flag)
      if (auto path = args.get(f.flag)) outputs.push_back({*path, &f, 0});
  return outputs;
}

// "--out-amc, --out-eyes or --out-bvh": every output flag, for messages.
std::string output_flags() {
  std::vector<std::string> flags;
  for (const OutputFormat& f : output_formats())
    if (f.flag) flags.push_back(std::string("--") + f.flag);
  std::string out;
  for (std::size_t i = 0; i < flags.size(); ++i)
    out += (i == 0 ? "" : i + 1 == flags.size() ? " or " : ", ") + flags[i];
  return out;
}

// "--out-asf needs --out-amc" when an output's companion row (OutputFormat::needs) is not
// written too; empty when every output has its companion.
std::string missing_companion(const std::vector<OutputFile>& outputs) {
  for (const OutputFile& o : outputs) {
    if (!o.format->needs) continue;
    bool found = false;
    for (const OutputFile& other : outputs)
      found |= std::string_view(other.format->name) == o.format->needs;
    const OutputFormat* needed = find_output_format(o.format->needs);
    if (!found && needed && needed->flag)
      return std::string("--") + o.format->flag + " needs --" + needed->flag;
  }
  return "";
}

}  // namespace

int run_augment(int argc, char** argv) {
  std::set<std::string> options = {"out-dir", "metres-per-unit"};
  add_scene_options(options);
  for (const OutputFormat& f : output_formats())
    if (f.flag) options.insert(f.flag);
  add_gaze_options(options);
  Args args(options, {"help", "no-character-targets"});
  if (!args.parse(argc, argv, 2)) return usage_error(args.error());
  if (args.has("help")) {
    std::fputs(kUsage, stdout);
    std::fputs(thesis_params_help().c_str(), stdout);
    std::fputs(kGazeOptions, stdout);
    std::fputs(outputs_help().c_str(), stdout);
    std::fputs(kScenes, stdout);
    std::fputs(kExit, stdout);
    std::fputs(natural_params_help().c_str(), stdout);
    return 0;
  }
  if (!args.positional().empty())
    return usage_error("unexpected argument '" + args.positional().front() + "'");
  const bool multi = args.has("scene");
  if (!multi && (args.get("out-dir") || args.has("no-character-targets")))
    return usage_error("--out-dir and --no-character-targets need --scene");
  if (!multi) {
    for (const char* required : {"asf", "amc"})
      if (!args.get(required)) return usage_error(std::string("needs --") + required);
    if (clip_outputs(args).empty())
      return usage_error("needs at least one output: " + output_flags());
    if (std::string missing = missing_companion(clip_outputs(args)); !missing.empty())
      return usage_error(missing);
  }

  GazeParams p;
  if (std::string error; !read_gaze_params(args, p, error)) return usage_error(error);
  double metres_per_unit = 0.0;
  if (!args.number("metres-per-unit", 0.0, metres_per_unit)) return usage_error(args.error());
  if (args.get("metres-per-unit") && !(metres_per_unit > 0.0))
    return usage_error("--metres-per-unit must be > 0");
  std::vector<OutputFile> outputs;
  if (multi) {
    std::vector<std::string> single = {"asf", "amc", "env"};
    for (const OutputFormat& f : output_formats())
      if (f.flag) single.push_back(f.flag);
    for (const std::string& flag : single)
      if (args.get(flag))
        return usage_error("--" + flag +
                           " cannot be used with --scene (the scene file names the files)");
    if (!args.get("out-dir")) return usage_error("--scene needs --out-dir");
  } else {
    // A clip's outputs are checked against its inputs before anything is read.
    outputs = clip_outputs(args);
    const SceneFiles files = scene_files(args);
    if (auto guard = guard_outputs(outputs, {files.asf, files.amc, files.environment}); !guard)
      return usage_error(guard.error().str());
  }

  auto scene = load_scene_or_report(scene_files(args), p, FileAccess::map);  // short-lived
  if (!scene) return 2;
  const std::string out_dir = args.get_or("out-dir", "");
  if (multi) {
    scene->options.character_targets = !args.has("no-character-targets");
    outputs = scene_output_files(*scene, out_dir);
    if (auto guard = guard_outputs(outputs, scene->input_paths()); !guard)
      return usage_error(guard.error().str());
  }

  // The scene was loaded for this run only: its motions are rewritten in place.
  auto results = augment_scene_in_place(*scene);
  if (!results) {
    report("augment: " + results.error().str());
    return 2;
  }

  if (multi) {
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec || !std::filesystem::is_directory(out_dir, ec)) {
      report(out_dir + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));
      return 1;
    }
  }
  if (auto written = write_outputs(*scene, *results, outputs, metres_per_unit); !written) {
    report(written.error().str());
    return 1;
  }
  return 0;
}

}  // namespace glance::cli
