#include "ui/window/viewport.h"

#include <cmath>

#include <FL/Fl.H>
#include <FL/gl.h>
#include <GL/glx.h>

#include "ui/scene/scene_draw.h"
#include "ui/window/single_sample_gl.h"

namespace glance::ui {

namespace {

render::GlProc glx_proc(const char* name) {
  return glXGetProcAddressARB(reinterpret_cast<const GLubyte*>(name));
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::vector<std::string> dropped_paths(const std::string& text) {
  std::vector<std::string> paths;
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(at, end - at);
    at = end + 1;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty() || line[0] == '#') continue;  // text/uri-list comments
    if (line.rfind("file://", 0) == 0) {
      // file://host/path: drop the scheme and the (usually empty) host, decode %XX.
      std::string rest = line.substr(7);
      const size_t slash = rest.find('/');
      rest = slash == std::string::npos ? std::string() : rest.substr(slash);
      std::string decoded;
      for (size_t i = 0; i < rest.size(); ++i) {
        if (rest[i] == '%' && i + 2 < rest.size() && hex_value(rest[i + 1]) >= 0 &&
            hex_value(rest[i + 2]) >= 0) {
          decoded += static_cast<char>(hex_value(rest[i + 1]) * 16 + hex_value(rest[i + 2]));
          i += 2;
        } else {
          decoded += rest[i];
        }
      }
      line = decoded;
    }
    if (!line.empty()) paths.push_back(line);
  }
  return paths;
}

Viewport::Viewport(int x, int y, int w, int h, ViewerSession& model)
    : Fl_Gl_Window(x, y, w, h), model_(model) {
  // A 3.3+ core context (FLTK asks for 3.2 and gets the newest core profile); see
  // single_sample_gl.h for why the config it picks is single-sample.
  (void)single_sample_gl();
  mode(FL_RGB8 | FL_DOUBLE | FL_DEPTH | FL_OPENGL3);
}

Viewport::~Viewport() {
  // The GL objects belong to this window's context; delete them while it still exists.
  if (renderer_.ready() && context()) {
    make_current();
    renderer_.shutdown();
  } else {
    renderer_.abandon();
  }
}

void Viewport::build_draw_list() {
  const Scene& sc = model_.scene();
  const GazeParams& p = model_.params();
  const FrameCache& frames = model_.frames();
  const scene::Layers& layers = model_.view_state().layers;
  scene::begin_draw_list(sc, frames.draw_scale(), layers, list_);
  for (int c = 0; c < frames.count(); ++c)
    scene::append_frame(sc, frames.view(c), frames.draw_scale(), layers, p.fov_h, p.fov_v,
                        frames.offset(c), list_);
}

void Viewport::draw() {
  if (!context_valid() || !renderer_.ready()) {
    // A new context (first show, or FLTK recreated it): build the GL objects again.
    if (!renderer_.init(glx_proc, gl_error_)) {
      glClearColor(0.3f, 0.05f, 0.05f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      return;
    }
    gl_error_.clear();
  }
  build_draw_list();
  renderer_.draw(list_, model_.view_state().camera, pixel_w(), pixel_h());
  ++draws_;
}

int Viewport::handle(int event) {
  switch (event) {
    case FL_PUSH:
      Fl::focus(this);
      last_x_ = Fl::event_x();
      last_y_ = Fl::event_y();
      button_ = Fl::event_button();
      return 1;
    case FL_DRAG: {
      const float dx = static_cast<float>(Fl::event_x() - last_x_);
      const float dy = static_cast<float>(Fl::event_y() - last_y_);
      last_x_ = Fl::event_x();
      last_y_ = Fl::event_y();
      // Left orbits (Shift+left pans), middle pans, right zooms; with or without Alt, as in
      // Maya.
      if (button_ == FL_MIDDLE_MOUSE || (button_ == FL_LEFT_MOUSE && Fl::event_shift()))
        model_.view_state().camera.pan(dx, dy, static_cast<float>(h()));
      else if (button_ == FL_RIGHT_MOUSE)
        model_.view_state().camera.zoom(std::exp((dx - dy) * 0.01f));
      else
        model_.view_state().camera.orbit(dx, dy);
      redraw();
      if (on_camera) on_camera();
      return 1;
    }
    case FL_RELEASE:
      button_ = 0;
      return 1;
    case FL_MOUSEWHEEL:
      model_.view_state().camera.zoom(std::pow(1.15f, -static_cast<float>(Fl::event_dy())));
      redraw();
      if (on_camera) on_camera();
      return 1;
    case FL_FOCUS:
    case FL_UNFOCUS:
      return 1;
    case FL_DND_ENTER:
    case FL_DND_DRAG:
    case FL_DND_LEAVE:
    case FL_DND_RELEASE:
      return 1;
    case FL_PASTE:
      if (on_drop) on_drop(dropped_paths(Fl::event_text() ? Fl::event_text() : ""));
      return 1;
    default:
      return Fl_Gl_Window::handle(event);
  }
}

}  // namespace glance::ui
