#pragma once
// A mapped X window with an OpenGL 3.3 core GLX context, for the GLX renderer test. X11's
// macros (None, Bool, ...) clash with GoogleTest, so they stay in glx_window.cpp.

#include <cstdint>
#include <string>
#include <vector>

#include "ui/render/gl_proc_loader.h"

namespace glance::render::testing {

// glXGetProcAddressARB in the form Renderer::init() takes.
GlProc glx_proc(const char* name);

class GlxWindow {
 public:
  GlxWindow() = default;
  ~GlxWindow();
  GlxWindow(const GlxWindow&) = delete;
  GlxWindow& operator=(const GlxWindow&) = delete;

  // Opens a width x height window with a 3.3 core context current on it; false with `error`
  // when there is no display or no such context.
  bool open(int width, int height, std::string& error);
  // Binds the context again; releasing first makes GLX really rebind after another API (OSMesa)
  // took the thread's current context.
  bool make_current();
  // The back buffer the renderer just drew, RGBA8 top row first.
  std::vector<std::uint8_t> read();

 private:
  void* display_ = nullptr;   // Display*
  unsigned long window_ = 0;  // Window
  void* context_ = nullptr;   // GLXContext
  int width_ = 0;
  int height_ = 0;
};

}  // namespace glance::render::testing
