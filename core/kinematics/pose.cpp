#include "core/kinematics/pose.h"

#include "core/kinematics/fast_sincos.h"

namespace glance {

void Pose::resize(int bone_count) {
  rotation.assign(bone_count, glm::dmat3(1.0));
  frame.assign(bone_count, glm::dmat3(1.0));
  start.assign(bone_count, glm::dvec3(0.0));
  end.assign(bone_count, glm::dvec3(0.0));
}

namespace {

// x = x * R_axis, for a rotation with sine s and cosine c, touching only the two columns
// the rotation mixes.
inline void right_rotate(glm::dmat3& x, int axis, double s, double c) {
  int a = axis == 0 ? 1 : axis == 1 ? 2 : 0;
  int b = axis == 0 ? 2 : axis == 1 ? 0 : 1;
  glm::dvec3 xa = x[a], xb = x[b];
  x[a] = c * xa + s * xb;
  x[b] = c * xb - s * xa;
}

// M applied on the right of `x`: M = R_last ... R_first, so the last dof multiplies first.
// Sines and cosines either precomputed for the whole frame or computed on the spot.
// Sines and cosines precomputed for the whole frame (compute_pose).
struct TableTrig {
  static constexpr bool kPaired = false;
  const double* sines;
  const double* cosines;
  void at(int channel, double& s, double& c) const {
    s = sines[channel];
    c = cosines[channel];
  }
};

// Sines and cosines computed on the spot (a chain of a few bones).
struct DirectTrig {
  static constexpr bool kPaired = true;
  const double* channels;
  double scale;
  void at(int channel, double& s, double& c) const { fast_sincos(channels[channel] * scale, s, c); }
  // Two channels in one paired pass, with the bits of two at() calls.
  void at2(int a, int b, double& sa, double& ca, double& sb, double& cb) const {
    fast_sincos2(channels[a] * scale, channels[b] * scale, sa, ca, sb, cb);
  }
};

template <class Trig>
[[gnu::always_inline]] inline void apply_motion(glm::dmat3& x, const BoneChannels& ch,
                                                const Trig& trig) {
  if constexpr (Trig::kPaired) {
    if (ch.rot_count == 3) {
      double s[3], c[3];
      trig.at2(ch.rot_channel[2], ch.rot_channel[1], s[2], c[2], s[1], c[1]);
      trig.at(ch.rot_channel[0], s[0], c[0]);
      for (int r = 2; r >= 0; --r) right_rotate(x, ch.rot_axis[r], s[r], c[r]);
      return;
    }
  }
  for (int r = ch.rot_count - 1; r >= 0; --r) {
    double s, c;
    trig.at(ch.rot_channel[r], s, c);
    right_rotate(x, ch.rot_axis[r], s, c);
  }
}

template <class Trig>
[[gnu::always_inline]] inline void root_pose(const Skeleton& sk, int b, const double* channels,
                                             const Trig& trig, Pose& pose) {
  const BoneChannels& ch = sk.channels(b);
  {
    glm::dmat3 x = sk.axis(b);
    apply_motion(x, ch, trig);
    pose.frame[b] = x;
    pose.rotation[b] = sk.axis_is_identity(b) ? x : x * sk.axis_inverse(b);
    glm::dvec3 t = sk.root_position();
    for (int a = 0; a < 3; ++a)
      if (ch.trans_channel[a] >= 0) t[a] = channels[ch.trans_channel[a]];
    pose.start[b] = t;
    pose.end[b] = t;
  }
}

template <class Trig>
[[gnu::always_inline]] inline void child_pose(const Skeleton& sk, int b, const double* channels,
                                              const Trig& trig, Pose& pose) {
  const BoneChannels& ch = sk.channels(b);
  const int p = sk.parent(b);
  // W = R * C is what propagates: W_child = W_parent * (C_parent^-1 * C_child) * M, and the
  // parenthesis is precomputed (often the identity: bones of a limb share their axes).
  const glm::dmat3& wp = pose.frame[p];
  glm::dmat3 x = sk.parent_to_axis_is_identity(b) ? wp : wp * sk.parent_to_axis(b);
  if (ch.rot_count == 0) {
    pose.frame[b] = x;
    pose.rotation[b] = pose.rotation[p];
  } else {
    apply_motion(x, ch, trig);
    pose.frame[b] = x;
    pose.rotation[b] = sk.axis_is_identity(b) ? x : x * sk.axis_inverse(b);
  }
  glm::dvec3 start = pose.end[p];
  const glm::dmat3& r = pose.rotation[b];
  if (!ch.moves) {
    pose.start[b] = start;
    pose.end[b] = start + r * sk.bone_vector(b);
    return;
  }
  double length = sk.length(b);
  if (ch.length_channel >= 0) length += channels[ch.length_channel];
  if (ch.trans_channel[0] >= 0 || ch.trans_channel[1] >= 0 || ch.trans_channel[2] >= 0) {
    // Translation dofs move the bone's start, along its parent's axis frame.
    glm::dvec3 t(0.0);
    for (int a = 0; a < 3; ++a)
      if (ch.trans_channel[a] >= 0) t[a] = channels[ch.trans_channel[a]];
    start += pose.rotation[p] * (sk.axis(b) * t);
  }
  pose.start[b] = start;
  pose.end[b] = start + r * (sk.direction(b) * length);
}

template <class Trig>
[[gnu::always_inline]] inline void bone_pose(const Skeleton& sk, int b, const double* channels,
                                             const Trig& trig, Pose& pose) {
  if (sk.parent(b) == kNoParent)
    root_pose(sk, b, channels, trig, pose);
  else
    child_pose(sk, b, channels, trig, pose);
}

}  // namespace

void compute_pose(const Skeleton& skeleton, const double* channels, double angle_scale,
                  Pose& pose) {
  const int n = skeleton.bone_count();
  const int cc = skeleton.channel_count();
  if (static_cast<int>(pose.sines.size()) < cc) {
    pose.sines.resize(cc);
    pose.cosines.resize(cc);
  }
  // All sines and cosines in one vectorisable pass (translations too: cheaper than a gather).
  fast_sincos_batch(channels, angle_scale, cc, pose.sines.data(), pose.cosines.data());
  const TableTrig trig{pose.sines.data(), pose.cosines.data()};
  // Bone 0 is the root (parents first); every other bone has a parent.
  if (n > 0) root_pose(skeleton, 0, channels, trig, pose);
  for (int b = 1; b < n; ++b) child_pose(skeleton, b, channels, trig, pose);
}

void compute_chain_pose(const Skeleton& skeleton, const std::vector<int>& chain,
                        const double* channels, double angle_scale, Pose& pose) {
  // Sines and cosines on the spot: measured faster here than one vectorised pass first
  // (BM_HeadChainPose 304 against 390 ns), as each overlaps the pose maths of the bone before.
  const DirectTrig trig{channels, angle_scale};
  for (int b : chain) bone_pose(skeleton, b, channels, trig, pose);
}

glm::dmat3 bone_motion_rotation(const Skeleton& skeleton, int bone, const double* channels,
                                double angle_scale) {
  glm::dmat3 m(1.0);
  apply_motion(m, skeleton.channels(bone), DirectTrig{channels, angle_scale});
  return m;
}

}  // namespace glance
