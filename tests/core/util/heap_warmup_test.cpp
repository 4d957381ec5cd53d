// glance-cli's heap warm-up: after warm_heap() the allocations of a run come from memory that
// is already mapped, so that writing them takes no page faults (each costs microseconds on a
// VM). Each check runs in a child process, as warm_heap() changes malloc for the whole process.

#include <cstdlib>
#include <cstring>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "app/cli/heap_warmup.h"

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
  // 135_06 and its environment (3.1 MB) with the AMC and the eye file, both streamed: 1.3x the
  // inputs, half of them per streamed output, 2 MiB (augment's heap peaks at 5.5 MB there).
  EXPECT_EQ(heap_budget(3100000, 0, 2), 3100000 * 13 / 10 + 2 * 1550000 + 2 * mib);
  // A file made whole costs the inputs' size again.
  EXPECT_EQ(heap_budget(3100000, 1, 0), 3100000 * 13 / 10 + 3100000 + 2 * mib);
  // A streamed output holds at most 4 MiB however long the clip; the whole at most 512 MiB.
  EXPECT_EQ(heap_budget(100 * mib, 0, 1), 130 * mib + 4 * mib + 2 * mib);
  EXPECT_EQ(heap_budget(1000 * mib, 2, 2), 512 * mib);
}

}  // namespace
}  // namespace glance::cli
