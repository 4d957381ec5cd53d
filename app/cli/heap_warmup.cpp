#include "heap_warmup.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <cstdlib>

#include <malloc.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/output/output_formats.h"
#include "core/util/prefault.h"

namespace glance::cli {

namespace {

// One block of `bytes`, freed at once: the arena keeps it (warm_heap() raised the trim
// threshold) and serves the allocations to come from it. Its whole 2 MiB pages are offered to
// the kernel as huge pages: one page fault where there would be 512, each of them costing
// microseconds on a VM.
void map_now(std::size_t bytes) {
  char* block = static_cast<char*>(std::malloc(bytes));
  if (block == nullptr) return;
  const std::uintptr_t huge = std::uintptr_t{2} << 20;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(block) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(block) + bytes) & ~(huge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  prefault(block, bytes);
  std::free(block);
}

}  // namespace

void warm_heap(const HeapPlan& plan) {
  const std::size_t bytes = plan.bytes;
  if (bytes == 0) return;
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  // Threads (the export's writers) allocate from this pre-mapped heap too, not fresh arenas;
  // a batch's clip threads, which would wait for each other there, keep arenas of their own.
  if (plan.one_arena) mallopt(M_ARENA_MAX, 1);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  map_now(bytes);
}

void warm_thread_heap(std::size_t bytes) { map_now(bytes); }

std::size_t heap_budget(std::size_t input_bytes, std::size_t whole_outputs,
                        std::size_t streamed_outputs) {
  // A parsed clip (its values, where its lines are, the gazed channels' values as read) and
  // its gaze track come to about 1.3 times its text, which stays in the page cache (mapped);
  // an output made whole costs about the inputs' size, one written a stretch at a time (at
  // most 4096 frames, of which it rewrites a few lines each) at most half of it, and never
  // over 4 MiB. Pre-mapping more than a run uses would only add to its memory and to the
  // time the kernel takes to clear it.
  const std::size_t stretch = std::min<std::size_t>(input_bytes / 2, 4u << 20);
  const std::size_t budget =
      input_bytes * 13 / 10 + input_bytes * whole_outputs + streamed_outputs * stretch + (2u << 20);
  return std::min(budget, std::size_t{512} << 20);
}

HeapPlan heap_plan(int argc, char** argv) {
  // A batch's threads warm their own arenas for the clips they get (warm_thread_heap()).
  for (int i = 2; i < argc; ++i)
    if (std::strcmp(argv[i], "--batch") == 0 || std::strncmp(argv[i], "--batch=", 8) == 0)
      return {heap_budget(0, 0, 0), false};
  std::size_t total = 0, whole = 0, streamed = 0;
  for (int i = 2; i < argc; ++i) {
    // An output file's old size says nothing about the run; each output costs its text.
    if (std::strncmp(argv[i], "--out-", 6) == 0 && std::strcmp(argv[i], "--out-dir") != 0) {
      const OutputFormat* format = nullptr;
      for (const OutputFormat& f : output_formats())
        if (f.flag && std::strcmp(argv[i] + 2, f.flag) == 0) format = &f;
      ++(format && format->streamed ? streamed : whole);
      ++i;
      continue;
    }
    struct stat st {};
    if (stat(argv[i], &st) == 0 && S_ISREG(st.st_mode))
      total += static_cast<std::size_t>(st.st_size);
  }
  return {heap_budget(total, whole, streamed), true};
}

}  // namespace glance::cli
