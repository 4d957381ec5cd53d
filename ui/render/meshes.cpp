#include "ui/render/meshes.h"

#include <cmath>
#include <map>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace glance::render {

namespace {

constexpr float kPi = 3.14159265358979f;

// The index of the unit-length midpoint of edge (a, b), created once per edge.
std::uint16_t midpoint(Mesh& mesh, std::map<std::pair<int, int>, std::uint16_t>& cache, int a,
                       int b) {
  const std::pair<int, int> key{a < b ? a : b, a < b ? b : a};
  const auto found = cache.find(key);
  if (found != cache.end()) return found->second;
  const glm::vec3 p = glm::normalize(glm::vec3(mesh.vertices[a]) + glm::vec3(mesh.vertices[b]));
  mesh.vertices.emplace_back(p, 0.0f);
  const auto index = static_cast<std::uint16_t>(mesh.vertices.size() - 1);
  cache.emplace(key, index);
  return index;
}

}  // namespace

Mesh make_unit_sphere(int subdivisions) {
  Mesh mesh;
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  const glm::vec3 corners[12] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                 {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                 {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const glm::vec3& c : corners) mesh.vertices.emplace_back(glm::normalize(c), 0.0f);
  mesh.indices = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                  4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                  6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, std::uint16_t> cache;
    std::vector<std::uint16_t> finer;
    finer.reserve(mesh.indices.size() * 4);
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
      const std::uint16_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
      const std::uint16_t ab = midpoint(mesh, cache, a, b);
      const std::uint16_t bc = midpoint(mesh, cache, b, c);
      const std::uint16_t ca = midpoint(mesh, cache, c, a);
      finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    mesh.indices = std::move(finer);
  }
  return mesh;
}

Mesh make_unit_capsule(int segments, int cap_rings) {
  Mesh mesh;
  // Rows from the pole at end a (z = -1) to its equator, then from the equator of end b to its
  // pole (z = +1). Each row is a circle of `segments` vertices.
  int rows = 0;
  for (int end = 0; end < 2; ++end) {
    for (int k = 0; k <= cap_rings; ++k) {
      const float latitude = end == 0 ? -kPi / 2 + kPi / 2 * float(k) / float(cap_rings)
                                      : kPi / 2 * float(k) / float(cap_rings);
      const float ring = std::cos(latitude);
      const float z = std::sin(latitude);
      for (int j = 0; j < segments; ++j) {
        const float angle = 2.0f * kPi * float(j) / float(segments);
        mesh.vertices.emplace_back(ring * std::cos(angle), ring * std::sin(angle), z, float(end));
      }
      ++rows;
    }
  }
  for (int row = 0; row + 1 < rows; ++row) {
    for (int j = 0; j < segments; ++j) {
      const int next = (j + 1) % segments;
      const auto v00 = static_cast<std::uint16_t>(row * segments + j);
      const auto v01 = static_cast<std::uint16_t>(row * segments + next);
      const auto v10 = static_cast<std::uint16_t>((row + 1) * segments + j);
      const auto v11 = static_cast<std::uint16_t>((row + 1) * segments + next);
      mesh.indices.insert(mesh.indices.end(), {v00, v01, v11, v00, v11, v10});
    }
  }
  return mesh;
}

}  // namespace glance::render
