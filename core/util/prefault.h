#pragma once
// Maps the pages of a freshly allocated buffer in one system call (MADV_POPULATE_WRITE)
// instead of one page fault per 4 KiB page on first touch. On a VM a fault costs several
// microseconds: for a 2.5 MB clip that was more than the parse itself. Best effort: a kernel
// without it (before Linux 5.14) just takes the faults.

#include <cstddef>

namespace glance {

void prefault(void* data, std::size_t bytes);

}  // namespace glance
