// parallel_for: every index once, on at most the threads asked for, and a thread's cap (a
// batch's clip thread) keeps its own calls on that thread, restored when the cap ends.

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/util/parallel_for.h"

namespace glance {
namespace {

// The threads parallel_for(count, ..., max_threads) ran its tasks on; every index once. The
// first tasks wait (up to 0.3 s) until `together` of them run at once, so that a slow start
// of the workers cannot leave all the work to the caller.
std::set<std::thread::id> threads_used(std::size_t count, std::size_t max_threads = 0,
                                       std::size_t together = 1) {
  std::mutex m;
  std::set<std::thread::id> ids;
  std::vector<std::atomic<int>> runs(count);
  std::atomic<std::size_t> started{0};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
  parallel_for(
      count,
      [&](std::size_t i) {
        ++runs[i];
        ++started;
        while (started < together && std::chrono::steady_clock::now() < deadline)
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        std::lock_guard lock(m);
        ids.insert(std::this_thread::get_id());
      },
      max_threads);
  for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(runs[i].load(), 1) << i;
  return ids;
}

TEST(ParallelFor, EveryIndexOnceOnAtMostTheThreadsAskedFor) {
  EXPECT_TRUE(threads_used(0).empty());
  EXPECT_EQ(threads_used(1), std::set<std::thread::id>{std::this_thread::get_id()});
  EXPECT_EQ(threads_used(16, 1), std::set<std::thread::id>{std::this_thread::get_id()});
  const auto two = threads_used(16, 2, 2);
  EXPECT_EQ(two.size(), 2u);
  EXPECT_TRUE(two.count(std::this_thread::get_id()));  // the caller takes part
  EXPECT_LE(threads_used(16).size(), std::max<std::size_t>(1, std::thread::hardware_concurrency()));
}

TEST(ParallelFor, UsesTheMachinesCoresCountedOnce) {
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  EXPECT_EQ(machine_cores(), cores);
  EXPECT_EQ(parallel_for_threads(), cores);
  EXPECT_EQ(parallel_for_threads(3), 3u);
}

TEST(ParallelFor, AThreadsCapKeepsItsCallsOnItAndIsRestored) {
  EXPECT_EQ(parallel_for_cap(), 0u);
  {
    const ParallelForCap one(1);
    EXPECT_EQ(parallel_for_cap(), 1u);
    // Two would meet at once if the cap let a second thread in.
    EXPECT_EQ(threads_used(16, 0, 2), std::set<std::thread::id>{std::this_thread::get_id()});
    EXPECT_EQ(threads_used(16, 4, 2), std::set<std::thread::id>{std::this_thread::get_id()});
    {
      const ParallelForCap three(3);
      EXPECT_EQ(threads_used(16, 8, 3).size(), 3u);
    }
    EXPECT_EQ(parallel_for_cap(), 1u);
  }
  EXPECT_EQ(parallel_for_cap(), 0u);
  EXPECT_EQ(threads_used(16, 2, 2).size(), 2u);
  // The cap is the thread's own: a thread started under it is not capped by it.
  const ParallelForCap one(1);
  std::thread other([] { EXPECT_EQ(parallel_for_cap(), 0u); });
  other.join();
}

}  // namespace
}  // namespace glance
