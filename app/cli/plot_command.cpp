// glance-cli plot: the viewer's curves panel drawn offscreen (OSMesa) into a PNG -- the same
// track, layout and drawing code (ui/curves) and the same renderer (PanelRenderer).

#include <cstdio>
#include <set>
#include <string>

#include "args.h"
#include "clip_loader.h"
#include "commands.h"
#include "core/gaze/infer/scene_inference.h"
#include "core/gaze/thesis_params.h"
#include "core/io/file_io.h"
#include "gaze_flags.h"
#include "inference_flags.h"
#include "scene_args.h"
#include "ui/curves/curve_layout.h"
#include "ui/curves/curve_panel_draw.h"
#include "ui/curves/curve_track.h"
#include "ui/render/offscreen/offscreen_panel.h"

namespace glance::cli {

namespace {

const char* kHelpHead =
    "usage: glance-cli plot (--asf A.asf --amc M.amc [--env E.environment] | --scene S.scene)\n"
    "                       --out curves.png [--width 1600 --height 600] [--frames A:B]\n"
    "                       [--character NAME] [--infer-gaze [--adjust-head]] [gaze options]\n"
    "\n"
    "Draws the viewer's curves panel for the whole clip into a PNG through OSMesa (no display\n"
    "needed): the head turn the gaze adds (yaw, pitch), the head's heading and pitch in the\n"
    "world before and after it, each eye's yaw and pitch relative to the head with the range\n"
    "beyond the eye limit shaded, the blink (natural model), and one row per target, in the\n"
    "viewport's colour of the object, with a bar where it is fixated and look / ignore\n"
    "directives hatched. Axes in degrees and seconds. Where the gaze was inferred from the\n"
    "motion (--infer-gaze, or an environment holding inferred targets gaze1, gaze2, ...), each\n"
    "shift the inference detects is a violet band from its onset to where the head settled,\n"
    "labelled with its target, over a lane of the head's speed on the torso with the onset\n"
    "threshold (--infer-onset-velocity) drawn.\n"
    "\n"
    "  --out F            the PNG (written atomically; an input path is refused)\n"
    "  --width 1600 --height 600   image size in pixels\n"
    "  --frames A:B       only AMC frames A to B (a scene's frames count from 1)\n"
    "  --character NAME   in a scene, whose gaze (default: the first character)\n"
    "  --no-character-targets   in a scene, only the environment's objects are targets\n"
    "  --infer-gaze       plot the gaze glance-cli augment --infer-gaze makes: targets inferred\n"
    "                     from the captured motion, the natural model, the head as captured\n"
    "  --adjust-head      with --infer-gaze: the natural model's head turn applies on top\n";

const char* kHelpTail =
    "  --model --head-forward --head-up and the natural model's flags: as in glance-cli\n"
    "  augment (its --help lists them)\n"
    "\n"
    "Exit status: 0 done, 1 rendering or writing failed, 2 bad usage or bad input.\n";

int usage_error(const std::string& message) { return cli::usage_error("plot", message); }

// The scene frame index of frame number `f` (a clip's AMC number, a scene's count from 1).
int frame_index(const Scene& scene, long f) {
  if (scene.is_multi()) return f >= 1 && f <= scene.frame_count() ? static_cast<int>(f) - 1 : -1;
  return scene.characters.front().motion.find_frame(static_cast<int>(f));
}

}  // namespace

int run_plot(int argc, char** argv) {
  std::set<std::string> options = {"out", "width", "height", "frames", "character"};
  add_scene_options(options);
  add_gaze_options(options);
  Args args(options, {"help", "no-character-targets", "infer-gaze", "adjust-head"});
  if (!args.parse(argc, argv, 2)) return usage_error(args.error());
  if (args.has("help")) {
    std::fputs(kHelpHead, stdout);
    std::fputs(thesis_params_help().c_str(), stdout);
    std::fputs(kHelpTail, stdout);
    return 0;
  }
  if (!args.positional().empty())
    return usage_error("unexpected argument '" + args.positional().front() + "'");
  const bool multi = args.has("scene");
  if (multi && (args.has("asf") || args.has("amc") || args.has("env")))
    return usage_error("--scene names its own files (no --asf, --amc or --env)");
  if (!multi) {
    for (const char* required : {"asf", "amc"})
      if (!args.get(required)) return usage_error(std::string("needs --") + required);
    for (const char* flag : {"character", "no-character-targets"})
      if (args.has(flag)) return usage_error(std::string("--") + flag + " needs --scene");
  }
  if (!args.get("out")) return usage_error("needs --out FILE.png");
  long width = 0, height = 0;
  if (!args.integer("width", 1600, width) || !args.integer("height", 600, height))
    return usage_error(args.error());
  if (width < 200 || height < 120 || width > 16384 || height > 16384)
    return usage_error("--width must lie in [200, 16384] and --height in [120, 16384]");
  GazeParams params;
  if (std::string error; !read_gaze_params(args, params, error)) return usage_error(error);
  if (std::string bad = apply_inference_flags(args, false, params); !bad.empty())
    return usage_error(bad);

  auto scene = load_scene_or_report(scene_files(args), params, FileAccess::copy);
  if (!scene) return 2;
  scene->options.character_targets = !args.has("no-character-targets");
  const std::string out = *args.get("out");
  for (const std::string& input : scene->input_paths())
    if (same_file(out, input)) return usage_error("--out " + out + " is an input");
  int character = 0;
  if (const auto name = args.get("character")) {
    character = scene->find(*name);
    if (character < 0) return usage_error("no character '" + *name + "' in " + scene->file);
  }
  if (args.has("infer-gaze")) {
    if (auto inferred = add_inferred_gaze(*scene); !inferred) {
      report(inferred.error().str());
      return 2;
    }
  }
  curves::TimeSpan span{-0.5, scene->frame_count() - 0.5};
  if (const auto frames = args.get("frames")) {
    long a = 0, b = 0;
    if (!parse_frame_range(*frames, a, b))
      return usage_error("--frames: expected A:B with A <= B, got '" + *frames + "'");
    const int first = frame_index(*scene, a), last = frame_index(*scene, b);
    if (first < 0 || last < 0)
      return usage_error("no frame numbered " + std::to_string(first < 0 ? a : b) +
                         (multi ? " in the scene" : " in the clip"));
    span = {first - 0.5, last + 0.5};
  }

  curves::CurveTrack track;
  if (auto done = curves::compute_curve_track(*scene, character, track); !done) {
    report(done.error().str());
    return 2;
  }
  curves::CurveLayout layout;
  curves::layout_curves(track, span, static_cast<int>(width), static_cast<int>(height), layout);
  curves::CurvePanelState state;
  state.current_frame = -1;  // no marker in a plot
  render::PanelDrawList list;
  curves::draw_curve_panel(track, layout, state, list);
  std::string error;
  if (!render::render_panel_to_png(list, static_cast<int>(width), static_cast<int>(height), out,
                                   error)) {
    report("plot: " + error);
    return 1;
  }
  return 0;
}

}  // namespace glance::cli
