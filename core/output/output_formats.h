#pragma once
// The list of everything Glance can write for a character: one row per output format. The
// CLI's --out-* flags, the file names `augment --scene --out-dir` writes and the viewer's
// File > Export entries are all generated from this list, so a new format is one row here
// plus its writer.

#include <span>
#include <string_view>

#include "core/evaluate/augment.h"
#include "core/io/file_io.h"
#include "core/motion/motion.h"
#include "core/scene/scene.h"

namespace glance {

// What a writer sees: one character of a scene, its gazed motion and its gaze track.
struct OutputContext {
  const Scene& scene;
  int character = 0;
  const Motion& motion;  // the character's clip with the gaze applied
  const CharacterGaze& gaze;
};

struct OutputFormat {
  const char* name;         // a word for messages, e.g. "amc"
  const char* flag;         // glance-cli flag without the dashes, e.g. "out-amc"
  const char* suffix;       // a scene's files are <character><suffix>, e.g. "-eyes.csv"
  const char* help;         // its --help line's text
  const char* menu_label;   // the viewer's File > Export entry, e.g. "Export Modified AMC..."
  const char* file_filter;  // the file chooser's filter, e.g. "Acclaim motion\t*.amc"
  // Whether a lone clip's augment needs it (the classic pair: modified AMC and eye file).
  bool required;
  // The file's content. May point into `context.motion`, which must outlive the content.
  FileContent (*write)(const OutputContext& context);
};

// Every output format, in --help and menu order.
std::span<const OutputFormat> output_formats();

// The row called `name`, or nullptr.
const OutputFormat* find_output_format(std::string_view name);

}  // namespace glance
