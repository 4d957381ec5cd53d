// Gaze per frame (thesis and natural models) and for the sixteen-character street scene.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/evaluate/augment.h"
#include "core/gaze/gaze_params.h"
#include "core/gaze/head_frame.h"
#include "core/gaze/solver_factory.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_track.h"
#include "core/kinematics/batch_pose.h"
#include "core/scene/scene_loader.h"
#include "core/util/parallel_for.h"

namespace glance {
namespace {

const std::string kMocap = std::string(GLANCE_SHARED_DIR) + "/mocap/";
const std::string kDemo = std::string(GLANCE_SOURCE_DIR) + "/assets/demo/";

// `count` objects circling the character at different radii, heights and speeds.
Environment circling_objects(const Motion& m, int count) {
  Environment env;
  for (int o = 0; o < count; ++o) {
    EnvironmentObject obj;
    obj.name = "object" + std::to_string(o);
    for (int f = 0; f < m.frame_count(); f += 4) {
      double t = f / 120.0, a = 0.4 * t * (1 + o) + o;
      obj.keys.push_back(
          {m.frame_numbers[f],
           {std::sin(a) * (20.0 + 4 * o), 15.0 + 2.0 * o, std::cos(a) * (20.0 + 4 * o)},
           0.5 + 0.3 * o});
    }
    env.objects.push_back(std::move(obj));
  }
  return env;
}

// One frame per iteration through the clip, with 8 circling objects. `batched`: as a whole-clip
// run does it (augment, the curves track), the captured head chain posed eight frames at a time
// (ChainBatchPoser, GazeSolver::step_posed); else one frame alone, as the viewer steps.
void gaze_step(benchmark::State& state, GazeModel model, bool batched) {
  static Skeleton skeleton = *load_asf(kMocap + "135-martialArts.asf");
  static Motion motion = *load_amc(kMocap + "135_06-martialArts.amc", skeleton);
  static EnvironmentTrack objects =
      sample_environment(circling_objects(motion, 8), motion.frame_numbers, 120.0);
  GazeParams params;
  params.model = model;
  HeadFrame head = *build_head_frame(skeleton, params);
  auto solver = make_gaze_solver(skeleton, head, params, motion.angle_scale());
  if (!solver) {
    state.SkipWithError(solver.error().str().c_str());
    return;
  }
  std::vector<double> channels(motion.values);
  ChainBatchPoser captured(skeleton, head.chain);
  GazeFrame out;
  int f = 0;
  (*solver)->reset();
  for (auto _ : state) {
    double* frame = channels.data() + static_cast<size_t>(f) * motion.channel_count;
    (*solver)->step_posed(frame, batched ? captured.pose_of(motion, f) : nullptr, objects.frame(f),
                          out);
    benchmark::DoNotOptimize(out);
    if (++f == motion.frame_count()) {
      // Every pass gazes the captured values (the last one rewrote the neck channels).
      state.PauseTiming();
      std::copy(motion.values.begin(), motion.values.end(), channels.begin());
      state.ResumeTiming();
      f = 0;
      (*solver)->reset();
    }
  }
  state.SetItemsProcessed(state.iterations());  // items = frames
}

// Head-chain FK + attention over 8 moving objects + head turn + both eyes, one frame, as a
// whole clip is gazed.
void BM_ThesisGazeFrame(benchmark::State& state) { gaze_step(state, GazeModel::thesis, true); }
BENCHMARK(BM_ThesisGazeFrame);

void BM_NaturalGazeFrame(benchmark::State& state) { gaze_step(state, GazeModel::natural, true); }
BENCHMARK(BM_NaturalGazeFrame);

// The same, each frame on its own (the head chain posed by the model), as the viewer steps.
void BM_ThesisGazeFrameAlone(benchmark::State& state) {
  gaze_step(state, GazeModel::thesis, false);
}
BENCHMARK(BM_ThesisGazeFrameAlone);

void BM_NaturalGazeFrameAlone(benchmark::State& state) {
  gaze_step(state, GazeModel::natural, false);
}
BENCHMARK(BM_NaturalGazeFrameAlone);

// The whole street scene (16 characters, a car, characters as targets), batch: the characters
// side by side on up to `cores` cores (0: all of them), timed by the clock on the wall.
void street(benchmark::State& state, GazeModel model, std::size_t cores) {
  GazeParams params;
  params.model = model;
  const Scene scene = *load_scene(SceneFiles{"", "", "", kDemo + "street.scene"}, {params});
  long character_frames = 0;
  for (const auto& c : scene.characters) character_frames += c.motion.frame_count();
  const ParallelForCap cap(cores);
  for (auto _ : state) {
    state.PauseTiming();
    Scene copy = scene;  // augment_scene_in_place rewrites the motions
    state.ResumeTiming();
    sample_scene_environment(copy);  // timed, as it was when augment sampled it
    auto r = augment_scene_in_place(copy);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * character_frames);  // items = character-frames
}

void BM_StreetSceneThesis(benchmark::State& state) { street(state, GazeModel::thesis, 0); }
BENCHMARK(BM_StreetSceneThesis)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_StreetSceneNatural(benchmark::State& state) { street(state, GazeModel::natural, 0); }
BENCHMARK(BM_StreetSceneNatural)->Unit(benchmark::kMillisecond)->UseRealTime();
// The same on one core.
void BM_StreetSceneThesisOneCore(benchmark::State& state) { street(state, GazeModel::thesis, 1); }
BENCHMARK(BM_StreetSceneThesisOneCore)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_StreetSceneNaturalOneCore(benchmark::State& state) { street(state, GazeModel::natural, 1); }
BENCHMARK(BM_StreetSceneNaturalOneCore)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace glance
