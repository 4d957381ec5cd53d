#include "ui/window/single_sample_gl.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>

#include <GL/glx.h>

namespace glance::ui {

namespace {

bool from_environment() {
  const char* v = std::getenv("GLANCE_GL_MULTISAMPLE");
  return !(v && std::strcmp(v, "1") == 0);
}

bool g_single_sample = from_environment();

}  // namespace

void set_single_sample_gl(bool on) { g_single_sample = on; }
bool single_sample_gl() { return g_single_sample; }

}  // namespace glance::ui

// Interposes libGL's glXChooseFBConfig for this process (FLTK calls it through its PLT, and the
// executable's definition comes first in symbol lookup): the real answer, with multisampled
// configs dropped when any single-sample one matches. The list stays the one Xlib allocated, so
// the caller's XFree() is unchanged.
extern "C" GLXFBConfig* glXChooseFBConfig(Display* dpy, int screen, const int* attrib_list,
                                          int* nelements) {
  using Fn = GLXFBConfig* (*)(Display*, int, const int*, int*);
  static Fn real = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "glXChooseFBConfig"));
  if (!real) {
    if (nelements) *nelements = 0;
    return nullptr;
  }
  GLXFBConfig* configs = real(dpy, screen, attrib_list, nelements);
  if (!configs || !nelements || !glance::ui::single_sample_gl()) return configs;
  int kept = 0;
  for (int i = 0; i < *nelements; ++i) {
    int sample_buffers = 0;
    glXGetFBConfigAttrib(dpy, configs[i], GLX_SAMPLE_BUFFERS, &sample_buffers);
    if (sample_buffers == 0) configs[kept++] = configs[i];
  }
  if (kept > 0) *nelements = kept;
  return configs;
}
