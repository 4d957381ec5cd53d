#pragma once
// Runs `task(i)` for every i in [0, count) on up to the machine's cores (the calling thread
// takes part), returning when all are done. For independent, coarse pieces of work such as the
// files of one export; each i runs exactly once, in no fixed order.
//
// A thread that is itself one of several workers (augment --batch runs a clip per thread) caps
// the threads its own parallel_for() calls use with a ParallelForCap, so that N clips at once
// use N cores, not N times all of them.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace glance {

// The most threads a parallel_for() called on this thread uses; 0: the machine's cores.
inline std::size_t& parallel_for_cap() {
  thread_local std::size_t cap = 0;
  return cap;
}

// Sets this thread's parallel_for_cap() for the object's lifetime, then restores it.
class ParallelForCap {
 public:
  explicit ParallelForCap(std::size_t threads) : saved_(parallel_for_cap()) {
    parallel_for_cap() = threads;
  }
  ~ParallelForCap() { parallel_for_cap() = saved_; }
  ParallelForCap(const ParallelForCap&) = delete;
  ParallelForCap& operator=(const ParallelForCap&) = delete;

 private:
  std::size_t saved_;
};

// The machine's cores, counted once: glibc reads them from /sys at every
// hardware_concurrency() call (an open, a read and a close), and a run asks at every
// parallel_for().
inline unsigned machine_cores() {
  static const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return cores;
}

// The threads a parallel_for() called here with `max_threads` would use at most: the
// machine's cores, or `max_threads` (> 0), within this thread's cap.
inline std::size_t parallel_for_threads(std::size_t max_threads = 0) {
  std::size_t threads = max_threads > 0 ? max_threads : machine_cores();
  if (parallel_for_cap() > 0) threads = std::min(threads, parallel_for_cap());
  return threads;
}

// `max_threads` > 0 replaces the machine's core count (this thread's cap still applies).
template <class Task>
void parallel_for(std::size_t count, Task&& task, std::size_t max_threads = 0) {
  const std::size_t workers = std::min(count, parallel_for_threads(max_threads));
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) task(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) task(i);
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

}  // namespace glance
