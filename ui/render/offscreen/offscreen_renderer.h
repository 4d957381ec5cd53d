#pragma once
// Offscreen rendering: the window's renderer drawing into an OSMesa buffer, for
// `glance-cli render`, the benchmark and the renderer tests.

#include <cstdint>
#include <string>
#include <vector>

#include "ui/render/camera.h"
#include "ui/render/draw_list.h"
#include "ui/render/offscreen/osmesa_context.h"
#include "ui/render/renderer.h"

namespace glance::render {

// An OSMesa context plus a Renderer in it, reused across frames. Only one can be current on a
// thread at a time; render() makes its own context current first.
class OffscreenRenderer {
 public:
  OffscreenRenderer() = default;
  ~OffscreenRenderer();  // Deletes the renderer's GL objects, then the context.
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Creates a width x height 3.3 core OSMesa context and the renderer in it; false with the
  // reason in `error` (bad size, no 3.3 core OSMesa, a shader that does not compile).
  bool init(int width, int height, std::string& error);

  // Changes the image size, keeping the GL objects; false with `error` for a bad size.
  bool resize(int width, int height, std::string& error);

  // Draws one frame and waits until it is complete in the buffer. Does nothing before init().
  void render(const DrawList& list, const OrbitCamera& camera);

  // Copies the last frame, RGBA8 top row first, into `rgba` (resized to width*height*4).
  void read_pixels(std::vector<std::uint8_t>& rgba) const { context_.read_top_down(rgba); }

  int width() const { return context_.width(); }
  int height() const { return context_.height(); }
  // The renderer, e.g. for set_line_width() or context_description().
  Renderer& renderer() { return renderer_; }

 private:
  OsMesaContext context_;  // declared first: destroyed after the renderer's GL objects
  Renderer renderer_;
};

// Renders one frame at width x height into `rgba` (top row first); false with `error` when
// offscreen GL is unavailable.
bool render_to_pixels(const DrawList& list, const OrbitCamera& camera, int width, int height,
                      std::vector<std::uint8_t>& rgba, std::string& error);

// Renders one frame at width x height and writes it atomically to `path` as PNG; false with
// `error` when offscreen GL is unavailable or the file cannot be written.
bool render_to_png(const DrawList& list, const OrbitCamera& camera, int width, int height,
                   const std::string& path, std::string& error);

// Draws `list` `frames` times at width x height (each frame finished, as a window would present
// it) after two warm-up frames and returns frames per second; 0 on failure, with the reason in
// `*error` when given.
double benchmark_offscreen(const DrawList& list, const OrbitCamera& camera, int width, int height,
                           int frames, std::string* error = nullptr);

}  // namespace glance::render
