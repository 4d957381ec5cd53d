#pragma once
// The objects of the demo environments, and their .environment text.

#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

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

// Ball keys for every frame (numbers from 1) from the right hand's end and unit direction
// per frame, plus two static objects that compete for attention.
std::vector<ObjectKey> stick_ball_keys(const std::vector<glm::dvec3>& hand_end,
                                       const std::vector<glm::dvec3>& hand_direction);
// A bee circling `head` (world) over `frame_count` frames: mostly in front, once behind.
std::vector<ObjectKey> bee_keys(const glm::dvec3& head, int frame_count);
// Spheres rolling on the ground past a row of characters standing along X at z = 0.
std::vector<ObjectKey> rolling_sphere_keys(int frame_count);
// A car driving along X through an intersection at the origin, slowing as it crosses.
std::vector<ObjectKey> street_keys(int frame_count);

// The file's text: `comment` as '#' lines, then the keys sorted by frame (stable).
std::string environment_text(std::string_view comment, std::vector<ObjectKey> keys);

}  // namespace glance::demo
