#pragma once
// Ray casts for picking in the viewer: what the mouse points at (joints as spheres, bones as
// capsules, the ground) and where a dragged object goes (a plane). Pure math in double precision,
// so a ray cast at the far side of a large scene still lands on the right pixel.

#include <optional>

#include <glm/vec3.hpp>

namespace glance::render {

// The points origin + t * dir for t >= 0. The casts below return t in units of dir's length
// (a distance when dir is unit length, as OrbitCamera::ray_through_pixel gives it).
struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 dir{0.0, 0.0, -1.0};

  glm::dvec3 at(double t) const { return origin + t * dir; }
};

// Nearest t >= 0 where the ray meets the sphere's surface (a ray starting inside meets the far
// side; a tangent ray counts); no hit when it passes outside, the sphere lies wholly behind the
// origin, dir is zero, or the radius is negative.
std::optional<double> ray_sphere(const Ray& ray, glm::dvec3 centre, double radius);

// Nearest t >= 0 where the ray meets a bone drawn as a capsule (the segment a-b swept by a
// sphere; a == b is a sphere); no hit when it passes outside, the capsule lies wholly behind the
// origin, dir is zero, or the radius is negative.
std::optional<double> ray_capsule(const Ray& ray, glm::dvec3 a, glm::dvec3 b, double radius);

// t >= 0 where the ray meets the plane through height * up with normal up (the ground); no hit
// when the ray is parallel to it (lying in it included), it is behind the origin, or up is zero.
std::optional<double> ray_ground(const Ray& ray, double height = 0.0,
                                 glm::dvec3 up = {0.0, 1.0, 0.0});

// The point where the ray meets the plane through point with that normal; no hit when the ray is
// parallel to it (lying in it included), it is behind the origin, or normal is zero.
std::optional<glm::dvec3> ray_plane(const Ray& ray, glm::dvec3 point, glm::dvec3 normal);

}  // namespace glance::render
