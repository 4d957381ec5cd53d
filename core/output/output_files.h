#pragma once
// Writing a scene's outputs: which files, the one guard every export passes (never an input,
// never one file twice, ask before replacing), and one atomic write of them all.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/evaluate/augment.h"
#include "core/io/file_io.h"
#include "core/motion/motion.h"
#include "core/output/output_formats.h"
#include "core/scene/scene.h"
#include "core/util/error.h"

namespace glance {

// One file to write: a format's output for one character (-1 for a whole-scene file).
struct OutputFile {
  std::string path;
  const OutputFormat* format = nullptr;
  int character = 0;
};

// Every format an output folder gets (OutputFormat::in_folder) into folder `dir`: for each
// character in order, <dir>/<character name><suffix> of each per-character format in list
// order, then <dir>/<suffix> of each whole-scene format.
std::vector<OutputFile> scene_output_files(const Scene& scene, const std::string& dir);

// The name a format's file has in an output folder: <dir>/<character><suffix> for a
// per-character format, <dir>/<suffix> for a whole-scene one.
std::string folder_file_path(const std::string& dir, const std::string& character,
                             const OutputFormat& format);

// The files of a lone clip's output folder (augment --batch) for `formats`, chosen from the
// per-character rows: <dir>/<character><suffix> of each, and of each one's
// OutputFormat::folder_companion, once each in list order; character 0. Whole-scene rows are
// left out (a clip has no scene file).
std::vector<OutputFile> clip_folder_files(const std::string& dir, const std::string& character,
                                          std::span<const OutputFormat* const> formats);

// Asks a yes/no question; true means go ahead.
using ConfirmReplace = std::function<bool(const std::string& question)>;

// The guard of every export. Fails when an output is one of `inputs` ("output O is an input
// (I)") or two outputs are one file ("--F1 and --F2 are the same file"). When `confirm` is set
// and outputs exist already, asks it once ("O exists. Replace it?" or "N of the M files in D
// exist. Replace them?") and fails with "not replaced" on a no; without `confirm` existing
// files are replaced.
Expected<void> guard_outputs(const std::vector<OutputFile>& outputs,
                             const std::vector<std::string>& inputs,
                             const ConfirmReplace& confirm = nullptr);

// Writes every output with its format's writer from the gaze results: `motions[c]` and
// `gaze[c]` are character c's gazed motion and track; `metres_per_unit` > 0 replaces every
// ASF's own scale (--metres-per-unit). All files are written to temporaries first and then
// renamed together (file_io.h), with the `extra` files a caller made itself (the environment
// an inference wrote). Fails as write_files_atomic() does.
//
// With `progress`, the gaze is still running on another thread: the streamed formats are made
// and written as its frames are done, every other one once it has finished.
Expected<void> write_outputs(const Scene& scene, const std::vector<const Motion*>& motions,
                             const std::vector<const CharacterGaze*>& gaze,
                             const std::vector<OutputFile>& outputs, double metres_per_unit = 0.0,
                             std::vector<FileWrite> extra = {},
                             const GazeProgress* progress = nullptr);

// The same after augment_scene_in_place(): character c's motion is scene.characters[c]'s own
// (gazed in place) and its track `gaze[c]`.
Expected<void> write_outputs(const Scene& scene, const std::vector<CharacterGaze>& gaze,
                             const std::vector<OutputFile>& outputs, double metres_per_unit = 0.0,
                             std::vector<FileWrite> extra = {},
                             const GazeProgress* progress = nullptr);

}  // namespace glance
