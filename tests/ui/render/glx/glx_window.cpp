#include "glx_window.h"

#include <GL/glx.h>
#include <X11/Xlib.h>

#include <algorithm>

namespace glance::render::testing {

namespace {

Display* dpy(void* display) { return static_cast<Display*>(display); }

bool fail(const char* message, std::string& error) {
  error = message;
  return false;
}

}  // namespace

GlProc glx_proc(const char* name) {
  return glXGetProcAddressARB(reinterpret_cast<const GLubyte*>(name));
}

bool GlxWindow::open(int width, int height, std::string& error) {
  width_ = width;
  height_ = height;
  Display* display = XOpenDisplay(nullptr);
  display_ = display;
  if (display == nullptr) return fail("no X display", error);
  const int fb_attributes[] = {GLX_RENDER_TYPE,
                               GLX_RGBA_BIT,
                               GLX_DRAWABLE_TYPE,
                               GLX_WINDOW_BIT,
                               GLX_DOUBLEBUFFER,
                               True,
                               GLX_RED_SIZE,
                               8,
                               GLX_GREEN_SIZE,
                               8,
                               GLX_BLUE_SIZE,
                               8,
                               GLX_ALPHA_SIZE,
                               8,
                               GLX_DEPTH_SIZE,
                               24,
                               None};
  int count = 0;
  GLXFBConfig* configs = glXChooseFBConfig(display, DefaultScreen(display), fb_attributes, &count);
  if (configs == nullptr || count == 0) return fail("no RGBA8/depth24 GLX config", error);
  const GLXFBConfig config = configs[0];
  XFree(configs);
  XVisualInfo* visual = glXGetVisualFromFBConfig(display, config);
  if (visual == nullptr) return fail("no visual for the GLX config", error);
  XSetWindowAttributes attributes{};
  attributes.colormap =
      XCreateColormap(display, RootWindow(display, visual->screen), visual->visual, AllocNone);
  window_ = XCreateWindow(display, RootWindow(display, visual->screen), 0, 0, unsigned(width),
                          unsigned(height), 0, visual->depth, InputOutput, visual->visual,
                          CWColormap, &attributes);
  XFree(visual);
  XMapWindow(display, window_);
  XSync(display, False);
  using CreateContext = GLXContext (*)(Display*, GLXFBConfig, GLXContext, Bool, const int*);
  const auto create = reinterpret_cast<CreateContext>(glx_proc("glXCreateContextAttribsARB"));
  if (create == nullptr) return fail("no glXCreateContextAttribsARB", error);
  const int context_attributes[] = {GLX_CONTEXT_MAJOR_VERSION_ARB,
                                    3,
                                    GLX_CONTEXT_MINOR_VERSION_ARB,
                                    3,
                                    GLX_CONTEXT_PROFILE_MASK_ARB,
                                    GLX_CONTEXT_CORE_PROFILE_BIT_ARB,
                                    None};
  context_ = create(display, config, nullptr, True, context_attributes);
  if (context_ == nullptr) return fail("no 3.3 core GLX context", error);
  return make_current() || fail("glXMakeCurrent failed", error);
}

bool GlxWindow::make_current() {
  if (display_ == nullptr || context_ == nullptr) return false;
  glXMakeCurrent(dpy(display_), None, nullptr);
  return glXMakeCurrent(dpy(display_), window_, static_cast<GLXContext>(context_)) == True;
}

std::vector<std::uint8_t> GlxWindow::read() {
  using Finish = void (*)();
  using ReadPixels = void (*)(int, int, int, int, unsigned, unsigned, void*);
  reinterpret_cast<Finish>(glx_proc("glFinish"))();
  const std::size_t row = std::size_t(width_) * 4;
  std::vector<std::uint8_t> bottom_up(row * std::size_t(height_));
  reinterpret_cast<ReadPixels>(glx_proc("glReadPixels"))(0, 0, width_, height_, GL_RGBA,
                                                         GL_UNSIGNED_BYTE, bottom_up.data());
  std::vector<std::uint8_t> top_down(bottom_up.size());
  for (int y = 0; y < height_; ++y) {
    std::copy_n(bottom_up.begin() + std::ptrdiff_t(row * std::size_t(height_ - 1 - y)), row,
                top_down.begin() + std::ptrdiff_t(row * std::size_t(y)));
  }
  return top_down;
}

GlxWindow::~GlxWindow() {
  if (display_ == nullptr) return;
  Display* display = dpy(display_);
  glXMakeCurrent(display, None, nullptr);
  if (context_ != nullptr) glXDestroyContext(display, static_cast<GLXContext>(context_));
  if (window_ != 0) XDestroyWindow(display, window_);
  XCloseDisplay(display);
}

}  // namespace glance::render::testing
