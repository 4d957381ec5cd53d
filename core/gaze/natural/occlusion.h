#pragma once
// Occlusion between the environment's spheres, seen from the eyes.

#include <glm/vec3.hpp>

#include "core/io/environment.h"

namespace glance {

// True when the centre of object `index` is hidden from `eye` by another present object:
// the segment from `eye` to that centre passes through the other's sphere, which lies nearer
// the eye than the centre. Spheres that contain the eye do not hide anything (they would
// hide everything). Allocation-free, O(objects).
bool is_occluded(const glm::dvec3& eye, const EnvironmentFrame& objects, int index);

}  // namespace glance
