// Gaze inference: the head signal pass (head-chain forward kinematics, the signal, its speed
// and acceleration) and the shift detection over the whole of 135_06, as frames per second.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/gaze/head_frame.h"
#include "core/gaze/infer/head_signal.h"
#include "core/gaze/infer/shift_detector.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"

namespace glance {
namespace {

const std::string kMocap = std::string(GLANCE_SHARED_DIR) + "/mocap/";

void BM_InferGazeShifts(benchmark::State& state) {
  static Skeleton skeleton = *load_asf(kMocap + "135-martialArts.asf");
  static Motion motion = *load_amc(kMocap + "135_06-martialArts.amc", skeleton);
  GazeParams params;
  params.model = GazeModel::natural;
  const HeadFrame head = *build_head_frame(skeleton, params);
  HeadSignalPass pass(skeleton, head, params.natural, params.fps);
  HeadSignal signal;
  std::vector<GazeShift> shifts;
  pass.run(motion, signal);  // sizes the buffers once
  detect_shifts(signal, params.natural, shifts);
  for (auto _ : state) {
    pass.run(motion, signal);
    detect_shifts(signal, params.natural, shifts);
    benchmark::DoNotOptimize(shifts.data());
  }
  state.counters["frames/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * motion.frame_count(), benchmark::Counter::kIsRate);
  state.counters["shifts"] = static_cast<double>(shifts.size());
}
BENCHMARK(BM_InferGazeShifts)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace glance
