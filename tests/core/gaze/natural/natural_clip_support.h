#pragma once
// The natural-model tests on real clips (../shared/mocap): loading a clip, its captured head
// path, and measurements taken from the model's written outputs -- the AMC read back and the
// eye file's rows -- rather than from the solver's own state.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec3.hpp>

#include "core/evaluate/augment.h"
#include "core/gaze/head_frame.h"
#include "core/io/amc_reader.h"
#include "core/io/amc_writer.h"
#include "core/io/asf_reader.h"
#include "core/io/eye_csv_writer.h"
#include "core/kinematics/pose.h"
#include "tests/core/gaze/gaze_test_support.h"
#include "tests/core/support/shared_data.h"

namespace glance::test {

struct Loaded {
  Skeleton s;
  Motion m;
  HeadFrame h;
};

inline Loaded load_clip(const std::string& asf, const std::string& amc, const GazeParams& p) {
  auto s = load_asf(shared_path("mocap/" + asf));
  EXPECT_TRUE(s);
  auto m = load_amc(shared_path("mocap/" + amc), *s);
  EXPECT_TRUE(m);
  auto h = build_head_frame(*s, p);
  EXPECT_TRUE(h);
  return {std::move(*s), std::move(*m), std::move(*h)};
}

// The world rotation and start of bone `b` on every frame of `m`.
struct BonePath {
  std::vector<glm::dvec3> start;
  std::vector<glm::dmat3> rotation;
};
inline BonePath bone_path(const Skeleton& s, const Motion& m, int b) {
  BonePath out;
  Pose pose;
  pose.resize(s.bone_count());
  for (int f = 0; f < m.frame_count(); ++f) {
    compute_pose(s, m.frame(f), m.angle_scale(), pose);
    out.start.push_back(pose.start[b]);
    out.rotation.push_back(pose.rotation[b]);
  }
  return out;
}

// Axis times angle (radians) of rotation `r`.
inline glm::dvec3 rotation_vector(const glm::dmat3& r) {
  const glm::dvec3 v(r[1][2] - r[2][1], r[2][0] - r[0][2], r[0][1] - r[1][0]);
  const double s = 0.5 * glm::length(v), c = 0.5 * (r[0][0] + r[1][1] + r[2][2] - 1.0);
  const double angle = std::atan2(s, c);
  return s > 1e-12 ? v * (0.5 * angle / s) : glm::dvec3(0.0);
}

// The largest angular acceleration (deg/s^2, frames 2..) of the rotation added to bone `b`
// between the captured motion and the written one: D_f = A_f^T R_f, its angular velocity
// from consecutive frames at `fps`, and the change of that velocity per second. `at` gets the
// frame. Over frames [from, to] only when given.
inline double peak_added_acceleration(const Skeleton& s, const Motion& captured,
                                      const Motion& written, int b, double fps, int* at = nullptr,
                                      int from = 2, int to = -1) {
  const BonePath a = bone_path(s, captured, b), r = bone_path(s, written, b);
  const int n = captured.frame_count();
  std::vector<glm::dvec3> w(n, glm::dvec3(0.0));
  glm::dmat3 prev = glm::transpose(a.rotation[0]) * r.rotation[0];
  for (int f = 1; f < n; ++f) {
    const glm::dmat3 d = glm::transpose(a.rotation[f]) * r.rotation[f];
    w[f] = rotation_vector(glm::transpose(prev) * d) * fps;
    prev = d;
  }
  double peak = 0.0;
  for (int f = std::max(from, 2); f < n && (to < 0 || f <= to); ++f) {
    const double acc = glm::length(w[f] - w[f - 1]) * fps / kDeg;
    if (acc > peak) {
      peak = acc;
      if (at) *at = f;
    }
  }
  return peak;
}

// One row of the eye file, split at its commas (names here hold none).
struct EyeRow {
  std::vector<std::string> cell;
  const std::string& target() const { return cell[2]; }
  double number(int i) const { return std::stod(cell[i]); }
  // Eye e's yaw and pitch in the head, degrees; its centre and direction.
  double yaw(int e) const { return number(8 + 2 * e); }
  double pitch(int e) const { return number(9 + 2 * e); }
  glm::dvec3 centre(int e) const {
    return {number(12 + 6 * e), number(13 + 6 * e), number(14 + 6 * e)};
  }
  glm::dvec3 dir(int e) const {
    return {number(15 + 6 * e), number(16 + 6 * e), number(17 + 6 * e)};
  }
  double blink() const { return number(24); }
  double lid(int e) const { return number(25 + e); }
};
inline std::vector<EyeRow> eye_rows(const std::string& csv) {
  std::vector<EyeRow> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    EyeRow r;
    std::string cell;
    std::istringstream cells(line);
    while (std::getline(cells, cell, ',')) r.cell.push_back(cell);
    rows.push_back(std::move(r));
  }
  return rows;
}

// A natural-model run written out and read back: the AMC text parsed with the skeleton and the
// eye file's rows.
struct Written {
  Motion motion;
  std::vector<EyeRow> rows;
  std::string amc, csv;
};
inline Written run_written(const Loaded& c, const EnvironmentTrack& env, const GazeParams& p) {
  Motion m = c.m;
  auto track = augment_motion(c.s, env, p, m);
  EXPECT_TRUE(track) << track.error().str();
  Written w{Motion{}, {}, format_amc(m, c.s), ""};
  w.csv = format_eye_csv(*track, m.frame_numbers, env.names, true);
  auto back = parse_amc(w.amc, c.s, "written.amc");
  EXPECT_TRUE(back) << back.error().str();
  w.motion = std::move(*back);
  w.rows = eye_rows(w.csv);
  return w;
}

}  // namespace glance::test
