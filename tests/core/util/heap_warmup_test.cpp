// glance-cli's heap warm-up: after warm_heap() the allocations of a run come from memory that
// is already mapped, so that writing them takes no page faults (each costs microseconds on a
// VM). Each check runs in a child process, as warm_heap() changes malloc for the whole process.

#include <cstdlib>
#include <cstring>

#include <sys/resource.h>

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

TEST(HeapWarmup, AWarmedHeapServesARunWithoutPageFaults) {
  // 8 MiB of 4 KiB pages is 2048 faults untouched; the warmed heap takes (almost) none.
  EXPECT_EXIT(
      {
        warm_heap({std::size_t{24} << 20, true});
        std::exit(faults_writing_8_mib() < 32 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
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

}  // namespace
}  // namespace glance::cli
