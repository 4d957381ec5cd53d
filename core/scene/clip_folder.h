#pragma once
// A folder of clips, as `glance-cli augment --batch` reads it: every `*.amc` under the folder
// (sub-folders included) is one clip, and its skeleton and environment are found by name.
//
// The skeleton is the first of these that exists:
//   1. `<base>.asf` beside the AMC (same base name);
//   2. for a CMU name `<subject>_<take>.amc`, `<subject>.asf` beside it; for
//      `<subject>_<take>-<what>.amc`, `<subject>-<what>.asf` first, then `<subject>.asf`
//      (135_06-martialArts.amc plays on 135-martialArts.asf);
//   3. the only `.asf` of the AMC's folder.
// The environment is `<base>.environment` beside the AMC; else, with an environment folder E,
// `E/<relative folder>/<base>.environment`, then `E/<base>.environment`; else none. The file
// beside the clip wins over E.

#include <cstdint>
#include <string>
#include <vector>

#include "core/util/error.h"

namespace glance {

// One clip of the folder and what was found for it.
struct FolderClip {
  std::string amc;              // its path: the folder as given, then the path below it
  std::string relative_folder;  // its folder below the batch folder ("" at the top, "a/b")
  std::string base;             // its file name without ".amc"
  std::string asf;              // the skeleton; empty when none was found (see `problem`)
  std::string environment;      // its environment; empty when there is none
  std::string problem;          // why no skeleton was found; empty when one was
  std::uintmax_t bytes = 0;     // the AMC's size
};

struct ClipFolderOptions {
  std::string env_dir;  // the environment folder E; empty: environments beside the clips only
  std::string skip;     // a folder not to look into (an output folder inside the batch folder)
};

// Every clip under `dir`, sorted by path, with its skeleton and environment (or the problem).
// Sub-folders that cannot be read are passed over. Fails when `dir` is not a folder or cannot
// be read.
Expected<std::vector<FolderClip>> find_folder_clips(const std::string& dir,
                                                    const ClipFolderOptions& options = {});

// The skeleton names rule 2 tries for an AMC named `base` (without ".amc"), in order:
// {"135-martialArts.asf", "135.asf"} for "135_06-martialArts", {"08.asf"} for "08_04", none for
// a name without a subject and a take ("walk", "_01", "08_").
std::vector<std::string> cmu_skeleton_names(const std::string& base);

}  // namespace glance
