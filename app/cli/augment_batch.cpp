#include "augment_batch.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>
#include <optional>
#include <system_error>
#include <utility>

#include <sys/stat.h>

#include "clip_loader.h"
#include "core/evaluate/augment.h"
#include "core/output/output_files.h"
#include "core/output/output_formats.h"
#include "core/scene/clip_folder.h"
#include "core/scene/figure_size.h"
#include "core/scene/scene_loader.h"
#include "core/util/parallel_for.h"
#include "heap_warmup.h"
#include "progress_bar.h"

namespace glance::cli {

namespace {

namespace fs = std::filesystem;

// A clip of the folder and the files it writes.
struct BatchClip {
  FolderClip clip;
  std::vector<OutputFile> outputs;
};

// A file's device and inode, or nullopt when there is no such file.
std::optional<std::pair<dev_t, ino_t>> identity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return std::make_pair(st.st_dev, st.st_ino);
}

// Gives a problem to each clip with an output that is an input of the batch (any clip's AMC,
// skeleton or environment, whatever the path or link it is reached by) or an output of a
// clip before it. (Each clip's own run passes guard_outputs() as well.)
void check_outputs_across_clips(std::vector<BatchClip>& clips) {
  std::map<std::pair<dev_t, ino_t>, std::string> inputs;  // file -> its path as found
  for (const BatchClip& c : clips)
    for (const std::string* p : {&c.clip.amc, &c.clip.asf, &c.clip.environment})
      if (auto id = p->empty() ? std::nullopt : identity(*p)) inputs.emplace(*id, *p);
  std::map<std::string, std::string> written;  // output path (all under D) -> its clip's AMC
  for (BatchClip& c : clips) {
    if (!c.clip.problem.empty()) continue;
    std::vector<std::string> keys;
    for (const OutputFile& out : c.outputs) {
      keys.push_back(fs::path(out.path).lexically_normal().string());
      const auto id = identity(out.path);
      if (auto in = id ? inputs.find(*id) : inputs.end(); in != inputs.end())
        c.clip.problem = "output " + out.path + " is an input (" + in->second + ")";
      else if (auto other = written.find(keys.back()); other != written.end())
        c.clip.problem = "output " + out.path + " is written for " + other->second + " already";
      if (!c.clip.problem.empty()) break;
    }
    if (c.clip.problem.empty())
      for (const std::string& key : keys) written.emplace(key, c.clip.amc);
  }
}

// The error as one line about the clip: "file:line: message" as the error names it, else
// prefixed with the clip's AMC.
std::string about(const BatchClip& c, const Error& e) {
  return e.file.empty() ? c.clip.amc + ": " + e.str() : e.str();
}

// Loads, gazes and writes one clip as a single run with the same files does; "" when done,
// else its failure line. Load warnings are printed through `bar`.
std::string run_clip(const BatchClip& c, const BatchOptions& o, ProgressBar& bar) {
  if (!c.clip.problem.empty()) return c.clip.amc + ": " + c.clip.problem;
  const SceneFiles files{c.clip.asf, c.clip.amc, c.clip.environment};
  if (auto guard = guard_outputs(c.outputs, {files.asf, files.amc, files.environment}); !guard)
    return about(c, guard.error());
  // Read into memory the thread reuses from clip to clip: mapping and unmapping every file
  // costs more on a VM, with several threads of one process changing its mappings at once.
  auto scene = load_scene(files, SceneLoadOptions{o.params, FileAccess::copy});
  if (!scene) return about(c, scene.error());
  for (const std::string& w : scene->characters.front().motion.warnings)
    bar.print(c.clip.amc + ": warning: " + w);
  if (!(o.metres_per_unit > 0.0) &&
      std::any_of(c.outputs.begin(), c.outputs.end(),
                  [](const OutputFile& f) { return writes_metric_lengths(*f.format); }))
    for (const Error& w : figure_size_warnings(*scene))
      bar.print(w.file + ": warning: " + w.message);
  // The scene was loaded for this clip only: its motion is rewritten in place.
  auto results = augment_scene_in_place(*scene);
  if (!results) return about(c, results.error());
  const fs::path folder = fs::path(c.outputs.front().path).parent_path();
  std::error_code ec;
  if (!folder.empty()) fs::create_directories(folder, ec);
  if (ec) return folder.string() + ": cannot create the output folder: " + ec.message();
  if (auto written = write_outputs(*scene, *results, c.outputs, o.metres_per_unit); !written)
    return about(c, written.error());
  return "";
}

void print_plan(const BatchClip& c) {
  std::printf("%s\n  skeleton     %s\n  environment  %s\n", c.clip.amc.c_str(), c.clip.asf.c_str(),
              c.clip.environment.empty() ? "none" : c.clip.environment.c_str());
  for (const OutputFile& out : c.outputs) std::printf("  output       %s\n", out.path.c_str());
}

// "1 clip", "2 clips"
std::string clips_count(std::size_t n) { return std::to_string(n) + (n == 1 ? " clip" : " clips"); }

}  // namespace

