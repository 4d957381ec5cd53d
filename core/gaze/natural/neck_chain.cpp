#include "core/gaze/natural/neck_chain.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/gaze/dof_rotation.h"
#include "core/gaze/thesis_model.h"

namespace glance {

namespace {

bool is_neck(const std::string& name) {
  std::string n(name);
  for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return n.find("neck") != std::string::npos;
}

}  // namespace

NeckChain find_neck_chain(const Skeleton& s, const HeadFrame& head, const NaturalParams& p,
                          double angle_scale) {
  NeckChain c;
  int upper = -1, lower = -1;
  const int p1 = s.parent(head.bone);
  if (p1 > 0 && is_neck(s.name(p1)) && s.channels(p1).rot_count > 0) {
    upper = p1;
    const int p2 = s.parent(p1);
    if (p2 > 0 && is_neck(s.name(p2)) && s.channels(p2).rot_count > 0) lower = p2;
  }
  if (lower < 0 && upper >= 0) std::swap(lower, upper);  // one neck joint: call it the lower
  double w[3] = {p.weight_lowerneck, p.weight_upperneck, p.weight_head};
  int bones[3] = {lower, upper, head.bone};
  if (s.channels(head.bone).rot_count == 0) bones[2] = -1;
  // A missing joint's weight goes to the next joint down (the head last, or back up).
  for (int j = 0; j < 2; ++j)
    if (bones[j] < 0) w[j + 1] += w[j], w[j] = 0.0;
  if (bones[2] < 0)
    for (int j = 1; j >= 0; --j)
      if (bones[j] >= 0) {
        w[j] += w[2];
        w[2] = 0.0;
        break;
      }
  double total = 0.0;
  for (int j = 0; j < 3; ++j)
    if (bones[j] >= 0) total += w[j];
  double acc = 0.0;
  for (int j = 0; j < 3; ++j) {
    if (bones[j] < 0) continue;
    acc += total > 0.0 ? w[j] / total : 0.0;
    c.bone[c.count] = bones[j];
    c.share[c.count] = acc;
    c.single[c.count] = {bones[j]};
    ++c.count;
  }
  if (c.count > 0) c.share[c.count - 1] = 1.0;
  // Bones between the last joint and the head (a head without rotation dofs), to re-pose.
  const int last = c.count > 0 ? c.bone[c.count - 1] : head.bone;
  bool below = false;
  for (int b : head.chain) {
    if (below) c.rest_of_chain.push_back(b);
    if (b == last) below = true;
  }
  const double to_rad = s.asf_angle_unit() == AngleUnit::degrees ? M_PI / 180.0 : 1.0;
  const double inf = std::numeric_limits<double>::infinity();
  for (int j = 0; j < c.count; ++j) {
    const int b = c.bone[j];
    const BoneChannels& bc = s.channels(b);
    const auto& limits = s.limits(b);
    for (int r = 0; r < 3; ++r) {
      c.lo[j][r] = -inf;
      c.hi[j][r] = inf;
      if (r >= bc.rot_count) continue;
      const int dof = bc.rot_channel[r] - bc.first;
      if (dof < 0 || dof >= static_cast<int>(limits.size())) continue;
      c.lo[j][r] = limits[dof].lo * to_rad / angle_scale;
      c.hi[j][r] = limits[dof].hi * to_rad / angle_scale;
    }
  }
  return c;
}

bool apply_neck_turn(const Skeleton& s, const HeadFrame& head, const NeckChain& c, double yaw,
                     double pitch, bool limits, double angle_scale, double* channels, Pose& pose) {
  const glm::dmat3 a = pose.rotation[head.bone];
  const glm::dmat3 at = glm::transpose(a);
  bool clamped = false;
  for (int j = 0; j < c.count; ++j) {
    const int b = c.bone[j];
    const double sh = c.share[j];
    const glm::dmat3 t = a * head_turn(head, sh * yaw, sh * pitch) * at;  // joint j, world
    const glm::dmat3 target = t * pose.rotation[b];
    // R' = R_parent' C M' C^-1, so M' = C^-1 R_parent'^T R' C (the parent already re-posed).
    const glm::dmat3& parent = pose.rotation[s.parent(b)];
    const BoneChannels& bc = s.channels(b);
    double old[3] = {0, 0, 0};
    for (int r = 0; r < bc.rot_count; ++r) old[r] = channels[bc.rot_channel[r]];
    write_bone_rotation(s, b, s.axis_inverse(b) * glm::transpose(parent) * target * s.axis(b),
                        angle_scale, channels);
    if (limits) {
      for (int r = 0; r < bc.rot_count; ++r) {
        double& v = channels[bc.rot_channel[r]];
        const double lo = std::min(c.lo[j][r], old[r]), hi = std::max(c.hi[j][r], old[r]);
        if (v < lo || v > hi) {
          v = std::clamp(v, lo, hi);
          clamped = true;
        }
      }
    }
    compute_chain_pose(s, c.single[j], channels, angle_scale, pose);
  }
  if (!c.rest_of_chain.empty()) compute_chain_pose(s, c.rest_of_chain, channels, angle_scale, pose);
  return clamped;
}

}  // namespace glance
