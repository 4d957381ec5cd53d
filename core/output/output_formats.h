#pragma once
// The list of everything Glance can write for a character: one row per output format. The
// CLI's --out-* flags, the file names `augment --scene --out-dir` writes and the viewer's
// File > Export entries are all generated from this list, so a new format is one row here
// plus its writer.

#include <span>
#include <string_view>

#include "core/evaluate/augment.h"
#include "core/evaluate/gaze_progress.h"
#include "core/io/file_io.h"
#include "core/motion/motion.h"
#include "core/scene/scene.h"

namespace glance {

struct OutputFile;

// What a writer sees: the scene, every character's gazed motion and gaze track, which
// character it writes (-1 for a whole-scene file) and every file this run writes.
struct OutputContext {
  const Scene& scene;
  int character = 0;
  std::span<const Motion* const> motions;       // per character, the clip with the gaze applied
  std::span<const CharacterGaze* const> gazes;  // per character
  std::span<const OutputFile> outputs;          // all files of this run
  double metres_per_unit_override = 0.0;        // > 0: replaces every ASF's own
  // Set while the gaze still runs (the outputs follow it): a streamed format waits for each
  // stretch of frames (ready()); write_outputs() waits for the whole run before the others.
  const GazeProgress* progress = nullptr;

  const SceneCharacter& who() const {
    return scene.characters[static_cast<std::size_t>(character)];
  }
  const Motion& motion() const { return *motions[static_cast<std::size_t>(character)]; }
  const CharacterGaze& gaze() const { return *gazes[static_cast<std::size_t>(character)]; }
  // Metres per ASF length unit of character c (--metres-per-unit, else its ASF's).
  double metres_per_unit(int c) const;
  // Whether this run also writes the format called `name` (for character `character`).
  bool writes(std::string_view name) const;
  // What a streamed format waits with for this character's frames: empty without `progress`.
  FramesReady ready() const;
};

// Whether a format writes one file per character or one for the whole scene.
enum class OutputScope { character, scene };

struct OutputFormat {
  const char* name;  // a word for messages, e.g. "amc"
  // glance-cli flag without the dashes, e.g. "out-amc"; nullptr for a scene-only file.
  const char* flag;
  // In an output folder: a character's file is <character><suffix> (e.g. "-eyes.csv"); a
  // whole-scene file is named `suffix` itself (e.g. "scene.glb").
  const char* suffix;
  const char* help;         // its --help line's text
  const char* menu_label;   // the viewer's File > Export entry, e.g. "Export Modified AMC..."
  const char* file_filter;  // the file chooser's filter, e.g. "Acclaim motion\t*.amc"
  OutputScope scope;
  // Whether an output folder (augment --scene --out-dir, the viewer's scene export) gets it.
  bool in_folder;
  // The file's content. May point into the context's motions and gazes (and be made from
  // them while it is written), which must outlive it.
  FileContent (*write)(const OutputContext& context);
  // The row (by name) this one is written with, or nullptr: its file only makes sense beside
  // that one's (the ASF with eye bones needs the AMC that moves them). glance-cli refuses the
  // flag without the other's; the viewer writes both, the other beside the chosen file.
  const char* needs = nullptr;
  // In an output folder, the row written beside this one in place of `needs`, or nullptr: a
  // folder keeps <character>.amc plain and gives the eye-bone skeleton its own AMC.
  const char* folder_companion = nullptr;
  // Whether its content is made a stretch at a time while it is written (FileContent::more),
  // so that its text is never all in memory.
  bool streamed = false;
  // For a format made whole: the heap its writer holds at its peak, per byte of the clip's text
  // (AMC and ASF), as measured on 135_06, 131_04 and 07_05 (glance-cli sizes the heap it
  // pre-maps by it). A streamed format's stretches need no more than a run's fixed part.
  double heap_per_motion_byte = 0.0;
};

// Every output format, in --help and menu order.
std::span<const OutputFormat> output_formats();

// The row called `name`, or nullptr.
const OutputFormat* find_output_format(std::string_view name);

// Whether the format writes lengths in metres (or centimetres), scaled by the skeleton's metres
// per ASF unit: BVH, glTF, and the ASF with eye bones (24 mm eyes).
bool writes_metric_lengths(const OutputFormat& format);

}  // namespace glance
