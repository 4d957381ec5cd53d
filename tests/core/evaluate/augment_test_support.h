#pragma once
// Environments the augment tests build around a clip's own head path, and line helpers.

#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/gaze/head_frame.h"
#include "core/kinematics/pose.h"
#include "core/motion/motion.h"
#include "tests/core/support/text.h"

namespace glance::test {

// True when `line` is an AMC line of bone `bone` (its first word).
inline bool is_bone_line(const std::string& line, const std::string& bone) {
  size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos) return false;
  size_t j = line.find_first_of(" \t\r", i);
  return line.substr(i, j == std::string::npos ? std::string::npos : j - i) == bone;
}

// Three objects, keyed sparsely (every 4th frame; the reader interpolates in between), around
// the head's captured path, in the axes of the head at frame 0:
//   orbit: circles the head at 20 head lengths, one turn per 240 frames, 3 head lengths up --
//          it passes behind the head, so the character goes idle and fixated in turn;
//   post:  still, 40 head lengths ahead at the start, big, for the clip's first third;
//   fly:   from far left to far right and back up high, fast, appearing at the clip's middle.
inline std::string orbit_environment(const Skeleton& s, const Motion& m, const HeadFrame& h) {
  Pose pose;
  pose.resize(s.bone_count());
  const double scale = m.angle_scale();
  compute_chain_pose(s, h.chain, m.frame(0), scale, pose);
  const glm::dmat3 r0 = pose.rotation[h.bone];
  const glm::dvec3 fwd = r0 * h.forward, up = r0 * h.up, left = r0 * h.left;
  const glm::dvec3 start = pose.start[h.bone];
  const double L = h.length;
  std::string out = "# built by augment_test_support.h\n";
  char buf[256];
  auto key = [&](int number, const char* name, const glm::dvec3& p, double r) {
    std::snprintf(buf, sizeof buf, "%d %s %.9g %.9g %.9g %.9g\n", number, name, p.x, p.y, p.z, r);
    out += buf;
  };
  const int n = m.frame_count();
  for (int f = 0; f < n; f += 4) {
    compute_chain_pose(s, h.chain, m.frame(f), scale, pose);
    const double a = 2.0 * M_PI * f / 240.0;
    const glm::dvec3 c = pose.start[h.bone];
    key(m.frame_numbers[f], "orbit",
        c + 20.0 * L * (std::cos(a) * fwd + std::sin(a) * left) + 3.0 * L * up, 0.5 * L);
  }
  key(m.frame_numbers[0], "post", start + 40.0 * L * fwd, 2.0 * L);
  key(m.frame_numbers[n / 3], "post", start + 40.0 * L * fwd, 2.0 * L);
  key(m.frame_numbers[n / 2], "fly", start + 30.0 * L * (fwd + left) + 10.0 * L * up, 0.2 * L);
  key(m.frame_numbers[n / 2 + n / 8], "fly", start + 30.0 * L * (fwd - left) + 10.0 * L * up,
      0.2 * L);
  key(m.frame_numbers[n / 2 + n / 4], "fly", start + 30.0 * L * (fwd + left) + 25.0 * L * up,
      0.2 * L);
  return out;
}

}  // namespace glance::test
