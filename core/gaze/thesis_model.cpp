#include "core/gaze/thesis_model.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/gaze/dof_rotation.h"
#include "core/kinematics/fast_sincos.h"
#include "core/util/portable_math.h"

namespace glance {

namespace {

double wrap_pi(double a) {
  if (a > M_PI) return a - 2.0 * M_PI;
  if (a <= -M_PI) return a + 2.0 * M_PI;
  return a;
}

}  // namespace

void thesis_head_angles(const HeadFrame& h, const glm::dvec3& t, double& theta_h, double& theta_v) {
  const glm::dvec3& e = h.eye_mid_offset;
  const double tl = glm::dot(t, h.left), tu = glm::dot(t, h.up), tf = glm::dot(t, h.forward);
  const double el = glm::dot(e, h.left), eu = glm::dot(e, h.up), ef = glm::dot(e, h.forward);
  // After the turn Q the eye midpoint is Q e and the target must lie on its forward ray:
  // Q^T t = (el, eu, ef + s) in (left, up, forward) with s > 0. |Q^T t| = |t| gives the
  // forward component sp; the pitch sets the up component, then the yaw the azimuth.
  const double r2 = glm::dot(t, t) - el * el;
  const double sp2 = r2 - eu * eu;
  if (sp2 <= 0.0 || (ef > 0.0 && sp2 <= ef * ef)) {
    head_yaw_pitch(h, t - e, theta_h, theta_v);
    return;
  }
  const double sp = std::sqrt(sp2);
  const double r = std::sqrt(r2);
  double phi;  // the independent angles in paired passes
  pmath::atan2_pair(eu, sp, tl, tf, phi, theta_h);
  const double fp = std::sqrt(std::max(r2 - tu * tu, 0.0));
  const double sv = std::clamp(tu / r, -1.0, 1.0);
  if (el != 0.0) {
    double v, e;
    pmath::atan2_pair(sv, std::sqrt((1.0 - sv) * (1.0 + sv)), el, fp, v, e);  // asin(sv)
    theta_v = v - phi;
    theta_h = wrap_pi(theta_h - e);
  } else {
    theta_v = pmath::asin(sv) - phi;
  }
}

// Rot(up, yaw) * Rot(left, -pitch) in (left, up, forward) coordinates, columns.
glm::dmat3 turn_in_head_axes(double yaw, double pitch) {
  double sy, cy, sp, cp;
  fast_sincos2(yaw, pitch, sy, cy, sp, cp);
  return glm::dmat3(glm::dvec3(cy, 0.0, -sy), glm::dvec3(-sy * sp, cp, -cy * sp),
                    glm::dvec3(sy * cp, sp, cy * cp));
}

glm::dmat3 head_turn(const HeadFrame& h, double yaw, double pitch) {
  const glm::dmat3 basis(h.left, h.up, h.forward);  // columns
  return basis * turn_in_head_axes(yaw, pitch) * glm::transpose(basis);
}

glm::dmat3 head_turn_in(const glm::dmat3& frame, double yaw, double pitch) {
  return frame * turn_in_head_axes(yaw, pitch) * glm::transpose(frame);
}

ThesisSolver::ThesisSolver(const Skeleton& skeleton, const HeadFrame& head,
                           const GazeParams& params, double angle_scale)
    : skeleton_(skeleton),
      head_(head),
      params_(params),
      attention_(make_attention_settings(params, head.length)),
      angle_scale_(angle_scale),
      eye_limit_(params.eye_limit * M_PI / 180.0) {
  exact_dofs_ = has_distinct_euler_axes(skeleton.channels(head.bone));
  pose_.resize(skeleton.bone_count());
}

void ThesisSolver::step_posed(double* channels, const BonePose* captured,
                              const EnvironmentFrame& objects, GazeFrame& out) {
  const int hb = head_.bone;
  if (captured)
    set_chain_pose(head_.chain, captured, pose_);
  else
    compute_chain_pose(skeleton_, head_.chain, channels, angle_scale_, pose_);
  const glm::dmat3 r = pose_.rotation[hb];
  const glm::dvec3 pivot = pose_.start[hb];
  const glm::dvec3 mid = pivot + r * head_.eye_mid_offset;
  const int target = choose_target(attention_, head_, r, mid, objects);

  out.target = target;
  out.head_yaw = 0.0;
  out.head_pitch = 0.0;
  if (target < 0) {
    out.state = GazeState::idle;
    const glm::dvec3 fwd = r * head_.forward;
    out.fix = mid + fwd * (params_.idle_distance * head_.length);
    for (int e = 0; e < 2; ++e) {
      out.eye_yaw[e] = 0.0;
      out.eye_pitch[e] = 0.0;
      out.eye_centre[e] = pivot + r * head_.eye_offset[e];
      out.eye_dir[e] = fwd;
    }
    return;
  }

  out.state = GazeState::fixated;
  const glm::dvec3 goal = objects.position[target];
  out.fix = goal;
  double theta_h = 0.0, theta_v = 0.0;
  thesis_head_angles(head_, glm::transpose(r) * (goal - pivot), theta_h, theta_v);
  const double yaw = params_.k * theta_h, pitch = params_.k * theta_v;
  out.head_yaw = yaw;
  out.head_pitch = pitch;

  glm::dmat3 turned = r;
  if (yaw != 0.0 || pitch != 0.0) {
    turned = r * head_turn(head_, yaw, pitch);
    // R' = R_parent * C * M' * C^-1, so M' = C^-1 * R_parent^T * R' * C (= M * C^-1 * Q * C).
    const glm::dmat3& c = skeleton_.axis(hb);
    const glm::dmat3& cinv = skeleton_.axis_inverse(hb);
    const glm::dmat3& parent = pose_.rotation[skeleton_.parent(hb)];
    write_bone_rotation(skeleton_, hb, cinv * glm::transpose(parent) * turned * c, angle_scale_,
                        channels);
    if (!exact_dofs_) {  // best effort: the head as its dofs could take it
      const glm::dmat3 m2 = bone_motion_rotation(skeleton_, hb, channels, angle_scale_);
      turned = parent * c * m2 * cinv;
    }
  }

  const glm::dmat3 to_local = glm::transpose(turned);
  for (int e = 0; e < 2; ++e) {
    const glm::dvec3 centre = pivot + turned * head_.eye_offset[e];
    out.eye_centre[e] = centre;
    const glm::dvec3 d = to_local * (goal - centre);
    const double len = glm::length(d);
    if (!(len > 0.0)) {
      out.eye_yaw[e] = out.eye_pitch[e] = 0.0;
      out.eye_dir[e] = turned * head_.forward;
      continue;
    }
    double ey, ep;
    head_yaw_pitch(head_, d, ey, ep);
    const double cy = std::clamp(ey, -eye_limit_, eye_limit_);
    const double cp = std::clamp(ep, -eye_limit_, eye_limit_);
    out.eye_yaw[e] = cy;
    out.eye_pitch[e] = cp;
    glm::dvec3 local;
    if (cy == ey && cp == ep) {
      local = d / len;
    } else {
      const double cosp = pmath::cos(cp);
      local = cosp * pmath::sin(cy) * head_.left + pmath::sin(cp) * head_.up +
              cosp * pmath::cos(cy) * head_.forward;
    }
    out.eye_dir[e] = turned * local;
  }
}

}  // namespace glance
