#include "core/kinematics/pose.h"

#include "core/kinematics/fast_sincos.h"

namespace glance {

void Pose::resize(int bone_count) {
  rotation.assign(bone_count, glm::dmat3(1.0));
  start.assign(bone_count, glm::dvec3(0.0));
  end.assign(bone_count, glm::dvec3(0.0));
}

namespace {

// x = x * R_axis(angle), touching only the two columns the rotation mixes.
inline void right_rotate(glm::dmat3& x, int axis, double angle) {
  double s, c;
  fast_sincos(angle, s, c);
  int a = axis == 0 ? 1 : axis == 1 ? 2 : 0;
  int b = axis == 0 ? 2 : axis == 1 ? 0 : 1;
  glm::dvec3 xa = x[a], xb = x[b];
  x[a] = c * xa + s * xb;
  x[b] = c * xb - s * xa;
}

// M applied on the right of `x`: M = R_last ... R_first, so the last dof multiplies first.
inline void apply_motion(glm::dmat3& x, const BoneChannels& ch, const double* channels, double scale) {
  for (int r = ch.rot_count - 1; r >= 0; --r) right_rotate(x, ch.rot_axis[r], channels[ch.rot_channel[r]] * scale);
}

inline void bone_pose(const Skeleton& sk, int b, const double* channels, double scale, Pose& pose) {
  const BoneChannels& ch = sk.channels(b);
  const int p = sk.parent(b);
  if (p == kNoParent) {
    glm::dmat3 x = sk.axis(b);
    apply_motion(x, ch, channels, scale);
    pose.rotation[b] = x * sk.axis_inverse(b);
    glm::dvec3 t = sk.root_position();
    for (int a = 0; a < 3; ++a)
      if (ch.trans_channel[a] >= 0) t[a] = channels[ch.trans_channel[a]];
    pose.start[b] = t;
    pose.end[b] = t;
    return;
  }
  const glm::dmat3& rp = pose.rotation[p];
  glm::dvec3 start = pose.end[p];
  if (ch.rot_count == 0) {
    pose.rotation[b] = rp;
  } else {
    glm::dmat3 x = rp * sk.axis(b);  // R_parent * C
    apply_motion(x, ch, channels, scale);
    pose.rotation[b] = x * sk.axis_inverse(b);
  }
  const glm::dmat3& r = pose.rotation[b];
  double len_scale = 1.0;
  if (ch.length_channel >= 0 && sk.length(b) > 0)
    len_scale = (sk.length(b) + channels[ch.length_channel]) / sk.length(b);
  if (ch.trans_channel[0] >= 0 || ch.trans_channel[1] >= 0 || ch.trans_channel[2] >= 0) {
    // Translation dofs move the bone's start, along its parent's axis frame.
    glm::dvec3 t(0.0);
    for (int a = 0; a < 3; ++a)
      if (ch.trans_channel[a] >= 0) t[a] = channels[ch.trans_channel[a]];
    start += rp * (sk.axis(b) * t);
  }
  pose.start[b] = start;
  pose.end[b] = start + r * (sk.direction(b) * (sk.length(b) * len_scale));
}

}  // namespace

void compute_pose(const Skeleton& skeleton, const double* channels, double angle_scale, Pose& pose) {
  const int n = skeleton.bone_count();
  for (int b = 0; b < n; ++b) bone_pose(skeleton, b, channels, angle_scale, pose);
}

void compute_chain_pose(const Skeleton& skeleton, const std::vector<int>& chain, const double* channels,
                        double angle_scale, Pose& pose) {
  for (int b : chain) bone_pose(skeleton, b, channels, angle_scale, pose);
}

glm::dmat3 bone_motion_rotation(const Skeleton& skeleton, int bone, const double* channels, double angle_scale) {
  glm::dmat3 m(1.0);
  apply_motion(m, skeleton.channels(bone), channels, angle_scale);
  return m;
}

}  // namespace glance
