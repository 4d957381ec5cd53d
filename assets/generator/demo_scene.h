#pragma once
// The multi-character demo scenes (.scene): which motion each character plays, where.

#include <string>
#include <string_view>
#include <vector>

namespace glance::demo {

// One `character` line: paths are relative to the scene file, the offset is in world ASF
// units, the heading in degrees about +Y (0 faces +Z).
struct SceneCharacter {
  std::string name;
  std::string_view amc;
  double x, y, z;
  double heading_deg;
};

// Five characters standing in a row along X, facing the spheres' paths (Fig. 3.5).
std::vector<SceneCharacter> rolling_spheres_characters();
// Sixteen characters, four on each corner of an intersection at the origin (Fig. 3.6).
std::vector<SceneCharacter> street_characters();

// The scene's text: `comment` as '#' lines, the characters (all on glance-demo.asf), then
// the environment line.
std::string scene_text(std::string_view comment, const std::vector<SceneCharacter>& characters,
                       std::string_view environment);

}  // namespace glance::demo
