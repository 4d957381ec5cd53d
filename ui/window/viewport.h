#pragma once
// The OpenGL viewport: an Fl_Gl_Window asking for a 3.3 core profile. It draws the model's
// current frame through the shared renderer and turns mouse drags into camera moves; files
// dropped on it go to `on_drop`.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <FL/Fl_Gl_Window.H>

#include "ui/app/viewer_session.h"
#include "ui/render/draw_list.h"
#include "ui/render/renderer.h"

namespace glance::ui {

class Viewport : public Fl_Gl_Window {
 public:
  Viewport(int x, int y, int w, int h, ViewerSession& model);
  ~Viewport() override;

  void draw() override;
  int handle(int event) override;

  float aspect() const { return h() > 0 ? static_cast<float>(w()) / h() : 1.0f; }
  // The list the last draw() rendered (tests read the drawn gaze from it).
  const render::DrawList& last_draw_list() const { return list_; }
  // Fills `list_` from the model as draw() does, without GL (tests, benchmarks).
  void build_draw_list();
  // Number of completed draw() calls.
  long draw_count() const { return draws_; }
  // Why the renderer could not start ("" when it runs).
  const std::string& gl_error() const { return gl_error_; }
  const render::Renderer& renderer() const { return renderer_; }

  // Paths dropped onto the viewport.
  std::function<void(const std::vector<std::string>&)> on_drop;
  // Called after a mouse action moved the camera.
  std::function<void()> on_camera;

 private:
  ViewerSession& model_;
  render::Renderer renderer_;
  render::DrawList list_;
  std::string gl_error_;
  long draws_ = 0;
  int last_x_ = 0, last_y_ = 0, button_ = 0;
};

// Splits drag-and-drop text (file:// URIs or paths, one per line) into local paths.
std::vector<std::string> dropped_paths(const std::string& text);

}  // namespace glance::ui
