#include "core/util/prefault.h"

#include <cstdint>

#include <sys/mman.h>
#include <unistd.h>

namespace glance {

void prefault(void* data, std::size_t bytes) {
#ifdef MADV_POPULATE_WRITE
  constexpr std::size_t kWorthIt = 256 * 1024;  // small buffers live in already-mapped heap
  if (data == nullptr || bytes < kWorthIt) return;
  const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(data) & ~(page - 1);
  std::uintptr_t end = reinterpret_cast<std::uintptr_t>(data) + bytes;
  madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace glance
