#include "scene_fixtures.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace glance::render::testing {

namespace {

struct Segment {
  int parent;  // index into the joint list of the start point
  glm::vec3 end;
};

}  // namespace

void add_stick_figure(DrawList& list, const glm::vec3& base, const glm::vec3& gaze) {
  // Joint 0 is the root; each bone starts at its parent's end point (joint index = bone + 1).
  std::vector<glm::vec3> joints = {{0.0f, 9.5f, 0.0f}};
  const Segment spine[] = {{0, {0.0f, 11.0f, 0.0f}}, {1, {0.0f, 12.5f, 0.0f}},
                           {2, {0.0f, 14.0f, 0.0f}}, {3, {0.0f, 15.0f, 0.0f}},
                           {4, {0.0f, 15.8f, 0.0f}}, {5, {0.0f, 17.5f, 0.1f}}};
  std::vector<std::pair<glm::vec3, glm::vec3>> bones;
  bones.push_back({joints[0], joints[0]});  // the root: a zero-length bone
  auto add = [&](int parent, glm::vec3 end) {
    bones.push_back({joints[parent], end});
    joints.push_back(end);
    return int(joints.size()) - 1;
  };
  for (const Segment& s : spine) add(s.parent, s.end);
  const int thorax = 3;
  for (float side : {1.0f, -1.0f}) {
    int j = add(0, {1.0f * side, 9.0f, 0.0f});    // hipjoint
    j = add(j, {1.1f * side, 5.0f, 0.3f});        // femur
    j = add(j, {1.1f * side, 1.0f, 0.0f});        // tibia
    j = add(j, {1.1f * side, 0.3f, 1.2f});        // foot
    add(j, {1.1f * side, 0.3f, 1.9f});            // toes
    j = add(thorax, {1.8f * side, 14.6f, 0.0f});  // clavicle
    j = add(j, {2.4f * side, 11.5f, 0.0f});       // humerus
    j = add(j, {2.6f * side, 8.8f, 0.5f});        // radius
    const int wrist = add(j, {2.65f * side, 8.5f, 0.55f});
    j = add(wrist, {2.7f * side, 7.8f, 0.6f});  // hand
    add(j, {2.75f * side, 7.3f, 0.6f});         // fingers
    add(wrist, {2.9f * side, 7.9f, 0.8f});      // thumb
  }
  const glm::vec4 bone_color{0.78f, 0.74f, 0.68f, 1.0f};
  const glm::vec4 joint_color{0.35f, 0.55f, 0.85f, 1.0f};
  for (const auto& [a, b] : bones) {
    list.bones.push_back({base + a, base + b, 0.32f, bone_color});
    list.spheres.push_back({base + b, 0.42f, joint_color});
  }
  const glm::vec3 g = glm::normalize(gaze);
  for (float side : {1.0f, -1.0f}) {
    const glm::vec3 eye = base + glm::vec3(0.32f * side, 16.9f, 0.62f);
    list.eyes.push_back({eye, g, 0.24f});
    list.lines.push_back({eye, eye + g * 8.0f, {1.0f, 0.85f, 0.1f, 1.0f}});
  }
  const glm::vec3 head = base + glm::vec3(0.0f, 16.6f, 0.1f);
  list.lines.push_back({head, head + glm::vec3(2.0f, 0.0f, 0.0f), {0.9f, 0.2f, 0.2f, 1.0f}});
  list.lines.push_back({head, head + glm::vec3(0.0f, 0.0f, 2.0f), {0.2f, 0.35f, 0.95f, 1.0f}});
}

DrawList sixteen_figures() {
  DrawList list;
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      const glm::vec3 base{(column - 1.5f) * 12.0f, 0.0f, (row - 1.5f) * 12.0f};
      const glm::vec3 gaze{std::sin(0.4f * float(row * 4 + column)), -0.1f,
                           std::cos(0.4f * float(row * 4 + column))};
      add_stick_figure(list, base, gaze);
    }
  }
  list.grid_spacing = 2.0f;
  list.grid_lines = 30;
  return list;
}

OrbitCamera framing_camera(const DrawList& list, int width, int height) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const DrawBone& b : list.bones) {
    lo = glm::min(lo, glm::min(b.a, b.b) - b.radius);
    hi = glm::max(hi, glm::max(b.a, b.b) + b.radius);
  }
  for (const DrawSphere& s : list.spheres) {
    lo = glm::min(lo, s.center - s.radius);
    hi = glm::max(hi, s.center + s.radius);
  }
  OrbitCamera camera;
  camera.frame(lo, hi, float(width) / float(height));
  return camera;
}

glm::vec2 project(const OrbitCamera& camera, int width, int height, const glm::vec3& world) {
  const glm::vec4 clip =
      camera.projection(float(width) / float(height)) * camera.view() * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {(ndc.x + 1.0f) * 0.5f * float(width), (1.0f - ndc.y) * 0.5f * float(height)};
}

glm::ivec4 pixel(const std::vector<std::uint8_t>& rgba, int width, int x, int y) {
  const std::size_t i = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

glm::ivec4 to_bytes(const glm::vec4& c) {
  return glm::ivec4(glm::round(glm::clamp(c, 0.0f, 1.0f) * 255.0f));
}

}  // namespace glance::render::testing
