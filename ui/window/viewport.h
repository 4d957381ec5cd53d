#pragma once
// The OpenGL viewport: an Fl_Gl_Window asking for a 3.3 core profile. It draws the model's
// current frame through the shared renderer and turns mouse drags into camera moves; a click
// selects an object, Ctrl+left drag moves the selected one in the plane facing the camera and
// Ctrl+Shift+left drag along the ground, live. Files dropped on it go to `on_drop`.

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

  // Adds an object where the mouse points (the viewport's centre when the mouse is not over
  // it): in front of the object or bone the ray meets first, else resting on the ground.
  bool add_object_under_mouse();
  // The next click on a bone carries the selected object on it (Escape or a click elsewhere
  // cancels).
  void start_bone_pick() { bone_pick_ = true; }
  void cancel_bone_pick() { bone_pick_ = false; }
  bool picking_bone() const { return bone_pick_; }
  // The ray under viewport pixel (x, y) (from FLTK event coordinates).
  render::Ray ray_at(int x, int y) const;

  // Paths dropped onto the viewport.
  std::function<void(const std::vector<std::string>&)> on_drop;
  // Called after a mouse action moved the camera.
  std::function<void()> on_camera;
  // Called after a mouse action changed the document or the selection.
  std::function<void()> on_edit;
  // Called with every mouse event (push, drag, release, move) before it is handled
  // (glance --record-events).
  std::function<void(int event)> on_mouse;

 private:
  // Starts dragging the selected object (or the one under the mouse) at pixel (x, y).
  bool begin_object_drag(int x, int y, bool along_ground);
  void click(int x, int y);
  void edited();

  ViewerSession& model_;
  render::Renderer renderer_;
  render::DrawList list_;
  std::string gl_error_;
  long draws_ = 0;
  int last_x_ = 0, last_y_ = 0, button_ = 0;
  int press_x_ = 0, press_y_ = 0;
  bool moved_ = false;  // the mouse moved since the press (a drag, not a click)
  bool hover_ = false;  // the mouse is over the viewport at (hover_x_, hover_y_)
  int hover_x_ = 0, hover_y_ = 0;
  bool bone_pick_ = false;
  // The object drag: the plane it moves in, and where on it the grab point was.
  bool object_drag_ = false;
  glm::dvec3 drag_plane_point_{0.0}, drag_plane_normal_{0.0, 1.0, 0.0}, drag_grab_{0.0};
};

// Splits drag-and-drop text (file:// URIs or paths, one per line) into local paths.
std::vector<std::string> dropped_paths(const std::string& text);

}  // namespace glance::ui
