#pragma once
// Where a character of a scene stands: its clip, in its own ASF space, is turned about +Y by the
// heading and then moved by the offset, world = Ry(heading) * local + offset. Ry is the
// right-handed rotation about +Y, so heading 90 degrees turns local +Z (a CMU character's
// forward) onto world +X and local +X (its left) onto world -Z.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace glance {

struct ScenePlacement {
  glm::dvec3 offset{0.0};    // world ASF units
  double heading_deg = 0.0;  // about +Y, degrees, as the scene file writes it
  glm::dmat3 rotation{1.0};  // Ry(heading), kept in step with heading_deg by make_placement()
  // No offset and no turn (a lone clip): points and directions pass through untouched, so a
  // clip gives the same bits alone as in a scene (I * p + 0 would turn -0.0 into +0.0).
  bool identity = true;

  // A point of the character's ASF space in the world.
  glm::dvec3 to_world(const glm::dvec3& local) const {
    return identity ? local : rotation * local + offset;
  }
  // A direction (or velocity) of the character's ASF space in the world.
  glm::dvec3 dir_to_world(const glm::dvec3& local) const {
    return identity ? local : rotation * local;
  }
  // A world point in the character's ASF space (the inverse placement).
  glm::dvec3 to_local(const glm::dvec3& world) const;
  // A world direction (or velocity) in the character's ASF space.
  glm::dvec3 dir_to_local(const glm::dvec3& world) const;
};

// The placement with `offset` and `heading_deg`; headings of whole multiples of 90 degrees get
// exact 0/1/-1 entries, so a quarter turn maps axes onto axes without rounding.
ScenePlacement make_placement(const glm::dvec3& offset, double heading_deg);

}  // namespace glance
