#pragma once
// Draws a DrawList with OpenGL 3.3 core: the same code in the FLTK window and under OSMesa.
// Deliberately GL-free in its interface, so window code may include FLTK's GL headers beside it.
//
// Use: make a 3.3 core context current, call init() once with the context's proc-address
// function, then draw() every frame. Per frame it uploads the lists straight from the DrawList
// (their layout is the instance layout) into buffers that only grow, and issues one instanced
// draw call per primitive kind, so a warm renderer allocates nothing. Bones (capsules), spheres
// and eyes are ray-traced in the fragment shader on one quad each: exactly round at any zoom and
// cheap on llvmpipe. Depth-tested; colours with alpha < 1 blend over what was drawn before them
// (grid, bones, spheres, eyes, lines, in that order, unsorted).

#include <memory>
#include <string>

#include "ui/render/camera.h"
#include "ui/render/draw_list.h"
#include "ui/render/gl_proc_loader.h"

namespace glance::render {

class Renderer {
 public:
  Renderer();
  ~Renderer();  // Deletes the GL objects: the context they were made in must be current.
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Loads GL through `loader` and builds shaders and buffers in the current context.
  // Fails (false, reason in `error`) when no context is current, the context is older than
  // 3.3 core or a shader does not compile. Calling it again (a new context, e.g. after FLTK's
  // !context_valid()) forgets the old objects without deleting them and builds new ones.
  bool init(GlProcLoader loader, std::string& error);

  // True once init() succeeded.
  bool ready() const;

  // "<GL_VERSION> | <GL_RENDERER>" of the context init() ran in; empty before.
  const std::string& context_description() const;

  // Clears the current framebuffer and draws the list into its (0, 0, width, height) viewport,
  // seen through `camera`. Does nothing when not ready, only clears when the size is not positive.
  // GL function pointers are process-wide: when another Renderer loaded them through a different
  // lookup (OSMesa's in a process with a GLX window), draw() first reloads them through its own.
  void draw(const DrawList& list, const OrbitCamera& camera, int width, int height);

  // Width of DrawList lines in pixels (default 2).
  void set_line_width(float pixels);

  // Deletes the GL objects now (their context current, pointers reloaded as in draw()); ready()
  // is false afterwards.
  void shutdown();

  // Forgets the GL objects without deleting them, for when their context is already gone.
  void abandon();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glance::render
