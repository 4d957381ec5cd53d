// glance-cli's heap warm-up: after warm_heap() the allocations of a run come from memory that
// is already mapped, so that writing them takes no page faults (each costs microseconds on a
// VM). Each check runs in a child process, as warm_heap() changes malloc for the whole process.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "app/cli/heap_warmup.h"
#include "core/output/output_formats.h"

namespace glance::cli {
namespace {

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// Minor page faults taken while a fresh 8 MiB block is allocated and written over.
long faults_writing_8_mib() {
  const std::size_t bytes = std::size_t{8} << 20;
  const long before = minor_faults();
  char* block = static_cast<char*>(std::malloc(bytes));
  if (block == nullptr) std::exit(3);
  std::memset(block, 1, bytes);
  asm volatile("" : : "r"(block) : "memory");  // the writes happen: no malloc/free elision
  const long faults = minor_faults() - before;
  std::free(block);
  return faults;
}

// Runs `check` in a fresh child process up to `tries` times; true once one exits with 0.
bool passes_in_a_child(int tries, int (*check)()) {
  for (int t = 0; t < tries; ++t) {
    const pid_t pid = fork();
    if (pid < 0) return false;
    if (pid == 0) _exit(check());
    int status = 0;
    if (waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0)
      return true;
  }
  return false;
}

TEST(HeapWarmup, AWarmedHeapServesARunWithoutPageFaults) {
  // 8 MiB of 4 KiB pages is 2048 faults untouched; the warmed heap takes (almost) none. A VM
  // that reclaims idle memory on its own (DAMON pageout) may take pages back if the process
  // is held up between warming and writing on a loaded machine, so three fresh processes get
  // the chance; a heap that is not warmed faults on every page in each of them.
  EXPECT_TRUE(passes_in_a_child(3, [] {
    warm_heap({std::size_t{24} << 20, true});
    return faults_writing_8_mib() < 32 ? 0 : 1;
  }));
}

TEST(HeapWarmup, WithoutWarmingTheSameBlockFaultsOnEveryPage) {
  // The measure above can tell: the same block in a cold process faults a page at a time.
  EXPECT_EXIT(std::exit(faults_writing_8_mib() > 1000 ? 0 : 1), ::testing::ExitedWithCode(0), "");
}

TEST(HeapWarmup, AnEmptyPlanLeavesTheHeapAlone) {
  EXPECT_EXIT(
      {
        warm_heap({0, true});
        std::exit(faults_writing_8_mib() > 1000 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(HeapWarmup, TheBudgetIsWhatARunUses) {
  const std::size_t mib = std::size_t{1} << 20;
  // 135_06 (2.5 MB with its ASF) and the five moving objects (0.65 MB) with the AMC and the eye
  // file, both streamed: 1.5 times the clip, 3.5 times the environment, 1 MiB (augment's heap
  // peaks at 5.5-5.7 MB there).
  EXPECT_EQ(heap_budget({2500000, 650000}), 3750000 + 2275000 + mib);
  // Formats made whole add their share of the clip's text (BVH 2.1, glTF 1.2: 10.7 MB and
  // 7.9 MB at the peak with the five objects), the inference 0.8 of it.
  EXPECT_EQ(heap_budget({2500000, 650000, 2.1 + 1.2}), 3750000 + 2275000 + 8250000 + mib);
  EXPECT_EQ(heap_budget({2500000, 0, 0.0, true}), 3750000 + 2000000 + mib);
  // A run with no files, and the most: 512 MiB.
  EXPECT_EQ(heap_budget({}), mib);
  EXPECT_EQ(heap_budget({1000 * mib, 0, 3.3}), 512 * mib);
  // A scene's five characters of the rolling spheres (1.57 MB of clips): 14 times, 23 MB
  // (its heap peaks at 18.6-19.9 MB).
  RunSize scene;
  scene.scene_motion_bytes = 1570000;
  EXPECT_EQ(heap_budget(scene), 14 * 1570000 + mib);
  // The formats' own shares.
  EXPECT_EQ(find_output_format("bvh")->heap_per_motion_byte, 2.1);
  EXPECT_EQ(find_output_format("gltf")->heap_per_motion_byte, 1.2);
  EXPECT_EQ(find_output_format("amc")->heap_per_motion_byte, 0.0);  // streamed
}

// A file of `bytes` bytes at `path`.
void make_file(const std::string& path, std::size_t bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr) << path;
  const std::string text(bytes, 'x');
  std::fwrite(text.data(), 1, bytes, f);
  std::fclose(f);
}

TEST(HeapWarmup, ThePlanSizesTheFilesOfTheCommandLine) {
  char dir_template[] = "/tmp/glance-heap-plan-XXXXXX";
  const char* dir = mkdtemp(dir_template);
  ASSERT_NE(dir, nullptr);
  const std::string d = dir;
  make_file(d + "/a.asf", 20000);
  make_file(d + "/a.amc", 980000);
  make_file(d + "/a.environment", 200000);
  make_file(d + "/old.bvh", 5000000);  // an output's old size counts for nothing
  const std::string asf = d + "/a.asf", amc = d + "/a.amc", env = d + "/a.environment";
  const std::string bvh = d + "/old.bvh", glb = "--out-gltf=" + d + "/new.glb";
  const std::size_t mib = std::size_t{1} << 20;
  {
    // The environment by the flag (not its name), a value after '=', an output's after a space.
    const std::string env_eq = "--env=" + env;
    std::vector<const char*> argv = {"glance-cli", "augment",   "--asf",        asf.c_str(),
                                     "--amc",      amc.c_str(), env_eq.c_str(), "--model",
                                     "natural",    "--out-bvh", bvh.c_str(),    glb.c_str()};
    const HeapPlan plan = heap_plan(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
    EXPECT_TRUE(plan.one_arena);
    EXPECT_EQ(plan.bytes, heap_budget({1000000, 200000, 2.1 + 1.2}));
    EXPECT_EQ(plan.bytes, std::size_t(1500000 + 700000 + 3300000) + mib);
  }
  {
    // The environment after a space, and the inference.
    std::vector<const char*> argv = {"glance-cli",   "augment",    "--asf",    asf.c_str(),
                                     "--amc",        amc.c_str(),  "--env",    env.c_str(),
                                     "--infer-gaze", "--out-eyes", bvh.c_str()};
    const HeapPlan plan = heap_plan(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
    EXPECT_EQ(plan.bytes, heap_budget({1000000, 200000, 0.0, true}));
  }
  {
    // A scene: its characters' clips (the ASF once per character, as each is parsed on its
    // own) at 14 times their text, its environment as an environment; the scene file itself
    // and a missing clip count for nothing.
    const std::string scene = d + "/s.scene";
    std::FILE* f = std::fopen(scene.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(
        "character one a.asf a.amc 0 0 0 0\ncharacter two a.asf missing.amc 0 0 0 0\n"
        "environment a.environment\n",
        f);
    std::fclose(f);
    std::vector<const char*> argv = {"glance-cli",  "augment",   "--scene",
                                     scene.c_str(), "--out-dir", d.c_str()};
    const HeapPlan plan = heap_plan(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
    RunSize run;
    run.environment_bytes = 200000;
    run.scene_motion_bytes = 20000 + 980000 + 20000;
    EXPECT_EQ(plan.bytes, heap_budget(run));
    EXPECT_EQ(plan.bytes, std::size_t(14 * 1020000 + 700000) + mib);
    std::remove(scene.c_str());
  }
  {
    // A batch warms each thread's arena itself.
    std::vector<const char*> argv = {"glance-cli", "augment", "--batch", d.c_str()};
    const HeapPlan plan = heap_plan(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
    EXPECT_FALSE(plan.one_arena);
    EXPECT_EQ(plan.bytes, mib);
  }
  for (const char* f : {"/a.asf", "/a.amc", "/a.environment", "/old.bvh"})
    std::remove((d + f).c_str());
  rmdir(dir);
}

}  // namespace
}  // namespace glance::cli
