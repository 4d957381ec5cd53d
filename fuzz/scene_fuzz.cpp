// .scene files: parse_scene refuses with a printable message, or gives at least one character,
// each with a plain name used once, both paths resolved against the scene file's folder and a
// finite placement (a rotation about +Y), and an environment path with its line or neither.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

#include "core/io/scene_reader.h"
#include "fuzz/fuzz_support.h"

namespace glance::fuzz {
namespace {

// In an absolute folder, so every resolved path is absolute.
constexpr std::string_view kFile = "/fuzz/scenes/fuzz.scene";

bool resolved(const std::string& path) {
  return !path.empty() && std::filesystem::path(path).is_absolute();
}

void check_placement(const ScenePlacement& p) {
  GLANCE_FUZZ_CHECK(std::isfinite(p.offset.x) && std::isfinite(p.offset.y) &&
                    std::isfinite(p.offset.z) && std::isfinite(p.heading_deg));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) GLANCE_FUZZ_CHECK(std::abs(p.rotation[c][r]) <= 1.0);
  GLANCE_FUZZ_CHECK(p.rotation[1][1] == 1.0);  // about +Y: the Y axis stays
}

void check_scene(const SceneDesc& scene) {
  GLANCE_FUZZ_CHECK(scene.file == kFile);
  GLANCE_FUZZ_CHECK(!scene.characters.empty());
  std::set<std::string> names;
  for (const SceneCharacterLine& c : scene.characters) {
    GLANCE_FUZZ_CHECK(!c.name.empty() && c.name[0] != '.');
    GLANCE_FUZZ_CHECK(
        c.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                 "0123456789_-.") == std::string::npos);
    GLANCE_FUZZ_CHECK(names.insert(c.name).second);
    GLANCE_FUZZ_CHECK(resolved(c.asf_path) && resolved(c.amc_path));
    GLANCE_FUZZ_CHECK(c.line >= 1);
    check_placement(c.placement);
  }
  GLANCE_FUZZ_CHECK((scene.environment_line == 0) == scene.environment_path.empty());
  if (scene.environment_line != 0) GLANCE_FUZZ_CHECK(resolved(scene.environment_path));
}

void fuzz_one(std::string_view text) {
  const Expected<SceneDesc> scene = parse_scene(text, std::string(kFile));
  if (const SceneDesc* d = accepted(scene, kFile)) check_scene(*d);
}

}  // namespace
}  // namespace glance::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  glance::fuzz::fuzz_one(glance::fuzz::as_text(data, size));
  return 0;
}
