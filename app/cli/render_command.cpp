// glance-cli render: draws frames of a scene to PNG offscreen (OSMesa), with the viewer's
// renderer, scene builder and default camera.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "args.h"
#include "clip_loader.h"
#include "commands.h"
#include "core/gaze/gaze_params.h"
#include "core/gaze/natural/natural_params.h"
#include "core/gaze/thesis_params.h"
#include "gaze_flags.h"
#include "ui/render/offscreen/offscreen_renderer.h"
#include "ui/render/offscreen/png_writer.h"
#include "ui/scene/frame_evaluator.h"
#include "ui/scene/scene.h"
#include "ui/scene/scene_draw.h"
#include "ui/scene/scene_evaluator.h"

namespace glance::cli {

namespace {

// Up to the thesis parameters' lines.
const char* kHelpHead =
    "usage: glance-cli render (--asf A.asf --amc M.amc [--env E.environment] | --scene S.scene)\n"
    "                         (--frame N --out shot.png | --frames A:B --out-dir DIR) [options]\n"
    "\n"
    "Renders frames of the clip with the gaze model applied, as the viewer shows them, to PNG\n"
    "files through OSMesa (no display needed). Frames are AMC frame numbers (a scene's count\n"
    "from 1); --frames A:B\n"
    "writes DIR/frame_NNNNN.png for every frame from A to B inclusive. The camera is the\n"
    "viewer's default framing of the first frame.\n"
    "\n"
    "  --width 1280 --height 720   image size in pixels\n";

// After the thesis parameters' lines (thesis_params_help()).
const char* kHelpTail =
    "  --model --head-forward --head-up and the natural model's flags: as in glance-cli\n"
    "  augment (its --help lists them)\n"
    "  --ghost            also draw the original, unmodified motion\n"
    "  --fov              draw the field-of-view outline\n"
    "  --copies C         C copies of the character side by side (as glance --copies)\n"
    "  --benchmark-frames N   render N frames (gaze recomputed each frame), print frames/s\n"
    "\n"
    "Exit status: 0 done, 1 rendering or writing failed, 2 bad usage or bad input.\n";

int usage_error(const std::string& message) {
  report("render: " + message);
  std::fputs("(glance-cli render --help for usage)\n", stderr);
  return 2;
}

bool parse_range(const std::string& text, long& a, long& b) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) return false;
  char* end = nullptr;
  const std::string first = text.substr(0, colon), second = text.substr(colon + 1);
  a = std::strtol(first.c_str(), &end, 10);
  if (first.empty() || *end) return false;
  b = std::strtol(second.c_str(), &end, 10);
  if (second.empty() || *end) return false;
  return a <= b;
}

// Offsets of side-by-side copies: the same grid as the viewer's.
glm::dvec3 copy_offset(int c, int n, double height) {
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double gap = 1.1 * height;
  return {(c % cols - (cols - 1) * 0.5) * gap, 0.0, -(c / cols) * gap};
}

}  // namespace

