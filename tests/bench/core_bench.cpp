// Parsing and forward kinematics on the long CMU clip (the README's speed targets).

#include <benchmark/benchmark.h>

#include <optional>
#include <string>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_reader.h"
#include "core/io/file_io.h"
#include "core/kinematics/batch_pose.h"
#include "core/kinematics/pose.h"
#include "core/util/parallel_for.h"

namespace glance {
namespace {

const std::string kDir = std::string(GLANCE_SHARED_DIR) + "/mocap/";

struct Clip {
  Skeleton skeleton;
  std::string text;
  Motion motion;
};

const Clip& clip() {
  static Clip c = [] {
    Clip c{
        *load_asf(kDir + "135-martialArts.asf"), *read_file(kDir + "135_06-martialArts.amc"), {}};
    c.motion = *parse_amc(c.text, c.skeleton, "135_06");
    return c;
  }();
  return c;
}

void BM_AmcParse(benchmark::State& state) {
  const Clip& c = clip();
  for (auto _ : state) {
    // parse_amc takes ownership of its text: the copy is made outside the timed part.
    state.PauseTiming();
    std::string text = c.text;
    state.ResumeTiming();
    auto m = parse_amc(std::move(text), c.skeleton, "135_06");
    benchmark::DoNotOptimize(m);
    state.PauseTiming();
    m = Expected<Motion>(Error{"", 0, ""});  // its memory goes back outside the timed part
    state.ResumeTiming();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(c.text.size()));
}
BENCHMARK(BM_AmcParse)->Unit(benchmark::kMillisecond);

// The environment augment's whole-process figure reads beside 135_06: five objects keyed on
// every frame (16,305 lines, 646 KB).
void BM_EnvironmentParse(benchmark::State& state) {
  const std::string text = *read_file(std::string(GLANCE_SOURCE_DIR) +
                                      "/tests/bench/data/five-moving-objects.environment");
  for (auto _ : state) {
    auto env = parse_environment(text, "five-moving-objects.environment");
    benchmark::DoNotOptimize(env);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_EnvironmentParse)->Unit(benchmark::kMillisecond);

// A lone clip as augment reads it: 135_06 with the five moving objects beside it, the
// environment on the second core, which then reads the motion's rest (parse_amc_beside());
// `cores` 1: one after the other. Wall-clock time.
void amc_beside_environment(benchmark::State& state, std::size_t cores) {
  const Clip& c = clip();
  const std::string env_text = *read_file(std::string(GLANCE_SOURCE_DIR) +
                                          "/tests/bench/data/five-moving-objects.environment");
  ParallelForCap cap(cores);
  for (auto _ : state) {
    state.PauseTiming();
    std::string text = c.text;
    state.ResumeTiming();
    std::optional<Expected<Environment>> env;
    auto m = parse_amc_beside(TextBuffer(std::move(text)), c.skeleton, "135_06",
                              [&] { env.emplace(parse_environment(env_text, "five")); });
    benchmark::DoNotOptimize(m);
    benchmark::DoNotOptimize(env);
    state.PauseTiming();
    m = Expected<Motion>(Error{"", 0, ""});
    env.reset();
    state.ResumeTiming();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(c.text.size() + env_text.size()));
}
void BM_AmcBesideEnvironment(benchmark::State& state) { amc_beside_environment(state, 0); }
BENCHMARK(BM_AmcBesideEnvironment)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_AmcAfterEnvironmentOneCore(benchmark::State& state) { amc_beside_environment(state, 1); }
BENCHMARK(BM_AmcAfterEnvironmentOneCore)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AmcCopyOnly(benchmark::State& state) {
  const Clip& c = clip();
  for (auto _ : state) {
    std::string text = c.text;
    benchmark::DoNotOptimize(text);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(c.text.size()));
}
BENCHMARK(BM_AmcCopyOnly)->Unit(benchmark::kMillisecond);

void BM_ForwardKinematicsAllBones(benchmark::State& state) {
  const Clip& c = clip();
  Pose pose;
  pose.resize(c.skeleton.bone_count());
  const double scale = c.motion.angle_scale();
  int f = 0;
  for (auto _ : state) {
    compute_pose(c.skeleton, c.motion.frame(f), scale, pose);
    benchmark::DoNotOptimize(pose.end.data());
    if (++f == c.motion.frame_count()) f = 0;
  }
  state.SetItemsProcessed(state.iterations());  // items = frames
  state.counters["bones"] = c.skeleton.bone_count();
}
BENCHMARK(BM_ForwardKinematicsAllBones);

// The root-to-head chain alone (7 bones of 135's skeleton), as both gaze models pose the
// captured head every frame.
void BM_HeadChainPose(benchmark::State& state) {
  const Clip& c = clip();
  Pose pose;
  pose.resize(c.skeleton.bone_count());
  const std::vector<int> chain = c.skeleton.chain_to(c.skeleton.find("head"));
  const double scale = c.motion.angle_scale();
  int f = 0;
  for (auto _ : state) {
    compute_chain_pose(c.skeleton, chain, c.motion.frame(f), scale, pose);
    benchmark::DoNotOptimize(pose.end.data());
    if (++f == c.motion.frame_count()) f = 0;
  }
  state.SetItemsProcessed(state.iterations());  // items = frames
  state.counters["bones"] = static_cast<double>(chain.size());
}
BENCHMARK(BM_HeadChainPose);

// The same chain, eight frames at a time with the same bits, as a whole-clip gaze run poses it.
void BM_HeadChainBatchPose(benchmark::State& state) {
  const Clip& c = clip();
  ChainBatchPoser poser(c.skeleton, c.skeleton.chain_to(c.skeleton.find("head")));
  int f = 0;
  for (auto _ : state) {
    poser.run(c.motion, f, ChainBatchPoser::kLanes);
    benchmark::DoNotOptimize(poser.frame(0));
    f += ChainBatchPoser::kLanes;
    if (f + ChainBatchPoser::kLanes > c.motion.frame_count()) f = 0;
  }
  state.SetItemsProcessed(state.iterations() * ChainBatchPoser::kLanes);  // items = frames
}
BENCHMARK(BM_HeadChainBatchPose);

}  // namespace
}  // namespace glance

namespace glance {
namespace {

void BM_ForwardKinematicsBatch(benchmark::State& state) {
  const Clip& c = clip();
  BatchPoser batch(c.skeleton);
  std::vector<Pose> poses(64);
  for (Pose& p : poses) p.resize(c.skeleton.bone_count());
  int f = 0;
  for (auto _ : state) {
    batch.run(c.motion, f, 64, poses.data());
    benchmark::DoNotOptimize(poses.back().end.data());
    f += 64;
    if (f + 64 > c.motion.frame_count()) f = 0;
  }
  state.SetItemsProcessed(state.iterations() * 64);  // items = frames
}
BENCHMARK(BM_ForwardKinematicsBatch);

}  // namespace
}  // namespace glance
