#pragma once
// Pre-maps the heap a command is about to use. On this kind of VM every first touch of a
// fresh 4 KiB page costs several microseconds of page fault; a batch command on a 2.5 MB
// clip touches ~15 MB of new memory, so the faults cost more than the work. Growing the heap
// once and mapping it in one madvise call removes them.

#include <cstddef>

namespace glance::cli {

// What to do with the heap before a command runs.
struct HeapPlan {
  std::size_t bytes = 0;  // pre-map this much of the heap (0: leave the heap alone)
  bool one_arena = true;  // threads allocate from the one pre-mapped heap too
};

// Serves large allocations from the heap (no fresh mmap per block), keeps freed memory for
// the next allocations and pre-maps `plan.bytes` of it. Best effort: on failure the process
// simply takes its page faults.
void warm_heap(const HeapPlan& plan);
// What a run reads and writes, as far as its heap goes.
struct RunSize {
  std::size_t motion_bytes = 0;       // the clip's text, AMC and ASF (mapped, parsed into the heap)
  std::size_t environment_bytes = 0;  // the environment's text
  // Over the outputs made whole: OutputFormat::heap_per_motion_byte, summed.
  double whole_outputs_per_motion_byte = 0.0;
  bool infer_gaze = false;  // the inference's signals and shifts
  // A scene's (--scene) characters' clips, AMC and ASF counted once per character: each is
  // gazed with the others as targets and written in every format of its output folder.
  std::size_t scene_motion_bytes = 0;
};
// The plan for a command: heap_budget() of the existing files named in argv (the --env file's
// as the environment, a --scene file's characters' clips and environment, the others' as the
// clip) and of its outputs. A folder of clips (augment --batch) runs clips on several threads
// at once, each reusing the memory of its previous clip: there every thread gets its own
// arena, so that they never wait for each other's allocations, and warms it with
// warm_thread_heap().
HeapPlan heap_plan(int argc, char** argv);
// About the heap a run of that size uses at its peak, a little more rather than less (a page
// short costs a fault, one too many only its clearing); at most 512 MiB.
std::size_t heap_budget(const RunSize& run);
// Makes `bytes` of the calling thread's own arena ready for use, backed by huge pages where
// the kernel has them (after warm_heap(), which keeps freed memory for the next allocations):
// for a thread about to work through clips that each need up to that much.
void warm_thread_heap(std::size_t bytes);

}  // namespace glance::cli
