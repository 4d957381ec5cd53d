#include "heap_warmup.h"

#include <algorithm>
#include <cstring>

#include <cstdlib>

#include <malloc.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/util/prefault.h"

namespace glance::cli {

void warm_heap(const HeapPlan& plan) {
  const std::size_t bytes = plan.bytes;
  if (bytes == 0) return;
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  // Threads (the export's writers) allocate from this pre-mapped heap too, not fresh arenas;
  // a batch's clip threads, which would wait for each other there, keep arenas of their own.
  if (plan.one_arena) mallopt(M_ARENA_MAX, 1);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, static_cast<int>(bytes));
  void* first = std::malloc(64);  // makes malloc grow the heap by the pad now
  char* top = static_cast<char*>(sbrk(0));
  if (top != reinterpret_cast<char*>(-1) && first != nullptr &&
      top - static_cast<char*>(first) > 4096)
    prefault(first, static_cast<std::size_t>(top - static_cast<char*>(first)));
  std::free(first);
  mallopt(M_TOP_PAD, 128 * 1024);  // later growth as usual
}

HeapPlan heap_plan(int argc, char** argv) {
  HeapPlan plan;
  for (int i = 2; i < argc; ++i)
    if (std::strcmp(argv[i], "--batch") == 0 || std::strncmp(argv[i], "--batch=", 8) == 0)
      plan.one_arena = false;
  std::size_t total = 0, outputs = 0;
  for (int i = 2; i < argc; ++i) {
    // An output file's old size says nothing about the run; each output costs its text.
    if (std::strncmp(argv[i], "--out-", 6) == 0 && std::strcmp(argv[i], "--out-dir") != 0) {
      ++outputs;
      ++i;
      continue;
    }
    struct stat st {};
    if (stat(argv[i], &st) == 0 && S_ISREG(st.st_mode))
      total += static_cast<std::size_t>(st.st_size);
  }
  // Parsed clips and tracks come to about four times the inputs, each output text to about
  // the inputs' size again (the classic pair: six times).
  std::size_t budget = total * (4 + std::max<std::size_t>(outputs, 2)) + (2u << 20);
  const std::size_t cap = std::size_t{512} << 20;
  plan.bytes = budget < cap ? budget : cap;
  return plan;
}

}  // namespace glance::cli
