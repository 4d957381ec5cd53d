#pragma once
// A small BVH reader and forward kinematics for the tests: parses a whole file back (hierarchy,
// channels, motion) and gives every joint's and End Site's world position per frame, composing
// OFFSETs and channels as BVH readers do (position channels replace the OFFSET; rotations
// compose in the order the channel list states, R = R_1 * R_2 * R_3).

#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace glance::test {

struct BvhJoint {
  std::string name;
  int parent = -1;
  glm::dvec3 offset{0.0};
  std::vector<std::string> channels;
  int first_channel = 0;  // index of its first value in a frame
  bool has_end = false;
  glm::dvec3 end_offset{0.0};
};

struct Bvh {
  std::vector<BvhJoint> joints;  // file order, parents first
  int channel_count = 0;
  int frames = 0;
  double frame_time = 0.0;
  std::vector<double> values;  // frames x channel_count

  int find(const std::string& name) const;
};

// Parses `text`; fails the calling test (and returns what it read) on a malformed file.
Bvh parse_bvh(const std::string& text);

// World positions and rotations of frame `f`: joint j at position[j]; its End Site (if any)
// at end[j].
struct BvhPose {
  std::vector<glm::dvec3> position, end;
  std::vector<glm::dmat3> rotation;
};
void bvh_pose(const Bvh& bvh, int f, BvhPose& pose);

}  // namespace glance::test
