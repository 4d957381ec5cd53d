#pragma once
// The unit meshes the renderer instances, built on the CPU once at init (no GL here, so they are
// unit-tested directly). Triangles wind counter-clockwise seen from outside.

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

namespace glance::render {

// Indexed triangles; what each vertex's four floats mean depends on the mesh.
struct Mesh {
  std::vector<glm::vec4> vertices;
  std::vector<std::uint16_t> indices;
};

// An icosphere of radius 1: xyz is the position (and normal), w is 0. `subdivisions` 0 gives the
// 20-triangle icosahedron; each step quadruples the triangles.
Mesh make_unit_sphere(int subdivisions);

// A capsule split at its equator: xyz is the unit normal, which is also the offset from the end
// point in radius units; w selects the end point (0: a, 1: b). The vertex shader places each
// vertex at mix(a, b, w) + radius * (bone frame * xyz), so the cylinder comes from the quads
// between the two equator rings. `segments` around, `cap_rings` latitude bands per half.
Mesh make_unit_capsule(int segments, int cap_rings);

}  // namespace glance::render
