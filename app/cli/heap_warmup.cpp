#include "heap_warmup.h"

#include <cstdlib>

#include <malloc.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/util/prefault.h"

namespace glance::cli {

void warm_heap(std::size_t bytes) {
  if (bytes == 0) return;
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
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

std::size_t heap_budget(int argc, char** argv) {
  std::size_t total = 0;
  for (int i = 2; i < argc; ++i) {
    struct stat st {};
    if (stat(argv[i], &st) == 0 && S_ISREG(st.st_mode))
      total += static_cast<std::size_t>(st.st_size);
  }
  // Parsed clips, tracks and the output texts come to about six times the inputs.
  std::size_t budget = total * 6 + (2u << 20);
  const std::size_t cap = std::size_t{512} << 20;
  return budget < cap ? budget : cap;
}

}  // namespace glance::cli
