#include "ui/render/offscreen/offscreen_renderer.h"

#include <chrono>

#include "ui/render/offscreen/png_writer.h"

namespace glance::render {

OffscreenRenderer::~OffscreenRenderer() {
  if (context_.make_current()) renderer_.shutdown();
}

bool OffscreenRenderer::init(int width, int height, std::string& error) {
  if (!context_.create(width, height, error)) return false;
  return renderer_.init(&OsMesaContext::proc_address, error);
}

bool OffscreenRenderer::resize(int width, int height, std::string& error) {
  return context_.resize(width, height, error);
}

void OffscreenRenderer::render(const DrawList& list, const OrbitCamera& camera) {
  if (!renderer_.ready() || !context_.make_current()) return;
  renderer_.draw(list, camera, context_.width(), context_.height());
  context_.finish();
}

bool render_to_pixels(const DrawList& list, const OrbitCamera& camera, int width, int height,
                      std::vector<std::uint8_t>& rgba, std::string& error) {
  OffscreenRenderer offscreen;
  if (!offscreen.init(width, height, error)) return false;
  offscreen.render(list, camera);
  offscreen.read_pixels(rgba);
  return true;
}

bool render_to_png(const DrawList& list, const OrbitCamera& camera, int width, int height,
                   const std::string& path, std::string& error) {
  std::vector<std::uint8_t> rgba;
  if (!render_to_pixels(list, camera, width, height, rgba, error)) return false;
  return write_png(path, rgba.data(), width, height, error);
}

double benchmark_offscreen(const DrawList& list, const OrbitCamera& camera, int width, int height,
                           int frames, std::string* error) {
  std::string message = "benchmark needs at least one frame";
  OffscreenRenderer offscreen;
  if (frames >= 1 && offscreen.init(width, height, message)) {
    for (int i = 0; i < 2; ++i) offscreen.render(list, camera);
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) offscreen.render(list, camera);
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    if (elapsed.count() > 0.0) return frames / elapsed.count();
    message = "benchmark took no measurable time";
  }
  if (error != nullptr) *error = message;
  return 0.0;
}

}  // namespace glance::render
