#pragma once
// glance-cli augment --batch DIR --out-dir D: every clip of a folder (core/scene/clip_folder.h)
// through the same load, gaze and writers as a single run, several clips at once.

#include <cstddef>
#include <string>
#include <vector>

#include "core/gaze/gaze_params.h"
#include "core/output/output_formats.h"

namespace glance::cli {

struct BatchOptions {
  std::string dir;      // the folder of clips
  std::string out_dir;  // D: clip DIR/<folder>/<base>.amc writes D/<folder>/<base><suffix>
  std::string env_dir;  // environments for clips without one beside them; empty: none
  std::vector<const OutputFormat*> formats;  // per-character rows (folder companions added)
  GazeParams params;
  double metres_per_unit = 0.0;  // > 0: --metres-per-unit
  std::size_t jobs = 1;          // clips at once
  bool dry_run = false;          // list what would be done, write nothing
  bool progress = false;         // draw the progress bar on stderr
};

// Runs the batch: one "file:line: message" line on stderr per failed clip (the others go
// on), then the summary line "augment: N clips written, M failed, T s". Returns 2 when the
// folder has no clip or cannot be read, or any clip failed; 0 otherwise.
int run_augment_batch(const BatchOptions& options);

}  // namespace glance::cli
