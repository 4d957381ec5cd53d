#pragma once
// Turns a bone's own rotation M back into its AMC rotation channels: the inverse of
// bone_motion_rotation() for the bone's dof order and the clip's angle unit.

#include <glm/mat3x3.hpp>

#include "core/kinematics/skeleton.h"

namespace glance {

// Rotation by `angle` radians about coordinate axis 0/1/2 (right-handed).
glm::dmat3 rotation_about_axis(int axis, double angle);

// Writes M = R_last(...) ... R_first(...) (the bone's rotation dofs, first applied first) into
// `channels` (one frame). With three rotation dofs about distinct axes the Euler angles are
// solved exactly; of the two solutions the one nearer the values already in `channels` is kept,
// each angle unwrapped to within 180 degrees of its old value. With fewer dofs, repeated axes or
// at gimbal lock (middle angle +-90 degrees) it is a best effort: a damped Gauss-Newton fit of
// the available angles to M in the Frobenius norm, started from the old values. `angle_scale`
// is radians per stored unit. Bones without rotation dofs are left unchanged. Returns false
// when the fit left a residual above 1e-9 (M not representable by the dofs).
bool write_bone_rotation(const Skeleton& skeleton, int bone, const glm::dmat3& m,
                         double angle_scale, double* channels);

// Whether a bone's rotation dofs are three about distinct axes, whose Euler angles
// write_bone_rotation() solves exactly. Inline: the neck chain asks it for every joint it turns,
// every frame.
inline bool has_distinct_euler_axes(const BoneChannels& bc) {
  return bc.rot_count == 3 && bc.rot_axis[0] != bc.rot_axis[1] &&
         bc.rot_axis[1] != bc.rot_axis[2] && bc.rot_axis[0] != bc.rot_axis[2];
}

// The five entries (row, column) of M = R_k(c) R_j(b) R_i(a), for distinct axes i, j, k in the
// order the dofs apply, that its Euler angles depend on.
struct EulerEntries {
  double ki, kj, kk, ji, ii;
};

// The exact solve of write_bone_rotation() from those entries alone (a caller that builds M
// only for them saves four of its nine dot products): the angles (radians) of the solution
// nearer `old`, each unwrapped to within 180 degrees of its old value, into `x`. False, `x`
// untouched, at gimbal lock (the middle angle +-90 degrees).
bool nearest_euler_angles(int i, int j, const EulerEntries& m, const double old[3], double x[3]);

}  // namespace glance
