// The renderer in a GLX window (what the FLTK viewport uses) against the same renderer under
// OSMesa: glad loaded through glXGetProcAddressARB draws the same image. Needs an X display;
// ctest runs it through tests/ui/window/with_display.sh (a private Xvfb when there is none).

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../scene_fixtures.h"
#include "glx_window.h"
#include "ui/render/offscreen/offscreen_renderer.h"
#include "ui/render/renderer.h"

namespace glance::render {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 200;

// How many bytes differ by more than `tolerance`.
int differing(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
              int tolerance) {
  int count = 0;
  for (std::size_t i = 0; i < a.size(); ++i) count += std::abs(int(a[i]) - int(b[i])) > tolerance;
  return count;
}

TEST(GlxRenderer, DrawsWhatOsMesaDrawsAndSurvivesOsMesaInBetween) {
  testing::GlxWindow window;
  std::string error;
  ASSERT_TRUE(window.open(kWidth, kHeight, error)) << error;
  Renderer renderer;
  ASSERT_TRUE(renderer.init(&testing::glx_proc, error)) << error;
  EXPECT_NE(renderer.context_description().find("Core Profile"), std::string::npos)
      << renderer.context_description();

  const DrawList list = testing::sixteen_figures();
  const OrbitCamera camera = testing::framing_camera(list, kWidth, kHeight);
  renderer.draw(list, camera, kWidth, kHeight);
  const std::vector<std::uint8_t> glx = window.read();

  std::vector<std::uint8_t> osmesa;
  ASSERT_TRUE(render_to_pixels(list, camera, kWidth, kHeight, osmesa, error)) << error;
  ASSERT_EQ(glx.size(), osmesa.size());
  // Both llvmpipe (Xvfb): the same bytes. A hardware X server rasterises a little differently.
  const bool both_llvmpipe = renderer.context_description().find("llvmpipe") != std::string::npos;
  if (both_llvmpipe) {
    EXPECT_EQ(differing(glx, osmesa, 0), 0);
  } else {
    EXPECT_LT(differing(glx, osmesa, 16), int(glx.size() / 50));
  }

  // OSMesa replaced glad's pointers and the thread's context; after rebinding the window's
  // context, the window renderer reloads its own pointers and draws the same frame again.
  ASSERT_TRUE(window.make_current());
  renderer.draw(list, camera, kWidth, kHeight);
  EXPECT_EQ(window.read(), glx);
  renderer.shutdown();
}

}  // namespace
}  // namespace glance::render
