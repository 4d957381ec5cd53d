#include "core/output/output_formats.h"

#include "core/io/amc_writer.h"
#include "core/io/eye_csv_writer.h"

namespace glance {

namespace {

FileContent write_amc(const OutputContext& c) {
  return amc_file_content(c.motion, c.scene.characters[c.character].skeleton);
}

FileContent write_eyes(const OutputContext& c) {
  // The natural model's files carry its blink column.
  const GazeModel model = c.scene.characters[c.character].params.model;
  return FileContent::of_text(format_eye_csv(c.gaze.track, c.motion.frame_numbers,
                                             c.gaze.target_names, eye_csv_has_blink(model)));
}

const OutputFormat kFormats[] = {
    {"amc", "out-amc", ".amc", "the clip with the gaze applied (AMC)", "Export Modified AMC...",
     "Acclaim motion\t*.amc", true, write_amc},
    {"eyes", "out-eyes", "-eyes.csv", "the eye file: gaze per frame (CSV)", "Export Eye File...",
     "Eye CSV\t*.csv", true, write_eyes},
};

}  // namespace

std::span<const OutputFormat> output_formats() { return kFormats; }

const OutputFormat* find_output_format(std::string_view name) {
  for (const OutputFormat& f : kFormats)
    if (name == f.name) return &f;
  return nullptr;
}

}  // namespace glance
