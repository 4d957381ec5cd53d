#pragma once
// The demo character: a skeleton of our own proportions (a 1.75 m adult, 31 units tall at
// the CMU scale of 1 unit = 1/0.45 inch) with the CMU bone names, dofs and hierarchy, so
// tools written for CMU clips work on it. Every bone's axis is zero: each dof rotates about
// the world axes of the neutral pose, X to the character's left, Y up, Z forward.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace glance::demo {

// Units of the ASF, as CMU writes them.
inline constexpr double kLengthUnits = 0.45;
// Metres per ASF length unit at that scale (1/0.45 inch).
inline constexpr double kMetresPerUnit = 0.0254 / kLengthUnits;

struct DemoDofLimit {
  double lo;
  double hi;
};

struct DemoBone {
  std::string_view name;
  std::string_view parent;           // "root" for the first bone of each chain
  glm::dvec3 direction;              // neutral-pose direction, not yet normalised
  double length;                     // ASF units
  std::string_view dofs;             // "rx ry rz" style, empty for a fixed bone
  std::vector<DemoDofLimit> limits;  // one per dof
};

// The 30 bones in ASF order (ids 1..30); parents come before children.
const std::vector<DemoBone>& demo_bones();
// Index of `name` in demo_bones(); -1 when absent.
int demo_bone_index(std::string_view name);
// Number of dofs of bone `index` (0..3).
int demo_bone_dof_count(int index);
// Root height above the ground at which the neutral pose stands with its soles on y = 0.
double demo_standing_height();
// The whole ASF text of the demo skeleton.
std::string demo_asf_text();

}  // namespace glance::demo
