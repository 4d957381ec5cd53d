#pragma once
// The joints that share the head's turn: lowerneck, upperneck and head on CMU skeletons. From
// the head bone upward, up to two parents whose names contain "neck" (any case) and that carry
// rotation dofs join it (a BVH-style Neck -> Head gives two joints); a skeleton without them
// turns the head alone. Each joint takes a share of the whole turn Q (yaw about the head's up
// axis, then pitch about its turned left axis): joint j's world rotation becomes
// T_j R_j with T_j = A Q(s_j yaw, s_j pitch) A^T, where A is the head's captured world rotation
// and s_j the cumulative share down to j (1 at the last joint), so the head ends exactly at A Q
// (when its dofs can take it). Over a clip (NeckRoom), a joint below the head takes for A its
// captured rotation R_j times the head's rotation seen from it (R_j^T A) followed over time:
// what it adds, R_j^T T_j R_j, is then the turn conjugated by a rotation that moves smoothly,
// where the capture's frame-to-frame jitter of the neck (and its one-frame glitches) would
// swing it; the head still ends at A Q. Only as far as the head is held back by its limits do
// they go back to A of the frame, since the head then passes on part of what its channels
// take, and the jitter would reach it.
// Each joint's new channels can be kept within the ASF limits (never pushed farther outside
// than the captured value already was), softly: within kSoftLimitMargin of the room a channel
// has to its limit, its change slows down smoothly to nothing, so a joint reaching its limit
// never stops dead; a joint held back leaves the rest of its turn to the joints below it,
// whose world rotations are set, not added. Over a clip the room follows the captured values
// with a time constant (NeckRoom), so their frame-to-frame jitter does not reach the turn.
// Above the neck, up to two parents whose names contain "thorax", "chest", "spine" or "back"
// (any case) and that carry rotation dofs form the torso (upperback, thorax on CMU): it takes
// a turn of its own (torso_share of the head turn beyond torso_threshold, see natural_model.h),
// split by weight_upperback and weight_thorax, about each torso joint's own captured axes
// (B_j Q B_j^T with B_j its captured world rotation times the head's basis), so that the
// rotation a torso joint adds, seen from the joint, is Q of its share however the captured
// neck and head move above it; the neck joints then take the rest, so the head still ends at
// A Q of the whole turn.

#include <vector>

#include <glm/mat3x3.hpp>

#include "core/gaze/head_frame.h"
#include "core/gaze/natural/natural_params.h"
#include "core/kinematics/pose.h"
#include "core/kinematics/skeleton.h"

