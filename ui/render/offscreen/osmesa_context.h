#pragma once
// An OSMesa OpenGL 3.3 core context rendering into memory (no display, no GPU): what offscreen
// rendering and the renderer tests draw into. Move-only; default-constructed holds no context.
//
// In a process that also has a GLX window: making this context current takes the thread's GL
// binding from GLX without GLX noticing, so the window must release and rebind its context
// (glXMakeCurrent(dpy, None, NULL), then its usual make-current) before drawing again.

#include <cstdint>
#include <string>
#include <vector>

#include "ui/render/gl_proc_loader.h"

namespace glance::render {

class OsMesaContext {
 public:
  OsMesaContext() = default;
  ~OsMesaContext();  // Destroys the context.
  OsMesaContext(OsMesaContext&& other) noexcept;
  OsMesaContext& operator=(OsMesaContext&& other) noexcept;
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Creates a 3.3 core profile context (24-bit depth) with a width x height RGBA8 buffer and
  // makes it current. Fails (false, reason in `error`) for a size outside 1..16384 or when
  // OSMesa cannot give a 3.3 core context (OSMesa builds without gallium llvmpipe cannot).
  bool create(int width, int height, std::string& error);

  // Gives the context a new width x height buffer and makes it current; false with `error`
  // for a bad size or when OSMesa refuses.
  bool resize(int width, int height, std::string& error);

  // Makes this context current on the calling thread; false when there is none.
  bool make_current() const;

  // Waits for GL to finish, so pixels() holds the last frame.
  void finish() const;

  // The colour buffer as OSMesa keeps it: RGBA8, bottom row first, width() * height() * 4 bytes.
  const std::uint8_t* pixels() const { return buffer_.data(); }

  // Copies the colour buffer top row first (image order) into `rgba`, resized to
  // width() * height() * 4 bytes (no allocation when it already has that size).
  void read_top_down(std::vector<std::uint8_t>& rgba) const;

  int width() const { return width_; }
  int height() const { return height_; }
  bool valid() const { return context_ != nullptr; }

  // OSMesaGetProcAddress, in the form Renderer::init() takes.
  static GlProc proc_address(const char* name);

 private:
  void destroy();

  void* context_ = nullptr;  // an OSMesaContext; void* keeps osmesa.h out of this header
  std::vector<std::uint8_t> buffer_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace glance::render
