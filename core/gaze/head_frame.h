#pragma once
// The head's frame (eq. 3.1): which bone is the head, its forward/up/left axes and where the
// eyes sit, all in the head bone's local frame -- the frame of its world rotation R from
// forward kinematics, so that a local vector v points along R * v in the world.

#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/gaze/gaze_params.h"
#include "core/kinematics/skeleton.h"
#include "core/util/error.h"
#include "core/util/portable_math.h"

namespace glance {

struct HeadFrame {
  int bone = -1;                      // the head bone
  std::vector<int> chain;             // root first, down to the head (Skeleton::chain_to)
  glm::dvec3 forward{0.0, 0.0, 1.0};  // unit, local; forward = cross(left, up)
  glm::dvec3 up{0.0, 1.0, 0.0};       // unit, local
  glm::dvec3 left{1.0, 0.0, 0.0};     // unit, local
  double length = 0.0;                // head bone length (> 0), the unit of the eye placement
  glm::dvec3 eye_offset[2];           // left, right eye centre from the head bone's start, local
  glm::dvec3 eye_mid_offset{0.0};     // their midpoint ("the head" of eq. 3.2), local
  std::string left_bone, right_bone;  // the l*/r* pair that gave the left axis ("" if overridden)
};

// The head bone: the bone named "head" (any case); else, below the deepest bone whose name
// contains "neck", its only child (or that neck bone itself when it has no child). -1 when
// neither exists or the neck bone has several children.
int find_head_bone(const Skeleton& skeleton);

// Derives the head frame. Axes, in the head's rest-pose local frame (all channels zero):
// up = the head bone's direction; left = end(l-bone) - end(r-bone) of the first l*/r* pair found
// (lclavicle/rclavicle, LeftShoulder/RightShoulder, lhumerus/rhumerus, ..., then any pair
// "l<x>"/"r<x>" or "Left<x>"/"Right<x>"), made perpendicular to up; forward = cross(left, up).
// A derived axis within 30 degrees of a signed coordinate axis is snapped onto it: mocap
// skeletons are built along their axes (CMU: up = +Y, left = +X, forward = +Z), and the
// thesis' head axes are the head's local coordinate axes. params.up_axis / forward_axis, when
// non-zero, replace the derived axes. Eyes: params' fractions of the head length (see
// GazeParams). Fails when no head bone, a zero-length head, or no usable left/right pair.
Expected<HeadFrame> build_head_frame(const Skeleton& skeleton, const GazeParams& params);

// The yaw (about up, toward left positive) and pitch (elevation) of `local`, a direction in
// the head's local frame, in radians: how both gaze models and the inference measure where
// something lies for the head and the eyes.
inline void head_yaw_pitch(const HeadFrame& head, const glm::dvec3& local, double& yaw,
                           double& pitch) {
  const double l = glm::dot(local, head.left), u = glm::dot(local, head.up);
  const double f = glm::dot(local, head.forward);
  pmath::atan2_pair(l, f, u, std::sqrt(l * l + f * f), yaw, pitch);
}

}  // namespace glance
