#pragma once
// Pre-maps the heap a command is about to use. On this kind of VM every first touch of a
// fresh 4 KiB page costs several microseconds of page fault; a batch command on a 2.5 MB
// clip touches ~15 MB of new memory, so the faults cost more than the work. Growing the heap
// once and mapping it in one madvise call removes them.

#include <cstddef>

namespace glance::cli {

// Serves large allocations from the heap (no fresh mmap per block) and pre-maps `bytes` of
// it. Best effort: on failure the process simply takes its page faults.
void warm_heap(std::size_t bytes);
// A budget for a command: a multiple of the sizes of the existing files named in argv.
std::size_t heap_budget(int argc, char** argv);

}  // namespace glance::cli
