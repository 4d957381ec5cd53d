#pragma once
// Forward kinematics: the world pose of every bone for one frame. Conventions of
// ../shared/reference/README.md: R = R_parent * C * M * C^-1, end = start + length * R * dir.

#include <cstddef>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/kinematics/skeleton.h"

namespace glance {

// Caller-owned result buffers; sized once with resize(), then reused every frame.
struct Pose {
  std::vector<glm::dmat3> rotation;  // world rotation R of each bone
  std::vector<glm::dmat3> frame;     // world axis frame W = R * C of each bone
  std::vector<glm::dvec3> start;     // world start of each bone (root: its position)
  std::vector<glm::dvec3> end;       // world end (root: its position)
  // Scratch: sin and cos of every channel of the frame, sized on first use.
  std::vector<double> sines, cosines;

  void resize(int bone_count);
};

// One bone's part of a Pose, for passing a chain's pose around on its own.
struct BonePose {
  glm::dmat3 rotation, frame;
  glm::dvec3 start, end;
};

// Copies bone chain[k]'s pose from bones[k] into `pose` (sized for the skeleton).
inline void set_chain_pose(const std::vector<int>& chain, const BonePose* bones, Pose& pose) {
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const int b = chain[k];
    pose.rotation[b] = bones[k].rotation;
    pose.frame[b] = bones[k].frame;
    pose.start[b] = bones[k].start;
    pose.end[b] = bones[k].end;
  }
}

// Computes the pose of every bone from one frame of channel values. `angle_scale` turns a
// stored angle into radians (Motion::angle_scale()). `pose` must be sized for the skeleton;
// nothing is allocated.
void compute_pose(const Skeleton& skeleton, const double* channels, double angle_scale, Pose& pose);

// Same, for the bones of `chain` only (a root-first list from Skeleton::chain_to); other
// entries of `pose` are left as they are.
void compute_chain_pose(const Skeleton& skeleton, const std::vector<int>& chain,
                        const double* channels, double angle_scale, Pose& pose);

// M: the bone's own rotation from its AMC values, applied in dof order.
glm::dmat3 bone_motion_rotation(const Skeleton& skeleton, int bone, const double* channels,
                                double angle_scale);

}  // namespace glance
