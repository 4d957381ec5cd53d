#include "core/output/eye_bones.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/gaze/dof_rotation.h"
#include "core/util/portable_math.h"

namespace glance {

namespace {

// The minimal rotation taking unit `from` onto unit `to` (about their common normal).
glm::dmat3 minimal_rotation(const glm::dvec3& from, const glm::dvec3& to, const glm::dvec3& up) {
  glm::dvec3 axis = glm::cross(from, to);
  const double s = glm::length(axis), c = glm::dot(from, to);
  if (s < 1e-15) {
    if (c > 0.0) return glm::dmat3(1.0);
    axis = up;  // straight back: half a turn about the head's up axis
  } else {
    axis /= s;
  }
  const double angle = pmath::atan2(s, c);
  const double sn = pmath::sin(angle), cs = pmath::cos(angle), t = 1.0 - cs;
  const double x = axis.x, y = axis.y, z = axis.z;
  // Rodrigues' formula; glm is column-major (m[col][row]).
  glm::dmat3 m;
  m[0] = {t * x * x + cs, t * x * y + sn * z, t * x * z - sn * y};
  m[1] = {t * x * y - sn * z, t * y * y + cs, t * y * z + sn * x};
  m[2] = {t * x * z + sn * y, t * y * z - sn * x, t * z * z + cs};
  return m;
}

// The limits (degrees) of eye `e`'s rotation about `axis` (unit, the head's local frame) for
// an eye range of yaw [-yaw_lo, yaw_hi] (toward the left positive) and pitch [-down, up]:
// about the head's up axis a turn is a yaw, about its left axis a pitch downward; about the
// forward axis (roll, which the eyes never take) the widest of the four.
DofLimit eye_dof_limit(const HeadFrame& h, const glm::dvec3& axis, double yaw_lo, double yaw_hi,
                       double up, double down) {
  const double cu = glm::dot(axis, h.up), cl = glm::dot(axis, h.left),
               cf = glm::dot(axis, h.forward);
  const double au = std::abs(cu), al = std::abs(cl), af = std::abs(cf);
  if (au >= al && au >= af) return cu > 0.0 ? DofLimit{-yaw_lo, yaw_hi} : DofLimit{-yaw_hi, yaw_lo};
  if (al >= af) return cl > 0.0 ? DofLimit{-up, down} : DofLimit{-down, up};
  const double widest = std::max({yaw_lo, yaw_hi, up, down});
  return DofLimit{-widest, widest};
}

}  // namespace

Expected<EyeBones> make_eye_bones(const Skeleton& skeleton, const GazeParams& params,
                                  double metres_per_unit) {
  auto head = build_head_frame(skeleton, params);
  if (!head) return head.error();
  EyeBones out;
  out.head = *head;
  out.desc = skeleton.desc();
  SkeletonDesc& d = out.desc;
  const std::string& file = d.file;
  for (int e = 0; e < 2; ++e)
    for (std::string_view name : {kEyeBoneNames[e], kEyeSocketNames[e]})
      if (skeleton.find(name) >= 0)
        return Error{file, 0,
                     "the skeleton has a bone called '" + std::string(name) +
                         "' already (the eye bones' name)"};

  // The eye bones take the head's axis frame, so their dofs turn about the head's axes.
  const int hb = out.head.bone;
  const std::string& head_name = skeleton.name(hb);
  glm::dvec3 axis(0.0);
  EulerOrder axis_order;
  int next_id = 0;
  for (const BoneDesc& b : d.bones) {
    next_id = std::max(next_id, b.id + 1);
    if (b.name == head_name) axis = b.axis, axis_order = b.axis_order;
  }
  // The eye range: the thesis' +-eye_limit box, or the natural model's range per direction
  // (each eye's inward side is toward the nose: negative yaw for the left eye).
  const bool natural = params.model == GazeModel::natural;
  const NaturalParams& np = params.natural;
  const double unit = d.units.angle == AngleUnit::degrees ? 1.0 : std::numbers::pi / 180;
  for (int e = 0; e < 2; ++e) {
    const double yaw_lo = natural ? (e == 0 ? np.omr_in : np.omr_out) : params.eye_limit;
    const double yaw_hi = natural ? (e == 0 ? np.omr_out : np.omr_in) : params.eye_limit;
    const double up = natural ? np.omr_up : params.eye_limit;
    const double down = natural ? np.omr_down : params.eye_limit;
    for (int r = 0; r < 3; ++r) {
      const DofLimit l = eye_dof_limit(out.head, skeleton.axis(hb)[r], yaw_lo, yaw_hi, up, down);
      out.limit_lo_deg[e][r] = l.lo;
      out.limit_hi_deg[e][r] = l.hi;
    }
  }

  // In the rest pose every bone's rotation is the identity, so the head's local frame is the
  // ASF's world frame: the socket runs from the head's end to the eye's centre.
  const glm::dvec3 head_end = skeleton.bone_vector(hb);
  for (int e = 0; e < 2; ++e) {
    BoneDesc socket;
    socket.id = next_id++;
    socket.name = std::string(kEyeSocketNames[e]);
    const glm::dvec3 v = out.head.eye_offset[e] - head_end;
    socket.length = glm::length(v);
    socket.direction = socket.length > 0.0 ? v / socket.length : out.head.forward;
    socket.axis = axis;
    socket.axis_order = axis_order;
    BoneDesc eye;
    eye.id = next_id++;
    eye.name = std::string(kEyeBoneNames[e]);
    eye.direction = out.head.forward;
    eye.length = 0.024 / metres_per_unit;
    eye.axis = axis;
    eye.axis_order = axis_order;
    eye.dofs = {Dof::rx, Dof::ry, Dof::rz};
    for (int r = 0; r < 3; ++r)
      eye.limits.push_back(DofLimit{out.limit_lo_deg[e][r] * unit, out.limit_hi_deg[e][r] * unit});
    d.bones.push_back(std::move(socket));
    d.bones.push_back(std::move(eye));
  }
  for (int e = 0; e < 2; ++e) d.hierarchy.push_back({head_name, std::string(kEyeSocketNames[e])});
  for (int e = 0; e < 2; ++e)
    d.hierarchy.push_back({std::string(kEyeSocketNames[e]), std::string(kEyeBoneNames[e])});

  auto built = build_skeleton(d);
  if (!built) return built.error();
  out.skeleton = std::move(*built);
  for (int e = 0; e < 2; ++e) out.eye[e] = out.skeleton.find(kEyeBoneNames[e]);
  return out;
}

EyeAngles::EyeAngles(const EyeBones& bones, const Skeleton& skeleton, double angle_scale)
    : bones_(bones), skeleton_(skeleton), angle_scale_(angle_scale) {
  pose_.resize(skeleton.bone_count());
  scratch_.assign(static_cast<std::size_t>(bones.skeleton.channel_count()), 0.0);
}

void EyeAngles::solve(const double* channels, const glm::dvec3 (&gaze)[2], double (&values)[2][3]) {
  const HeadFrame& h = bones_.head;
  compute_chain_pose(skeleton_, h.chain, channels, angle_scale_, pose_);
  const glm::dmat3 to_head = glm::transpose(pose_.rotation[h.bone]);
  for (int e = 0; e < 2; ++e) {
    const int b = bones_.eye[e];
    glm::dvec3 g = to_head * gaze[e];
    const double n = glm::length(g);
    g = n > 0.0 ? g / n : h.forward;
    // R_eye = R_head * Q, Q the eye's turn in the head's frame; its own M = C^-1 * Q * C.
    const glm::dmat3 q = minimal_rotation(h.forward, g, h.up);
    const glm::dmat3 m = bones_.skeleton.axis_inverse(b) * q * bones_.skeleton.axis(b);
    write_bone_rotation(bones_.skeleton, b, m, angle_scale_, scratch_.data());
    const BoneChannels& ch = bones_.skeleton.channels(b);
    for (int d = 0; d < 3; ++d) values[e][d] = scratch_[static_cast<std::size_t>(ch.first + d)];
  }
}

}  // namespace glance
