#pragma once
// Test scenes and helpers for the renderer tests: synthetic stick figures shaped like a CMU
// skeleton, and the projection of a world point to a pixel of the rendered image.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "ui/render/camera.h"
#include "ui/render/draw_list.h"

namespace glance::render::testing {

// Appends one standing figure facing +Z with its feet at `base`, 18 units tall: 31 capsules
// (CMU bone names; the root is a zero-length bone), a joint sphere at each bone end, two eyes
// looking along `gaze` and four lines (two gaze rays, two head axes).
void add_stick_figure(DrawList& list, const glm::vec3& base, const glm::vec3& gaze);

// 16 figures on a 4 x 4 grid 12 units apart, grid on: the benchmark scene.
DrawList sixteen_figures();

// A camera framing `list`'s bones and spheres for the aspect width / height.
OrbitCamera framing_camera(const DrawList& list, int width, int height);

// Where `world` lands in a width x height image, in pixels, top row 0 (image order).
glm::vec2 project(const OrbitCamera& camera, int width, int height, const glm::vec3& world);

// Reads pixel (x, y), top row first, of a width-wide RGBA8 image.
glm::ivec4 pixel(const std::vector<std::uint8_t>& rgba, int width, int x, int y);

// The colour glClear writes for `c` (each channel rounded to 8 bits).
glm::ivec4 to_bytes(const glm::vec4& c);

}  // namespace glance::render::testing