int run_augment_batch(const BatchOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (std::error_code ec; !o.env_dir.empty() && !fs::is_directory(o.env_dir, ec)) {
    report("augment: --env-dir " + o.env_dir + ": not a folder");
    return 2;
  }
  auto found = find_folder_clips(o.dir, ClipFolderOptions{o.env_dir, o.out_dir});
  if (!found) {
    report("augment: " + found.error().str());
    return 2;
  }
  if (found->empty()) {
    report("augment: " + o.dir + ": no .amc file in the folder or its sub-folders");
    return 2;
  }
  std::vector<BatchClip> clips;
  std::uintmax_t total_bytes = 0;
  for (FolderClip& f : *found) {
    BatchClip c{std::move(f), {}};
    const std::string folder = (fs::path(o.out_dir) / c.clip.relative_folder).string();
    c.outputs = clip_folder_files(folder, c.clip.base, o.formats);
    total_bytes += c.clip.bytes;
    clips.push_back(std::move(c));
  }
  check_outputs_across_clips(clips);

  std::atomic<std::size_t> failed{0};
  ProgressBar bar(clips.size(), total_bytes, "clips", o.progress && !o.dry_run);
  if (o.dry_run) {
    for (const BatchClip& c : clips) {
      if (c.clip.problem.empty()) {
        print_plan(c);
        continue;
      }
      ++failed;
      bar.print(c.clip.amc + ": " + c.clip.problem);
    }
  } else {
    // Each thread makes ready the memory of the largest clip once: every clip then reuses it.
    std::size_t heap_per_clip = 0;
    for (const BatchClip& c : clips) {
      std::error_code ec;
      const std::uintmax_t env =
          c.clip.environment.empty() ? 0 : fs::file_size(c.clip.environment, ec);
      RunSize run{c.clip.bytes, ec ? 0 : static_cast<std::size_t>(env)};
      for (const OutputFile& out : c.outputs)
        run.whole_outputs_per_motion_byte += out.format->heap_per_motion_byte;
      // A batch reads each clip's text into the heap.
      heap_per_clip = std::max(heap_per_clip, c.clip.bytes + heap_budget(run));
    }
    // Largest clips first, so that the last to finish are short and the jobs end together.
    std::vector<std::size_t> order(clips.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return clips[a].clip.bytes > clips[b].clip.bytes;
    });
    parallel_for(
        order.size(),
        [&](std::size_t i) {
          const BatchClip& c = clips[order[i]];
          const ParallelForCap one_thread(1);  // a clip's files are written on its own thread
          if (thread_local bool warmed = false; !warmed) {
            warm_thread_heap(heap_per_clip);
            warmed = true;
          }
          if (std::string failure = run_clip(c, o, bar); !failure.empty()) {
            ++failed;
            bar.print(failure);
          }
          bar.advance(c.clip.bytes);
        },
        o.jobs);
  }
  bar.finish();

  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::size_t good = clips.size() - failed;
  std::fprintf(stderr, "augment: %s%s %s, %zu failed, %.2f s\n", o.dry_run ? "dry run: " : "",
               clips_count(good).c_str(), o.dry_run ? "to write" : "written", failed.load(),
               seconds);
  return failed > 0 ? 2 : 0;
}

}  // namespace glance::cli
