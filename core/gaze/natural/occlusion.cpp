#include "core/gaze/natural/occlusion.h"

#include <glm/geometric.hpp>

namespace glance {

bool is_occluded(const glm::dvec3& eye, const EnvironmentFrame& objects, int index) {
  const glm::dvec3 d = objects.position[index] - eye;
  const double len2 = glm::dot(d, d);
  if (!(len2 > 0.0)) return false;
  for (int j = 0; j < objects.count; ++j) {
    if (j == index || !objects.present[j]) continue;
    const glm::dvec3 c = objects.position[j] - eye;
    const double r = objects.radius[j];
    const double c2 = glm::dot(c, c);
    if (c2 <= r * r) continue;  // the eye is inside it
    const double t = glm::dot(c, d);
    if (t <= 0.0 || t >= len2) continue;  // its nearest point is behind the eye or the target
    // Squared distance from its centre to the line of sight.
    const double perp2 = c2 - t * t / len2;
    if (perp2 < r * r) return true;
  }
  return false;
}

}  // namespace glance
