#pragma once
// The thesis' gaze model (chapters 2-3), frame by frame and without state:
// 1. head frame by forward kinematics of the root-to-head chain (eq. 3.1);
// 2. attention: the heaviest object in view (eq. 2.1), none -> idle;
// 3. head (eq. 3.2): thetaH (yaw about the head's up axis) and thetaV (pitch about the turned
//    left axis) are the angles that turn the forward axis, through the turned eye midpoint, onto
//    the target -- the direction from the eye midpoint to the target in the head's local frame,
//    corrected for the eye midpoint moving as the head turns about its joint (without that
//    correction k = 1 would miss the target by a parallax of a few degrees on near objects).
//    The head turns by k*thetaH then k*thetaV on top of the captured rotation, without roll:
//    R' = R * Rot(up, k*thetaH) * Rot(left, -k*thetaV), written into the head's own dofs
//    (M' = M * C^-1 * Q * C, see dof_rotation.h). Rot(a, x) is the right-handed rotation by x
//    about a; about left a positive angle pitches forward down, hence the minus. When no such
//    turn exists (the target nearer the joint than the eyes, or behind the turned eyes), the
//    plain direction from the eye midpoint is split instead, as the thesis writes it.
// 4. eyes, from the turned head: each eye's yaw and pitch to the target relative to the head,
//    clamped to +-eye_limit.
// Idle: head untouched, both eyes straight ahead (yaw = pitch = 0), the fixation point
// idle_distance head lengths ahead of the eye midpoint along the head's forward axis.
// Dof limits of the head are not applied (the thesis does not mention them).

#include <vector>

#include <glm/mat3x3.hpp>

#include "core/gaze/attention.h"
#include "core/gaze/gaze_params.h"
#include "core/gaze/gaze_solver.h"
#include "core/gaze/head_frame.h"
#include "core/kinematics/pose.h"
#include "core/kinematics/skeleton.h"

namespace glance {

// The head's turn toward `target_local` (target minus the head bone's start, in the head's local
// frame), for the eye midpoint head.eye_mid_offset: thetaH, thetaV in radians, as described above.
void thesis_head_angles(const HeadFrame& head, const glm::dvec3& target_local, double& theta_h,
                        double& theta_v);

// Q = Rot(up, yaw) * Rot(left, -pitch) in the head's local frame: yaw toward the left, then
// pitch upward about the turned left axis.
glm::dmat3 head_turn(const HeadFrame& head, double yaw, double pitch);
// The same in the head's own axes, (left, up, forward) as (x, y, z).
glm::dmat3 turn_in_head_axes(double yaw, double pitch);

// The same turn seen through `frame` = F * basis (F any rotation, basis the head's (left, up,
// forward) columns): F * head_turn(head, yaw, pitch) * F^T, in two matrix products instead of
// four (frame is computed once when many turns share F).
glm::dmat3 head_turn_in(const glm::dmat3& frame, double yaw, double pitch);

class ThesisSolver final : public GazeSolver {
 public:
  // Keeps a reference to `skeleton` (it must outlive the solver), copies `head`, and sizes its
  // buffers (the only allocations); `angle_scale` is the clip's radians per stored angle
  // (Motion::angle_scale()). `params` must have passed validate_params().
  ThesisSolver(const Skeleton& skeleton, const HeadFrame& head, const GazeParams& params,
               double angle_scale);

  void reset() override {}
  using GazeSolver::step;
  void step_posed(double* channels, const BonePose* captured, const EnvironmentFrame& objects,
                  GazeFrame& out) override;

  // The pose of the head chain computed by the last step() (before the head was turned).
  const Pose& pose() const { return pose_; }

 private:
  const Skeleton& skeleton_;
  HeadFrame head_;
  GazeParams params_;
  AttentionSettings attention_;
  double angle_scale_;
  double eye_limit_;  // radians
  bool exact_dofs_;   // three rotation dofs about distinct axes: R' = R * Q exactly
  Pose pose_;
};

}  // namespace glance
