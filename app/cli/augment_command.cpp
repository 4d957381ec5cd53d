// glance-cli augment: adds the thesis' head and eye gaze to a clip (issue 3).

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "args.h"
#include "augment_scene.h"
#include "clip_loader.h"
#include "commands.h"
#include "core/augment/augment.h"
#include "core/gaze/gaze_params.h"
#include "core/gaze/thesis_params.h"
#include "core/io/amc_writer.h"
#include "core/io/environment_reader.h"
#include "core/io/environment_track.h"
#include "core/io/eye_csv_writer.h"
#include "core/io/file_io.h"
#include "gaze_flags.h"

#include <glm/geometric.hpp>

namespace glance::cli {

namespace {

// Up to the thesis parameters' lines.
const char* kHelpHead =
    "usage: glance-cli augment --asf A.asf --amc M.amc [--env E.environment]\n"
    "                          --out-amc O.amc --out-eyes O.csv [options]\n"
    "\n"
    "Adds head and eye gaze toward the objects of an environment file to a clip: the output\n"
    "AMC differs from the input only on the head bone's lines (natural model: the neck\n"
    "chain's, lowerneck/upperneck/head); the eye CSV has one row per\n"
    "frame (angles in degrees, yaw positive to the character's left, pitch positive up).\n"
    "Without --env, or with nothing ever in view, the output AMC equals the input.\n"
    "\n"
    "  --env FILE         objects: '<frame> <name> <x> <y> <z> <size>' lines, '#' comments\n";

// After the thesis parameters' lines (thesis_params_help()).
const char* kHelpTail =
    "  --model thesis     gaze model: thesis, or natural (its options are listed below)\n"
    "  --head-forward V   override the head's forward axis in its local frame: x,y,z or +z, -x..\n"
    "  --head-up V        override the head's up axis in its local frame (same forms)\n"
    "\n"
    "Scenes (issue 5): glance-cli augment --scene S.scene --out-dir D [options]\n"
    "  runs the model for every character of the scene, with the options above, and writes\n"
    "  D/<character>.amc (the character's clip, gaze applied) and D/<character>-eyes.csv\n"
    "  (the eye CSV; positions in the scene's world coordinates); D is created if missing.\n"
    "  Other characters' heads are attention targets, named after them in the target column.\n"
    "  --no-character-targets   only the environment's objects are targets\n"
    "\n"
    "Outputs are written atomically; an output path equal to an input is refused.\n"
    "Exit status: 0 done, 1 a write failed, 2 bad usage or bad input.\n";

int usage_error(const std::string& message) {
  report("augment: " + message);
  std::fputs("(glance-cli augment --help for usage)\n", stderr);
  return 2;
}

}  // namespace

int run_augment(int argc, char** argv) {
  std::set<std::string> options = {"asf", "amc", "env", "out-amc", "out-eyes", "scene", "out-dir"};
  add_gaze_options(options);
  Args args(options, {"help", "no-character-targets"});
  if (!args.parse(argc, argv, 2)) return usage_error(args.error());
  if (args.has("help")) {
    std::fputs(kHelpHead, stdout);
    std::fputs(thesis_params_help().c_str(), stdout);
    std::fputs(kHelpTail, stdout);
    std::fputs(natural_params_help().c_str(), stdout);
    return 0;
  }
  if (!args.positional().empty())
    return usage_error("unexpected argument '" + args.positional().front() + "'");
  if (!args.get("scene") && (args.get("out-dir") || args.has("no-character-targets")))
    return usage_error("--out-dir and --no-character-targets need --scene");
  for (const char* required : {"asf", "amc", "out-amc", "out-eyes"})
    if (!args.get("scene") && !args.get(required))
      return usage_error(std::string("needs --") + required);

  GazeParams p;
  if (std::string error; !read_gaze_params(args, p, error)) return usage_error(error);
  if (args.get("scene")) return run_augment_scene(args, p);

  const std::string asf = *args.get("asf"), amc = *args.get("amc");
  const std::string out_amc = *args.get("out-amc"), out_eyes = *args.get("out-eyes");
  const std::string env_path = args.get_or("env", "");
  std::vector<std::string> inputs = {asf, amc};
  if (!env_path.empty()) inputs.push_back(env_path);
  for (const std::string* out : {&out_amc, &out_eyes})
    for (const std::string& in : inputs)
      if (same_file(*out, in)) return usage_error("output " + *out + " is an input (" + in + ")");
  if (same_file(out_amc, out_eyes))
    return usage_error("--out-amc and --out-eyes are the same file");

  auto skeleton = load_skeleton_or_report(asf);
  if (!skeleton) return 2;
  auto motion = load_motion_or_report(amc, *skeleton);
  if (!motion) return 2;
  EnvironmentTrack objects = empty_environment_track(motion->frame_count());
  if (!env_path.empty()) {
    auto env = load_environment(env_path);
    if (!env) {
      report(env.error().str());
      return 2;
    }
    objects = sample_environment(*env, motion->frame_numbers, p.fps);
  }

  auto track = augment_motion(*skeleton, objects, p, *motion);
  if (!track) {
    report("augment: " + track.error().str());
    return 2;
  }
  auto w1 = write_amc_file(out_amc, *motion, *skeleton);
  if (!w1) {
    report(w1.error().str());
    return 1;
  }
  auto w2 = write_file_atomic(out_eyes, format_eye_csv(*track, motion->frame_numbers, objects.names,
                                                       eye_csv_has_blink(p.model)));
  if (!w2) {
    report(w2.error().str());
    return 1;
  }
  return 0;
}

}  // namespace glance::cli