namespace glance {

// Degrees before an ASF limit where a joint's change starts to slow down (it stops half of
// them short of the limit).
inline constexpr double kSoftLimitMargin = 10.0;

struct NeckChain {
  int count = 0;                   // joints, 1 to 3, parents first, the head's turn last
  int bone[3] = {-1, -1, -1};      // their bones
  double share[3] = {0, 0, 0};     // cumulative share of the turn at each joint (last: 1)
  std::vector<int> single[3];      // {bone[j]}: the one-bone chain to re-pose joint j
  std::vector<int> rest_of_chain;  // bones below the last joint down to the head (often empty)
  // Per joint and rotation dof: the limit range in stored AMC units (+-inf when none).
  double lo[3][3] = {}, hi[3][3] = {};
  // The torso joints above the neck, parents first, with the cumulative share of the torso's
  // turn at each (the last: 1) and their limits; none on a skeleton without them.
  int torso_count = 0;
  int torso_bone[2] = {-1, -1};
  double torso_share[2] = {0, 0};
  std::vector<int> torso_single[2];
  double torso_lo[2][3] = {}, torso_hi[2][3] = {};
  // The head's (left, up, forward) are its local x, y, z (CMU's, snapped): a turn in the
  // head's axes is then the same matrix in its frame.
  bool basis_is_identity = false;
};

// Finds the chain for `head` and normalises the weights of `p` over the joints found (a joint
// missing from the skeleton gives its weight to the next joint down; a missing torso joint
// gives its weight to the other). Allocates (call once).
NeckChain find_neck_chain(const Skeleton& skeleton, const HeadFrame& head, const NaturalParams& p,
                          double angle_scale);

// How far the torso joints can turn together (radians, [0] toward positive angles, [1] toward
// negative ones): the largest torso turn whose shares keep, on every torso joint, the rotation
// dof that carries the yaw (about the head's up axis) or the pitch (about its left axis) within
// its ASF limit range from neutral (with `limits`), and never more than kTorsoJointMax per
// joint: beyond its range the joint's Euler solve loses its meaning (toward 90 degrees on the
// middle axis the other two angles swing wildly from frame to frame). 0 without a torso.
inline constexpr double kTorsoJointMax = 80.0;  // degrees
struct TorsoReach {
  double yaw[2] = {0, 0}, pitch[2] = {0, 0};
};
TorsoReach torso_reach(const Skeleton& skeleton, const HeadFrame& head, const NeckChain& chain,
                       bool limits, double angle_scale);

// Turns the chain by the whole turn Q = head_turn(head, yaw, pitch) (thesis_model.h; joint j
// gets head_turn(head, s_j yaw, s_j pitch)) on top of the
// captured pose in `pose` (head chain posed; A = pose.rotation[head.bone] on entry), writes the
// joints' channels, re-poses the joints (and the bones below them) in `pose`, and returns true
// when a limit was applied. Allocation-free.
bool apply_neck_turn(const Skeleton& skeleton, const HeadFrame& head, const NeckChain& chain,
                     double yaw, double pitch, bool limits, double angle_scale, double* channels,
                     Pose& pose);

// The same with a torso: the torso joints turn by (torso_yaw, torso_pitch) in shares (torso
// joint j by torso_share[j] of it), the neck joints by the torso's turn plus their share of
// (yaw - torso_yaw, pitch - torso_pitch), so the head ends at A Q(yaw, pitch). A zero torso
// turn leaves the torso's channels untouched. Allocation-free.
// The room each joint of the chain has to its limits, per rotation dof in stored units, as a
// solver keeps it from frame to frame.
struct JointRoom {
  double down[3] = {0, 0, 0}, up[3] = {0, 0, 0};
};
struct NeckRoom {
  static constexpr double kRoomTime = 0.5;  // s, time constant of the room following
  // s, the time constant of each of the two stages that follow, for a neck joint below the
  // head, the head's captured axes as seen from the joint (see apply_body_turn).
  static constexpr double kAxesTime = 0.04;
  JointRoom joint[5];  // torso joints 0..1, neck joints 2..4
  // For the neck joints but the last: the head's captured left and up axes seen from the
  // joint (A_j^T A B's first two columns; A_j the joint's captured world rotation, A the
  // head's, B the head's basis), followed by two first-order stages in turn (critically
  // damped: a step of the capture moves them without a jump in their rate), unnormalised.
  struct Axes {
    glm::dvec3 left{0.0}, up{0.0};
  };
  Axes axes_stage[2][2];
  // How far the head has been held back by its limits of late (0 free, 1 at a limit: one less
  // the slope of its most eased channel), followed by two stages of kHeldTime the same way: by
  // that share the joints below take the head's captured axes of the frame instead of the
  // followed ones (see apply_body_turn).
  static constexpr double kHeldTime = 0.05;
  double head_held[2] = {0.0, 0.0};
  double held_gain = 1.0;
  bool started = false;
  double gain = 1.0, axes_gain = 1.0;
  // Forgets the room; `dt` is the clip's frame time.
  void reset(double dt);
};
// `room`, when given, keeps the room between frames (else it is measured on this frame).
bool apply_body_turn(const Skeleton& skeleton, const HeadFrame& head, const NeckChain& chain,
                     double torso_yaw, double torso_pitch, double yaw, double pitch, bool limits,
                     double angle_scale, double* channels, Pose& pose, NeckRoom* room = nullptr);

}  // namespace glance
