// The outputs of 135_06 (3261 frames, five moving objects, natural model): the gaze run alone
// and each output format's writer on its result, so that README can say what every export
// costs against augment itself.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/evaluate/augment.h"
#include "core/output/output_files.h"
#include "core/output/output_formats.h"
#include "core/scene/scene_loader.h"

namespace glance {
namespace {

const std::string kMocap = std::string(GLANCE_SHARED_DIR) + "/mocap/";

const Scene& clip() {
  static const Scene scene = [] {
    GazeParams p;
    p.model = GazeModel::natural;
    return *load_scene(SceneFiles{kMocap + "135-martialArts.asf", kMocap + "135_06-martialArts.amc",
                                  std::string(GLANCE_SOURCE_DIR) +
                                      "/tests/bench/data/five-moving-objects.environment"},
                       {p});
  }();
  return scene;
}

// The gaze over the whole clip (what augment computes before it writes anything).
void BM_Augment135Natural(benchmark::State& state) {
  for (auto _ : state) {
    auto r = augment_scene(clip());
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Augment135Natural)->Unit(benchmark::kMillisecond);

// One format's file content for the clip (the formats listed in `names`, written together).
void export_formats(benchmark::State& state, std::vector<std::string> names) {
  const Scene& scene = clip();
  auto results = augment_scene(scene);
  std::vector<const Motion*> motions{&results->front().motion};
  std::vector<const CharacterGaze*> gazes{&results->front()};
  std::vector<OutputFile> outputs;
  for (const std::string& n : names) {
    const OutputFormat* f = find_output_format(n);
    outputs.push_back({"/dev/null", f, f->scope == OutputScope::scene ? -1 : 0});
  }
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = 0;
    for (const OutputFile& out : outputs) {
      const OutputContext context{scene, out.character, motions, gazes, outputs, 0.0};
      FileContent content = out.format->write(context);
      content.consume([&](std::string_view p) { bytes += p.size(); });
      benchmark::DoNotOptimize(content);
    }
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
}
void BM_ExportAmcAndEyes(benchmark::State& s) { export_formats(s, {"amc", "eyes"}); }
BENCHMARK(BM_ExportAmcAndEyes)->Unit(benchmark::kMillisecond);
void BM_ExportEyes(benchmark::State& s) { export_formats(s, {"eyes"}); }
BENCHMARK(BM_ExportEyes)->Unit(benchmark::kMillisecond);
void BM_ExportBvh(benchmark::State& s) { export_formats(s, {"bvh"}); }
BENCHMARK(BM_ExportBvh)->Unit(benchmark::kMillisecond);
void BM_ExportGltf(benchmark::State& s) { export_formats(s, {"gltf"}); }
BENCHMARK(BM_ExportGltf)->Unit(benchmark::kMillisecond);
void BM_ExportAsfWithEyes(benchmark::State& s) { export_formats(s, {"amc", "asf"}); }
BENCHMARK(BM_ExportAsfWithEyes)->Unit(benchmark::kMillisecond);
void BM_ExportEverything(benchmark::State& s) {
  export_formats(s, {"amc", "eyes", "bvh", "gltf", "scene-gltf", "asf"});
}
BENCHMARK(BM_ExportEverything)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace glance