int run_render(int argc, char** argv) {
  std::set<std::string> options = {"asf",   "amc",    "env",    "scene",
                                   "frame", "out",    "frames", "out-dir",
                                   "width", "height", "copies", "benchmark-frames"};
  add_gaze_options(options);
  Args args(options, {"help", "ghost", "fov"});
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
  if (multi && (args.has("asf") || args.has("amc") || args.has("env") || args.has("copies")))
    return usage_error("--scene names its own files (no --asf, --amc, --env or --copies)");
  if (!multi)
    for (const char* required : {"asf", "amc"})
      if (!args.get(required)) return usage_error(std::string("needs --") + required);
  const bool bench = args.has("benchmark-frames");
  const bool one = args.has("frame") || args.has("out");
  const bool many = args.has("frames") || args.has("out-dir");
  if (!bench && one == many)
    return usage_error("needs either --frame N --out FILE or --frames A:B --out-dir DIR");
  if (one && (!args.get("frame") || !args.get("out")))
    return usage_error("--frame and --out go together");
  if (many && (!args.get("frames") || !args.get("out-dir")))
    return usage_error("--frames and --out-dir go together");

  GazeParams p;
  if (std::string error; !read_gaze_params(args, p, error)) return usage_error(error);
  long width = 0, height = 0, copies = 1, bench_frames = 0;
  if (!args.integer("width", 1280, width) || !args.integer("height", 720, height) ||
      !args.integer("copies", 1, copies) || !args.integer("benchmark-frames", 0, bench_frames))
    return usage_error(args.error());
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    return usage_error("--width and --height must lie in [1, 16384]");
  if (copies < 1 || copies > 1024) return usage_error("--copies must lie in [1, 1024]");
  if (bench && bench_frames < 1) return usage_error("--benchmark-frames must be >= 1");

  auto loaded = multi ? scene::load_scene({"", "", "", *args.get("scene")}, p.fps)
                      : scene::load_scene(
                            {*args.get("asf"), *args.get("amc"), args.get_or("env", "")}, p.fps);
  if (!loaded) {
    report(loaded.error().str());
    return 2;
  }
  const scene::Scene& sc = *loaded;
  const int n = sc.frame_count();

  // Which clip frames to draw, and where.
  std::vector<int> frames;
  std::vector<std::string> outputs;
  if (one || many) {
    long a = 0, b = 0;
    if (one) {
      if (!args.integer("frame", 0, a)) return usage_error(args.error());
      b = a;
    } else if (!parse_range(*args.get("frames"), a, b)) {
      return usage_error("--frames: expected A:B with A <= B, got '" + *args.get("frames") + "'");
    }
    for (long f = a; f <= b; ++f) {
      // A clip's frames by their AMC numbers; a scene's counted from 1.
      const int index = multi ? (f >= 1 && f <= n ? static_cast<int>(f) - 1 : -1)
                              : sc.motion.find_frame(static_cast<int>(f));
      if (index < 0) return usage_error("no frame numbered " + std::to_string(f) + " in the clip");
      frames.push_back(index);
      if (one) {
        outputs.push_back(*args.get("out"));
      } else {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%05ld.png", f);
        outputs.push_back(*args.get("out-dir") + name);
      }
    }
  }

  scene::FrameEvaluator evaluator;
  scene::SceneEvaluator scene_evaluator;
  multi ? scene_evaluator.prepare(sc, p) : evaluator.prepare(sc, p);
  const std::string& gaze_error = multi ? scene_evaluator.gaze_error() : evaluator.gaze_error();
  if (!gaze_error.empty()) report("render: no gaze (" + gaze_error + "); drawing the motion only");
  scene::Layers layers;
  layers.ghost = args.has("ghost");
  layers.field_of_view = args.has("fov");
  const scene::DrawScale scale = scene::draw_scale(sc);
  std::vector<scene::FrameView> views(static_cast<size_t>(copies));

  // The viewer's default camera: framed on the first frame (all copies, when several; all
  // characters of a scene).
  multi ? scene_evaluator.evaluate(sc, 0, views) : evaluator.evaluate(sc, 0, views[0]);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  render::OrbitCamera camera = scene::default_camera(views[0], aspect);
  if (multi) {
    glm::vec3 lo, hi, a, b;
    bool any = false;
    for (const scene::FrameView& v : views) {
      if (!scene::frame_bounds(v, 0.0, a, b)) continue;
      lo = any ? glm::min(lo, a) : a;
      hi = any ? glm::max(hi, b) : b;
      any = true;
    }
    if (any) camera.frame(lo, hi, aspect);
  } else if (glm::vec3 lo0, hi0; copies > 1 && scene::frame_bounds(views[0], 0.0, lo0, hi0)) {
    glm::vec3 lo = lo0, hi = hi0;
    for (int c = 0; c < copies; ++c) {
      const glm::vec3 off(copy_offset(c, static_cast<int>(copies), scale.height));
      lo = glm::min(lo, lo0 + off);
      hi = glm::max(hi, hi0 + off);
    }
    camera.frame(lo, hi, aspect);
  }

  render::OffscreenRenderer renderer;
  std::string error;
  if (!renderer.init(static_cast<int>(width), static_cast<int>(height), error)) {
    report("render: " + error);
    return 1;
  }
  render::DrawList list;
  auto build = [&](int frame) {
    scene::begin_draw_list(sc, scale, layers, list);
    if (multi) {
      scene_evaluator.evaluate(sc, frame, views);
      for (const scene::FrameView& v : views)
        scene::append_frame(sc, v, scale, layers, p.fov_h, p.fov_v, glm::dvec3(0.0), list);
      return;
    }
    for (int c = 0; c < copies; ++c) {
      evaluator.evaluate(sc, (frame + c * 37) % n, views[static_cast<size_t>(c)]);
      scene::append_frame(sc, views[static_cast<size_t>(c)], scale, layers, p.fov_h, p.fov_v,
                          copy_offset(c, static_cast<int>(copies), scale.height), list);
    }
  };

  if (many) {
    std::error_code ec;
    std::filesystem::create_directories(*args.get("out-dir"), ec);
    if (ec) {
      report("render: cannot create " + *args.get("out-dir") + ": " + ec.message());
      return 1;
    }
  }
  std::vector<std::uint8_t> rgba;
  const bool progress = stderr_is_terminal() && frames.size() > 10;
  for (size_t i = 0; i < frames.size(); ++i) {
    build(frames[i]);
    renderer.render(list, camera);
    renderer.read_pixels(rgba);
    if (!render::write_png(outputs[i], rgba.data(), renderer.width(), renderer.height(), error)) {
      report("render: " + error);
      return 1;
    }
    if (progress) std::fprintf(stderr, "\rrender: %zu / %zu frames", i + 1, frames.size());
  }
  if (progress) std::fprintf(stderr, "\n");

  if (bench) {
    build(0);
    renderer.render(list, camera);  // warm up
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < bench_frames; ++i) {
      build(static_cast<int>(i % n));
      renderer.render(list, camera);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("benchmark: %ld frames, %zu %s, %ldx%ld, %s: %.1f frames/s\n", bench_frames,
                views.size(), multi ? "characters" : "copies", width, height,
                renderer.renderer().context_description().c_str(), bench_frames / s);
  }
  return 0;
}

}  // namespace glance::cli
