#include "heap_warmup.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include <cstdlib>

#include <malloc.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/io/scene_reader.h"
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

// The size of the file at `path`, 0 when it is not a regular file.
std::size_t file_bytes(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) ? static_cast<std::size_t>(st.st_size)
                                                             : 0;
}

// A scene file's characters' clips and its environment (nothing when it cannot be read: the
// command itself reports why).
void add_scene(const std::string& path, RunSize& run) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto scene = parse_scene(text, path);
  if (!scene) return;
  for (const SceneCharacterLine& c : scene->characters)
    run.scene_motion_bytes += file_bytes(c.asf_path) + file_bytes(c.amc_path);
  if (!scene->environment_path.empty())
    run.environment_bytes += file_bytes(scene->environment_path);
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

std::size_t heap_budget(const RunSize& run) {
  // Measured peaks (glance-cli augment, the heap grown from nothing: 135_06, 131_04 and 07_05,
  // with and without the five moving objects, thesis and natural, every output format; 135_06
  // repeated to 15 and 150 MB): a parsed clip (its values, where its lines are, the gazed
  // channels' values as read), its gaze track and the stretches of the streamed outputs come to
  // 1.2-1.5 times its text; a parsed environment and the track sampled from it on the clip's
  // frames to 2.4-3.4 times its text; the inference to 0.7 times the clip's; the libraries' own
  // buffers and what the arena leaves between blocks to under 1 MiB. Each term is taken at the
  // top of its range: the budget came out 2-30% above every peak measured (135_06 with its
  // environment, the AMC and the eye file: 7.1 MB against 5.5-5.7 MB). A scene's character
  // came to 12.7-13.5 times its clip's text (the demo's street of 16 characters and its five
  // by the rolling spheres, every format in the folder, each character seeing the others).
  const double motion = static_cast<double>(run.motion_bytes);
  const double bytes = 1.5 * motion + 3.5 * static_cast<double>(run.environment_bytes) +
                       (run.infer_gaze ? 0.8 * motion : 0.0) +
                       run.whole_outputs_per_motion_byte * motion +
                       14.0 * static_cast<double>(run.scene_motion_bytes) + double(1u << 20);
  return static_cast<std::size_t>(std::llround(std::min(bytes, double(std::size_t{512} << 20))));
}

HeapPlan heap_plan(int argc, char** argv) {
  // A batch's threads warm their own arenas for the clips they get (warm_thread_heap()).
  for (int i = 2; i < argc; ++i)
    if (std::strcmp(argv[i], "--batch") == 0 || std::strncmp(argv[i], "--batch=", 8) == 0)
      return {heap_budget({}), false};
  RunSize run;
  for (int i = 2; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const std::size_t eq = arg.find('=');
    const std::string_view name = arg.starts_with("--") ? arg.substr(2, eq - 2) : "";
    // The flag's value: after its '=', else the next word.
    const char* value = eq != std::string_view::npos ? argv[i] + eq + 1 : nullptr;
    if (name.starts_with("out-") && name != "out-dir") {
      // An output file's old size says nothing about the run; a format made whole costs its
      // share of the clip's text.
      for (const OutputFormat& f : output_formats())
        if (f.flag && name == f.flag) run.whole_outputs_per_motion_byte += f.heap_per_motion_byte;
      if (!value) ++i;
      continue;
    }
    if (name == "infer-gaze") run.infer_gaze = true;
    const bool environment = name == "env";
    if (environment && !value) {
      if (++i >= argc) break;
      value = argv[i];
    }
    if (name == "scene") {
      if (!value && ++i < argc) value = argv[i];
      if (value) add_scene(value, run);
      continue;
    }
    (environment ? run.environment_bytes : run.motion_bytes) += file_bytes(value ? value : argv[i]);
  }
  return {heap_budget(run), true};
}

}  // namespace glance::cli
