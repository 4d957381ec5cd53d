#include "ui/render/meshes.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace glance::render {
namespace {

TEST(Meshes, IcosphereHasEulerCountsUnitVerticesAndOutwardWinding) {
  for (int level = 0; level <= 2; ++level) {
    const Mesh mesh = make_unit_sphere(level);
    const std::size_t faces = 20u << (2 * level);  // 20 * 4^level
    ASSERT_EQ(mesh.indices.size(), faces * 3);
    // Euler: V - E + F = 2 with E = 3F/2.
    EXPECT_EQ(mesh.vertices.size(), 2 + faces / 2) << "level " << level;
    for (const glm::vec4& v : mesh.vertices) EXPECT_NEAR(glm::length(glm::vec3(v)), 1.0f, 1e-5f);
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
      const glm::vec3 a(mesh.vertices[mesh.indices[i]]);
      const glm::vec3 b(mesh.vertices[mesh.indices[i + 1]]);
      const glm::vec3 c(mesh.vertices[mesh.indices[i + 2]]);
      // Counter-clockwise seen from outside: the face normal points away from the centre.
      EXPECT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f) << "face " << i / 3;
    }
  }
}

// Where bone.vert puts a capsule vertex for a bone from (0,0,0) to (0,0,length).
glm::vec3 place(const glm::vec4& v, float length, float radius) {
  return glm::vec3(v.x, v.y, v.z) * radius + glm::vec3(0.0f, 0.0f, v.w * length);
}

TEST(Meshes, CapsuleSplitsAtTheEquatorWithUnitNormalsAndOutwardWinding) {
  const int segments = 12;
  const int rings = 3;
  const Mesh mesh = make_unit_capsule(segments, rings);
  // Two halves of rings + 1 rows each.
  ASSERT_EQ(mesh.vertices.size(), std::size_t(2 * (rings + 1) * segments));
  EXPECT_EQ(mesh.indices.size(), std::size_t((2 * (rings + 1) - 1) * segments * 6));
  for (const glm::vec4& v : mesh.vertices) {
    EXPECT_NEAR(glm::length(glm::vec3(v)), 1.0f, 1e-5f);
    // End a's half lies below its equator, end b's above.
    if (v.w == 0.0f)
      EXPECT_LE(v.z, 1e-6f);
    else
      EXPECT_GE(v.z, -1e-6f);
  }
  // Placed as a bone of length 5 and radius 0.5, every non-degenerate face faces outward
  // from the segment's axis.
  int checked = 0;
  for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
    const glm::vec3 a = place(mesh.vertices[mesh.indices[i]], 5.0f, 0.5f);
    const glm::vec3 b = place(mesh.vertices[mesh.indices[i + 1]], 5.0f, 0.5f);
    const glm::vec3 c = place(mesh.vertices[mesh.indices[i + 2]], 5.0f, 0.5f);
    const glm::vec3 normal = glm::cross(b - a, c - a);
    if (glm::length(normal) < 1e-6f) continue;  // pole triangles collapse to a point
    const glm::vec3 centroid = (a + b + c) / 3.0f;
    const glm::vec3 axis_point(0.0f, 0.0f, glm::clamp(centroid.z, 0.0f, 5.0f));
    EXPECT_GT(glm::dot(normal, centroid - axis_point), 0.0f) << "face " << i / 3;
    ++checked;
  }
  EXPECT_GT(checked, (2 * rings - 1) * segments * 2);
}

}  // namespace
}  // namespace glance::render
