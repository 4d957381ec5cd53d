#pragma once
// The editable skeleton an ASF file describes, kept close to the file: names, the
// hierarchy as parent/child pairs, units as written. build_skeleton() validates it and
// turns it into the flat runtime Skeleton.

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "core/kinematics/dof.h"

namespace glance {

enum class AngleUnit { degrees, radians };

// An Euler order as the ASF writes it ("XYZ", "ZYX", ...): axis[0] is applied first.
struct EulerOrder {
  std::array<int, 3> axis{0, 1, 2};  // 0 = X, 1 = Y, 2 = Z
};

struct AsfUnits {
  double mass = 1.0;    // numeric value, or 1 when the file gives a word
  double length = 1.0;  // scale the CMU files write as "length 0.45"
  AngleUnit angle = AngleUnit::degrees;
  std::string mass_word;    // "kg" when written as a word, else empty
  std::string length_word;  // "m", "mm", "in" ... when written as a word, else empty
};

struct DofLimit {
  double lo = -1e300;  // -inf in the file reads as -infinity
  double hi = 1e300;
};

struct BoneDesc {
  int id = 0;
  std::string name;
  glm::dvec3 direction{0.0, 0.0, 0.0};  // normalised on read
  double length = 0.0;
  glm::dvec3 axis{0.0, 0.0, 0.0};  // x, y, z angles of the bone's axis frame
  EulerOrder axis_order;
  std::vector<Dof> dofs;         // in the order AMC lines carry them
  std::vector<DofLimit> limits;  // one per dof, or empty
  int line = 0;                  // where "begin" was, for messages
};

struct RootDesc {
  std::vector<Dof> order;  // the AMC channel order of the root
  EulerOrder axis_order;   // order of the orientation angles
  glm::dvec3 position{0.0, 0.0, 0.0};
  glm::dvec3 orientation{0.0, 0.0, 0.0};  // x, y, z angles
};

struct HierarchyLink {
  std::string parent;
  std::string child;
  int line = 0;
};

struct SkeletonDesc {
  std::string file;  // path it was read from, for messages
  std::string version;
  std::string name;
  AsfUnits units;
  std::string documentation;
  RootDesc root;
  std::vector<BoneDesc> bones;  // in file order, root excluded
  std::vector<HierarchyLink> hierarchy;
};

}  // namespace glance
