#pragma once
// Waiting in the window tests for something the event loop brings (a first draw, a load's end,
// the curves worker's track).

#include <chrono>

#include <FL/Fl.H>

namespace glance::test {

// Runs FLTK's event loop until `done()` holds or `seconds` of wall time have passed; returns
// done(). A deadline rather than a count of waits: Fl::wait returns early on every event, and
// on a loaded machine (Xvfb, llvmpipe and other tests sharing two cores) a window's first
// draw alone has taken over 5 s.
template <class Done>
bool wait_until(Done done, double seconds = 60.0, double step = 0.01) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return done();
    Fl::wait(step);
  }
  return true;
}

}  // namespace glance::test
