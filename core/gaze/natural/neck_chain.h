#pragma once
// The joints that share the head's turn: lowerneck, upperneck and head on CMU skeletons. From
// the head bone upward, up to two parents whose names contain "neck" (any case) and that carry
// rotation dofs join it (a BVH-style Neck -> Head gives two joints); a skeleton without them
// turns the head alone. Each joint takes a share of the whole turn Q (yaw about the head's up
// axis, then pitch about its turned left axis): joint j's world rotation becomes
// T_j R_j with T_j = A Q(s_j yaw, s_j pitch) A^T, where A is the head's captured world rotation
// and s_j the cumulative share down to j (1 at the last joint), so the head ends exactly at A Q
// (when its dofs can take it).
// Each joint's new channels can be kept within the ASF limits (never pushed farther outside
// than the captured value already was).

#include <vector>

#include <glm/mat3x3.hpp>

#include "core/gaze/head_frame.h"
#include "core/gaze/natural/natural_params.h"
#include "core/kinematics/pose.h"
#include "core/kinematics/skeleton.h"

namespace glance {

struct NeckChain {
  int count = 0;                   // joints, 1 to 3, parents first, the head's turn last
  int bone[3] = {-1, -1, -1};      // their bones
  double share[3] = {0, 0, 0};     // cumulative share of the turn at each joint (last: 1)
  std::vector<int> single[3];      // {bone[j]}: the one-bone chain to re-pose joint j
  std::vector<int> rest_of_chain;  // bones below the last joint down to the head (often empty)
  // Per joint and rotation dof: the limit range in stored AMC units (+-inf when none).
  double lo[3][3] = {}, hi[3][3] = {};
};

// Finds the chain for `head` and normalises the weights of `p` over the joints found (a joint
// missing from the skeleton gives its weight to the next joint down). Allocates (call once).
NeckChain find_neck_chain(const Skeleton& skeleton, const HeadFrame& head, const NaturalParams& p,
                          double angle_scale);

// Turns the chain by the whole turn Q = head_turn(head, yaw, pitch) (thesis_model.h; joint j
// gets head_turn(head, s_j yaw, s_j pitch)) on top of the
// captured pose in `pose` (head chain posed; A = pose.rotation[head.bone] on entry), writes the
// joints' channels, re-poses the joints (and the bones below them) in `pose`, and returns true
// when a limit was applied. Allocation-free.
bool apply_neck_turn(const Skeleton& skeleton, const HeadFrame& head, const NeckChain& chain,
                     double yaw, double pitch, bool limits, double angle_scale, double* channels,
                     Pose& pose);

}  // namespace glance
