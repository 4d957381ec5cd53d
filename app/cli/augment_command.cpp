// glance-cli augment: adds head and eye gaze to a clip, to every character of a scene or to
// every clip of a folder (augment_batch.h), and writes the outputs of the core's output list.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <vector>

#include "args.h"
#include "augment_batch.h"
#include "clip_loader.h"
#include "commands.h"
#include "core/evaluate/augment.h"
#include "core/gaze/gaze_params.h"
#include "core/gaze/infer/scene_inference.h"
#include "core/gaze/thesis_params.h"
#include "core/io/environment_writer.h"
#include "core/io/file_io.h"
#include "core/output/output_files.h"
#include "core/output/output_formats.h"
#include "core/scene/figure_size.h"
#include "core/util/parallel_for.h"
#include "gaze_flags.h"
#include "inference_flags.h"
#include "scene_args.h"

namespace glance::cli {

namespace {

const char* kUsage =
    "usage: glance-cli augment --asf A.asf --amc M.amc [--env E.environment]\n"
    "                          (--out-amc O.amc | --out-eyes O.csv | other --out-* ...) [options]\n"
    "       glance-cli augment --scene S.scene --out-dir D [options]\n"
    "       glance-cli augment --batch DIR --out-dir D [--jobs N] [--env-dir E] [--dry-run]\n"
    "                          [--out-amc --out-eyes ...] [options]\n"
    "\n"
    "Adds head and eye gaze toward the objects of an environment file to a clip: the output\n"
    "AMC differs from the input only on the head bone's lines (natural model: the neck\n"
    "chain's, lowerneck/upperneck/head, and, for turns beyond --torso-threshold, the\n"
    "torso's, thorax/upperback); the eye CSV has one row per\n"
    "frame (angles in degrees, yaw positive to the character's left, pitch positive up).\n"
    "Without --env, or with nothing ever in view, the output AMC equals the input.\n"
    "\n"
    "  --env FILE         objects: '<frame> <name> <x> <y> <z> <size>' lines (keys), or\n"
    "                     'attach <name> <bone> <dx> <dy> <dz> <size> [<first> <last>]' (carried\n"
    "                     by a bone: its end plus the offset in its axis frame; in a scene's\n"
    "                     environment <character>/<bone>); directives 'look <first> <last>\n"
    "                     <name>' (fixate it on those AMC frames), 'ignore <first> <last> <name>'\n"
    "                     (never choose it), 'priority <name> <factor>' (scale its attention\n"
    "                     weight; 0 removes it), the later line winning; in a scene's\n"
    "                     environment a look or ignore line may end with a character's name:\n"
    "                     it then directs that character's gaze alone; '#' comments\n";

const char* kGazeOptions =
    "  --model thesis     gaze model: thesis, or natural (its options are listed below)\n"
    "  --head-forward V   override the head's forward axis in its local frame: x,y,z or +z, -x..\n"
    "  --head-up V        override the head's up axis in its local frame (same forms)\n";

const char* kInference =
    "\n"
    "Gaze inferred from the captured motion (no environment needed):\n"
    "  --infer-gaze       finds the actor's gaze shifts in the captured head's rotation on the\n"
    "                     torso and the torso's heading (thresholds: --infer-* below), places a\n"
    "                     target after each (an --env object within --infer-snap degrees of the\n"
    "                     head's forward ray, else where the ray meets the ground within 40 head\n"
    "                     lengths, else 30 head lengths ahead), names them gaze1, gaze2, ... and\n"
    "                     gazes at them with the natural model: the eyes start --head-latency\n"
    "                     before the captured head. The head stays as captured (--keep-head 1):\n"
    "                     the output AMC equals the input\n"
    "  --adjust-head      with --infer-gaze: the natural model's head turn applies on top\n"
    "  --out-env F        with --infer-gaze: the environment gazed at (the --env objects and the\n"
    "                     inferred targets) as an .environment file to edit; augment --env F\n"
    "                     --model natural --keep-head 1 (without --adjust-head: --keep-head 0)\n"
    "                     gives the same eye file byte for byte\n";

const char* kScenes =
    "\n"
    "Scenes: glance-cli augment --scene S.scene --out-dir D [options]\n"
    "  runs the model for every character of the scene, with the options above, and writes\n"
    "  every output below as D/<character><suffix>: D/<character>.amc (the character's clip,\n"
    "  gaze applied) and D/<character>-eyes.csv (the eye CSV; positions in the scene's world\n"
    "  coordinates); D is created if missing. Other characters' heads are attention\n"
    "  targets, named after them in the target column.\n"
    "  --no-character-targets   only the environment's objects are targets\n";

const char* kBatch =
    "\n"
    "Folders of clips: glance-cli augment --batch DIR --out-dir D [options]\n"
    "  every *.amc under DIR (sub-folders included) is a clip, run with the options above and\n"
    "  written as D/<its folder below DIR>/<base><suffix>: by default <base>.amc and\n"
    "  <base>-eyes.csv. Here the --out-* flags take no value: each chooses its format, and\n"
    "  then only the formats chosen are written (--out-bvh <base>.bvh, --out-gltf <base>.glb,\n"
    "  --out-asf the pair <base>-eyebones.asf and <base>-eyebones.amc). Each file has the bytes\n"
    "  of a single run with the same flags and environment.\n"
    "  Skeleton: <base>.asf beside the clip; else, for a CMU name <subject>_<take>.amc,\n"
    "  <subject>.asf (for <subject>_<take>-<what>.amc first <subject>-<what>.asf); else the\n"
    "  folder's only .asf. Environment: <base>.environment beside the clip, else\n"
    "  E/<folder>/<base>.environment, else E/<base>.environment (--env-dir E), else none.\n"
    "  --jobs N           clips at once, each on one core (default: the number of cores)\n"
    "  --env-dir E        the folder of environments for clips without one beside them\n"
    "  --dry-run          list each clip, its skeleton, environment and outputs; write nothing\n"
    "  A clip that fails prints one 'file:line: message' line and the others go on; a summary\n"
    "  line ends the run, and on a terminal a progress bar shows clips done, MB/s and the time\n"
    "  left. Files already in D are replaced; an input is never. Exit status 2 when a clip\n"
    "  failed (or DIR has none), else 0.\n";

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

int usage_error(const std::string& message) { return cli::usage_error("augment", message); }

// Whether argv asks for a folder of clips: its --out-* flags then take no value.
bool wants_batch(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (std::string_view a = argv[i]; a == "--batch" || a.starts_with("--batch=")) return true;
  return false;
}

// The formats a batch writes: those whose --out-* flag is given, else the AMC and the eye file.
std::vector<const OutputFormat*> batch_formats(const Args& args) {
  std::vector<const OutputFormat*> formats;
  for (const OutputFormat& f : output_formats())
    if (f.flag && args.has(f.flag)) formats.push_back(&f);
  if (formats.empty())
    for (const char* name : {"amc", "eyes"}) formats.push_back(find_output_format(name));
  return formats;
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

// The comment the written environment starts with: what it is and how to get its eyes again.
std::string inference_header(const Scene& scene, const GazeParams& p) {
  std::string out = scene.environment.header;
  out += "# gaze1, gaze2, ...: targets inferred from the captured motion by glance-cli augment\n";
  out += "# --infer-gaze";
  out += p.natural.keep_head != 0.0 ? "" : " --adjust-head";
  out += ". The same eyes: glance-cli augment --env <this file> --model natural --keep-head ";
  out += p.natural.keep_head != 0.0 ? "1\n" : "0\n";
  out += "# (with the same other gaze flags); edit the targets in the viewer, then run that.\n";
  return out;
}

// Where a metric export (BVH, glTF, eye bones) takes each skeleton's own unit: says so for a
// skeleton that unit makes no person's size.
void warn_figure_sizes(const Scene& scene, const std::vector<OutputFile>& outputs,
                       double metres_per_unit) {
  if (metres_per_unit > 0.0) return;  // the scale was given
  bool metric = false;
  for (const OutputFile& o : outputs) metric = metric || writes_metric_lengths(*o.format);
  if (!metric) return;
  for (const Error& w : figure_size_warnings(scene))
    std::fprintf(stderr, "glance-cli: %s: warning: %s\n", w.file.c_str(), w.message.c_str());
}

}  // namespace

int run_augment(int argc, char** argv) {
  const bool batch = wants_batch(argc, argv);
  std::set<std::string> options = {"out-dir", "metres-per-unit", "batch",
                                   "jobs",    "env-dir",         "out-env"};
  std::set<std::string> switches = {"help", "no-character-targets", "dry-run", "infer-gaze",
                                    "adjust-head"};
  add_scene_options(options);
  for (const OutputFormat& f : output_formats())
    if (f.flag) (batch ? switches : options).insert(f.flag);
  add_gaze_options(options);
  Args args(options, switches);
  if (!args.parse(argc, argv, 2)) return usage_error(args.error());
  if (args.has("help")) {
    std::fputs(kUsage, stdout);
    std::fputs(thesis_params_help().c_str(), stdout);
    std::fputs(kGazeOptions, stdout);
    std::fputs(outputs_help().c_str(), stdout);
    std::fputs(kInference, stdout);
    std::fputs(kScenes, stdout);
    std::fputs(kBatch, stdout);
    std::fputs(kExit, stdout);
    std::fputs(natural_params_help().c_str(), stdout);
    return 0;
  }
  if (!args.positional().empty())
    return usage_error("unexpected argument '" + args.positional().front() + "'");
  if (batch) {
    for (const char* flag : {"asf", "amc", "env", "scene", "no-character-targets"})
      if (args.has(flag))
        return usage_error(std::string("--") + flag +
                           " cannot be used with --batch (every clip of the folder is one run)");
    if (!args.get("out-dir")) return usage_error("--batch needs --out-dir");
  } else if (args.has("jobs") || args.has("env-dir") || args.has("dry-run")) {
    return usage_error("--jobs, --env-dir and --dry-run need --batch");
  }
  const bool multi = args.has("scene");
  if (!batch && !multi && args.get("out-dir"))
    return usage_error("--out-dir needs --scene or --batch");
  if (!multi && args.has("no-character-targets"))
    return usage_error("--no-character-targets needs --scene");
  if (!multi && !batch) {
    for (const char* required : {"asf", "amc"})
      if (!args.get(required)) return usage_error(std::string("needs --") + required);
    if (clip_outputs(args).empty() && !args.get("out-env"))
      return usage_error("needs at least one output: " + output_flags() +
                         (args.has("infer-gaze") ? " or --out-env" : ""));
    if (std::string missing = missing_companion(clip_outputs(args)); !missing.empty())
      return usage_error(missing);
  }

  GazeParams p;
  if (std::string error; !read_gaze_params(args, p, error)) return usage_error(error);
  if (std::string bad = apply_inference_flags(args, batch, p); !bad.empty())
    return usage_error(bad);
  const std::optional<std::string> out_env = args.get("out-env");
  double metres_per_unit = 0.0;
  if (!args.number("metres-per-unit", 0.0, metres_per_unit)) return usage_error(args.error());
  if (args.get("metres-per-unit") && !(metres_per_unit > 0.0))
    return usage_error("--metres-per-unit must be > 0");
  if (batch) {
    long jobs = 0;
    if (!args.integer("jobs", machine_cores(), jobs)) return usage_error(args.error());
    if (jobs < 1 || jobs > 1024) return usage_error("--jobs must be from 1 to 1024");
    return run_augment_batch({*args.get("batch"), *args.get("out-dir"), args.get_or("env-dir", ""),
                              batch_formats(args), p, metres_per_unit,
                              static_cast<std::size_t>(jobs), args.has("dry-run"),
                              stderr_is_terminal()});
  }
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
  warn_figure_sizes(*scene, outputs, metres_per_unit);
  std::vector<FileWrite> extra;
  if (out_env) {
    for (const std::string& input : scene->input_paths())
      if (same_file(*out_env, input))
        return usage_error("output " + *out_env + " is an input (" + input + ")");
    for (const OutputFile& o : outputs)
      if (same_file(*out_env, o.path))
        return usage_error("--out-env and --" +
                           std::string(o.format->flag ? o.format->flag : o.format->name) +
                           " are the same file");
  }
  if (args.has("infer-gaze")) {
    if (auto inferred = add_inferred_gaze(*scene); !inferred) {
      report(inferred.error().str());
      return 2;
    }
    scene->environment.header = inference_header(*scene, p);
    if (out_env)
      extra.push_back({*out_env, FileContent::of_text(format_environment(scene->environment))});
  }

  // The scene was loaded for this run only: its motions are rewritten in place.
  auto run = SceneGazeRun::create(*scene);
  if (!run) {
    report("augment: " + run.error().str());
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
  // The files are made and written on other threads while the gaze runs here, each stretch of
  // frames as soon as it is gazed.
  GazeProgress progress(run->frame_counts());
  Expected<void> written;
  std::thread writer([&] {
    written = write_outputs(*scene, run->results(), outputs, metres_per_unit, std::move(extra),
                            &progress);
  });
  run->run(&progress);
  writer.join();
  if (!written) {
    report(written.error().str());
    return 1;
  }
  return 0;
}

}  // namespace glance::cli
