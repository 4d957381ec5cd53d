#pragma once
// Shared pieces of the gaze tests: a small hand-built skeleton as ASF text, AMC text built
// from channel values, an independent rotation helper, and the angle between two vectors.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/kinematics/pose.h"
#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"

namespace glance::test {

inline constexpr double kDeg = M_PI / 180.0;

// A standing figure, facing +Z, up +Y, left +X: root -> spine (2 up) -> neck (1 up) -> head,
// with a clavicle pair on the spine. `head_axis` / `head_dofs` / `head_name` vary the head.
inline std::string test_asf(const std::string& head_axis = "0 0 0 XYZ",
                            const std::string& head_dofs = "rx ry rz",
                            const std::string& head_name = "head",
                            const std::string& angle_unit = "deg",
                            const std::string& head_direction = "0 1 0") {
  std::string dof_line = head_dofs.empty() ? "" : "    dof " + head_dofs + "\n";
  return ":version 1.10\n:name test\n:units\n  mass 1.0\n  length 1.0\n  angle " + angle_unit +
         "\n:root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n"
         "  orientation 0 0 0\n:bonedata\n"
         "  begin\n    id 1\n    name spine\n    direction 0 1 0\n    length 2\n"
         "    axis 0 0 0 XYZ\n    dof rx ry rz\n  end\n"
         "  begin\n    id 2\n    name neck\n    direction 0 1 0\n    length 1\n"
         "    axis 10 -20 5 XYZ\n    dof rx ry rz\n  end\n"
         "  begin\n    id 3\n    name " +
         head_name + "\n    direction " + head_direction + "\n    length 1\n    axis " + head_axis +
         "\n" + dof_line +
         "  end\n"
         "  begin\n    id 4\n    name lclavicle\n    direction 1 0 0\n    length 1\n"
         "    axis 0 0 0 XYZ\n  end\n"
         "  begin\n    id 5\n    name rclavicle\n    direction -1 0 0\n    length 1\n"
         "    axis 0 0 0 XYZ\n  end\n"
         ":hierarchy\n  begin\n    root spine\n    spine neck lclavicle rclavicle\n"
         "    neck " +
         head_name + "\n  end\n";
}

inline Skeleton make_skeleton(const std::string& asf_text) {
  auto desc = parse_asf(asf_text, "test.asf");
  EXPECT_TRUE(desc) << desc.error().str();
  auto s = build_skeleton(*desc);
  EXPECT_TRUE(s) << s.error().str();
  return std::move(*s);
}

// AMC text for `frames` (each a full channel array in skeleton channel order), numbered from 1.
inline std::string amc_text(const Skeleton& s, const std::vector<std::vector<double>>& frames,
                            bool radians = false) {
  std::string out = ":FULLY-SPECIFIED\n";
  out += radians ? ":RADIANS\n" : ":DEGREES\n";
  char buf[64];
  for (size_t f = 0; f < frames.size(); ++f) {
    out += std::to_string(f + 1) + "\n";
    for (int b = 0; b < s.bone_count(); ++b) {
      const BoneChannels& bc = s.channels(b);
      if (bc.count == 0) continue;
      out += s.name(b);
      for (int c = 0; c < bc.count; ++c) {
        std::snprintf(buf, sizeof buf, " %.10g", frames[f][bc.first + c]);
        out += buf;
      }
      out += "\n";
    }
  }
  return out;
}

inline Motion make_motion(const Skeleton& s, const std::vector<std::vector<double>>& frames,
                          bool radians = false) {
  auto m = parse_amc(amc_text(s, frames, radians), s, "test.amc");
  EXPECT_TRUE(m) << m.error().str();
  return std::move(*m);
}

// Rotation by `angle` about unit `axis` (Rodrigues), written here independently of core/.
inline glm::dmat3 axis_angle(const glm::dvec3& axis, double angle) {
  const glm::dvec3 a = glm::normalize(axis);
  const double c = std::cos(angle), s = std::sin(angle);
  glm::dmat3 k(0.0);  // cross-product matrix, column-major
  k[1][0] = -a.z;
  k[2][0] = a.y;
  k[0][1] = a.z;
  k[2][1] = -a.x;
  k[0][2] = -a.y;
  k[1][2] = a.x;
  glm::dmat3 aat(0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) aat[j][i] = a[i] * a[j];
  return c * glm::dmat3(1.0) + s * k + (1.0 - c) * aat;
}

// Angle in radians between two non-zero vectors, accurate near 0.
inline double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// Angle in radians of the rotation a^T * b (how far two rotations are apart).
inline double rotation_distance(const glm::dmat3& a, const glm::dmat3& b) {
  const glm::dmat3 d = glm::transpose(a) * b;
  const double tr = d[0][0] + d[1][1] + d[2][2];
  const glm::dvec3 v(d[1][2] - d[2][1], d[2][0] - d[0][2], d[0][1] - d[1][0]);
  return std::atan2(0.5 * glm::length(v), 0.5 * (tr - 1.0));
}

// World rotation and start of `bone` by the project's forward kinematics.
struct BonePose {
  glm::dmat3 rotation;
  glm::dvec3 start;
};
inline BonePose bone_pose(const Skeleton& s, int bone, const double* channels, double scale) {
  Pose p;
  p.resize(s.bone_count());
  compute_pose(s, channels, scale, p);
  return {p.rotation[bone], p.start[bone]};
}

}  // namespace glance::test
