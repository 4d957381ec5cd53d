#include "assets/generator/demo_scene.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "assets/generator/number_text.h"

namespace glance::demo {

std::vector<SceneCharacter> rolling_spheres_characters() {
  return {
      {"ana", "still.amc", -50.0, 0.0, 0.0, 8.0},  {"ben", "idle-shift.amc", -25.0, 0.0, 0.0, -4.0},
      {"cleo", "still.amc", 0.0, 0.0, 0.0, 0.0},   {"dev", "idle-shift.amc", 25.0, 0.0, -3.0, 12.0},
      {"eli", "still.amc", 50.0, 0.0, 2.0, -10.0},
  };
}

std::vector<SceneCharacter> street_characters() {
  // The roads are 110 units wide (6.2 m) along X and along Z; sidewalks start past 60.
  // Per corner: three people standing and looking towards the crossing, one marching on the
  // spot along the sidewalk. The corner's signs mirror one layout; small turns vary it.
  struct Spot {
    double x, z;
    std::string_view amc;
    double turn;  // degrees added to the heading
  };
  const Spot spots[4] = {{68.0, 70.0, "still.amc", 0.0},
                         {96.0, 66.0, "idle-shift.amc", 10.0},
                         {70.0, 98.0, "idle-shift.amc", -12.0},
                         {124.0, 72.0, "walk-in-place.amc", 0.0}};
  const int signs[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  const char* corner_names[4] = {"ne", "nw", "sw", "se"};
  std::vector<SceneCharacter> characters;
  for (int c = 0; c < 4; ++c) {
    for (int s = 0; s < 4; ++s) {
      const double x = signs[c][0] * spots[s].x;
      const double z = signs[c][1] * spots[s].z;
      double heading;
      if (spots[s].amc == "walk-in-place.amc") {
        heading = signs[c][0] > 0 ? -90.0 : 90.0;  // facing along the sidewalk, to the crossing
      } else {
        // Heading h faces (sin h, 0, cos h): this one faces the middle of the crossing.
        heading = std::atan2(-x, -z) * 180.0 / std::numbers::pi + spots[s].turn * signs[c][0];
      }
      characters.push_back(
          {std::string(corner_names[c]) + std::to_string(s + 1), spots[s].amc, x, 0.0, z, heading});
    }
  }
  return characters;
}

std::string scene_text(std::string_view comment, const std::vector<SceneCharacter>& characters,
                       std::string_view environment) {
  std::ostringstream out;
  std::istringstream lines{std::string(comment)};
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << "# character <name> <asf> <amc> <x> <y> <z> <heading_deg>\n";
  for (const SceneCharacter& c : characters)
    out << "character " << c.name << " glance-demo.asf " << c.amc << " " << number_text(c.x, 3)
        << " " << number_text(c.y, 3) << " " << number_text(c.z, 3) << " "
        << number_text(c.heading_deg, 2) << "\n";
  out << "\nenvironment " << environment << "\n";
  return out.str();
}

}  // namespace glance::demo
