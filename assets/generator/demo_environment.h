#pragma once
// The objects of the demo environments, and their .environment text.

#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "core/io/environment.h"
#include "core/kinematics/skeleton.h"

namespace glance::demo {

// One line of an .environment file.
struct ObjectKey {
  int frame;  // AMC frame number
  std::string_view name;
  glm::dvec3 position;  // world, ASF units
  double size;          // radius
};

// The stick's length from the end of the right hand to the ball's centre (0.79 m).
inline constexpr double kStickLength = 14.0;

// The stick demo's objects on frames 1 to `frame_count`: the ball, carried by `rhand` of
// `skeleton` at kStickLength beyond the hand's end along the hand (an attach line), and two
// still objects that compete for attention; `comment` becomes its '#' header.
Environment stick_ball_environment(const Skeleton& skeleton, int frame_count,
                                   std::string_view comment);
// A bee circling `head` (world) over `frame_count` frames: mostly in front, once behind.
std::vector<ObjectKey> bee_keys(const glm::dvec3& head, int frame_count);
// Spheres rolling on the ground past a row of characters standing along X at z = 0.
std::vector<ObjectKey> rolling_sphere_keys(int frame_count);
// A car driving along X through an intersection at the origin, slowing as it crosses.
std::vector<ObjectKey> street_keys(int frame_count);

// The file's text: `comment` as '#' lines, then the keys sorted by frame (stable).
std::string environment_text(std::string_view comment, std::vector<ObjectKey> keys);

}  // namespace glance::demo
