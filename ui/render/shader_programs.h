#pragma once
// One class per shader program in shaders/. Each fixes its attribute locations here, once; they
// are bound by name before linking, and the renderer's vertex arrays use the same constants.

#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "ui/render/gl_objects.h"

namespace glance::render {

// Instanced capsules: bone.vert + lit.frag.
class BoneProgram {
 public:
  static constexpr GLuint kOffsetEnd = 0;  // per vertex: unit capsule offset, end selector
  static constexpr GLuint kA = 1;          // per instance, from DrawBone
  static constexpr GLuint kB = 2;
  static constexpr GLuint kRadius = 3;
  static constexpr GLuint kColor = 4;

  // Compiles and links; false with the GL log in `error`.
  bool create(std::string& error);
  // Makes the program current and sets the camera.
  void use(const glm::mat4& view, const glm::mat4& projection) const;
  void release() { program_.release(); }

 private:
  Program program_;
  GLint view_ = -1, projection_ = -1;
};

// Instanced lit spheres and eyeballs: sphere.vert + sphere.frag.
class SphereProgram {
 public:
  static constexpr GLuint kPosition = 0;  // per vertex: unit sphere point
  static constexpr GLuint kCenter = 1;    // per instance, from DrawSphere / DrawEye
  static constexpr GLuint kRadius = 2;
  static constexpr GLuint kColor = 3;
  static constexpr GLuint kGaze = 4;

  // Compiles and links; false with the GL log in `error`.
  bool create(std::string& error);
  // Makes the program current; `eyes` paints white eyeballs with pupils along the gaze instead
  // of the instance colour.
  void use(const glm::mat4& view, const glm::mat4& projection, bool eyes) const;
  void release() { program_.release(); }

 private:
  Program program_;
  GLint view_ = -1, projection_ = -1, eyes_ = -1;
};

// Instanced screen-space-width lines: line.vert + flat.frag.
class LineProgram {
 public:
  static constexpr GLuint kA = 0;  // per instance, from DrawLine
  static constexpr GLuint kB = 1;
  static constexpr GLuint kColor = 2;

  // Compiles and links; false with the GL log in `error`.
  bool create(std::string& error);
  // Makes the program current; `width_px` is the line width in pixels.
  void use(const glm::mat4& view, const glm::mat4& projection, glm::vec2 viewport_px,
           float width_px, float near_plane) const;
  void release() { program_.release(); }

 private:
  Program program_;
  GLint view_ = -1, projection_ = -1, viewport_ = -1, width_ = -1, near_ = -1;
};

// The ground grid, generated from gl_VertexID: grid.vert + flat.frag.
class GridProgram {
 public:
  // Compiles and links; false with the GL log in `error`.
  bool create(std::string& error);
  // Makes the program current with the grid's layout and colours.
  void use(const glm::mat4& view_projection, int lines, float spacing, glm::vec3 center,
           glm::vec3 minor, glm::vec3 major) const;
  void release() { program_.release(); }

 private:
  Program program_;
  GLint view_projection_ = -1, lines_ = -1, spacing_ = -1, center_ = -1, minor_ = -1, major_ = -1;
};

}  // namespace glance::render
