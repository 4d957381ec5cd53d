#include "core/output/output_formats.h"

#include "core/io/amc_writer.h"
#include "core/io/eye_csv_writer.h"
#include "core/output/asf_writer.h"
#include "core/output/bvh_writer.h"
#include "core/output/gltf_writer.h"
#include "core/output/output_files.h"

namespace glance {

namespace {

FileContent write_amc(const OutputContext& c) {
  // Beside an ASF with eye bones, the AMC is that skeleton's: its frames move the eyes too.
  // (An output folder writes that pair under its own names and keeps this AMC plain.)
  if (c.writes("asf") && !c.writes("amc-eyebones")) return write_amc_with_eyes(c);
  return amc_file_content(c.motion(), c.who().skeleton, {}, 0, c.ready());
}

FileContent write_eyes(const OutputContext& c) {
  // The natural model's files carry its blink column.
  return eye_csv_content(c.gaze().track, c.motion().frame_numbers, c.gaze().target_names,
                         eye_csv_has_blink(c.who().params.model), c.ready());
}

using S = OutputScope;

const OutputFormat kFormats[] = {
    {"amc", "out-amc", ".amc", "the clip with the gaze applied (AMC)", "Export Modified AMC...",
     "Acclaim motion\t*.amc", S::character, true, write_amc, nullptr, nullptr, true},
    {"eyes", "out-eyes", "-eyes.csv", "the eye file: gaze per frame (CSV)", "Export Eye File...",
     "Eye CSV\t*.csv", S::character, true, write_eyes, nullptr, nullptr, true},
    {"bvh", "out-bvh", ".bvh", "the skeleton, its gazed motion and the eyes (Biovision BVH)",
     "Export BVH...", "Biovision BVH\t*.bvh", S::character, true, write_bvh, nullptr, nullptr,
     false, 2.1},
    {"gltf", "out-gltf", ".glb", "the character as an animated, skinned figure (glTF binary)",
     "Export glTF (GLB)...", "glTF binary\t*.glb", S::character, true, gltf_character_content,
     nullptr, nullptr, false, 1.2},
    {"scene-gltf", nullptr, "scene.glb",
     "every character and the environment's objects (glTF binary)", "Export Scene glTF (GLB)...",
     "glTF binary\t*.glb", S::scene, true, gltf_scene_content, nullptr, nullptr, false, 1.2},
    {"asf", "out-asf", "-eyebones.asf",
     "the skeleton with eye bones (ASF); needs --out-amc, whose AMC then moves them",
     "Export Skeleton with Eye Bones (ASF)...", "Acclaim skeleton\t*.asf", S::character, true,
     write_asf_with_eyes, "amc", "amc-eyebones", false, 0.25},
    // The AMC of that skeleton under a name of its own, so that an output folder holds the
    // pair (<character>-eyebones.asf and .amc) beside the plain <character>.amc.
    {"amc-eyebones", nullptr, "-eyebones.amc", "the AMC of the skeleton with eye bones",
     "Export Motion for the Eye Bones (AMC)...", "Acclaim motion\t*.amc", S::character, true,
     write_amc_with_eyes, nullptr, nullptr, true},
};

}  // namespace

double OutputContext::metres_per_unit(int c) const {
  return metres_per_unit_override > 0.0
             ? metres_per_unit_override
             : scene.characters[static_cast<std::size_t>(c)].metres_per_unit;
}

FramesReady OutputContext::ready() const {
  if (!progress) return {};
  return [p = progress, c = character](int frames) { p->wait_for(c, frames); };
}

bool OutputContext::writes(std::string_view name) const {
  for (const OutputFile& f : outputs)
    if (name == f.format->name && (f.character == character || f.format->scope == S::scene))
      return true;
  return false;
}

std::span<const OutputFormat> output_formats() { return kFormats; }

const OutputFormat* find_output_format(std::string_view name) {
  for (const OutputFormat& f : kFormats)
    if (name == f.name) return &f;
  return nullptr;
}

bool writes_metric_lengths(const OutputFormat& format) {
  for (const char* name : {"bvh", "gltf", "scene-gltf", "asf"})
    if (std::string_view(format.name) == name) return true;
  return false;
}

}  // namespace glance
