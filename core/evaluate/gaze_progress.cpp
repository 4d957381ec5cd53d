#include "core/evaluate/gaze_progress.h"

#include <algorithm>
#include <utility>

namespace glance {

GazeProgress::GazeProgress(std::vector<int> frames)
    : frames_(std::move(frames)), done_(std::make_unique<std::atomic<int>[]>(frames_.size())) {}

void GazeProgress::publish(int c, int done) {
  done_[static_cast<std::size_t>(c)].store(done, std::memory_order_release);
  done_[static_cast<std::size_t>(c)].notify_all();
}

void GazeProgress::wait_for(int c, int frames) const {
  const std::atomic<int>& done = done_[static_cast<std::size_t>(c)];
  frames = std::min(frames, frames_[static_cast<std::size_t>(c)]);
  for (int now = done.load(std::memory_order_acquire); now < frames;
       now = done.load(std::memory_order_acquire))
    done.wait(now, std::memory_order_acquire);
}

void GazeProgress::wait_all() const {
  for (std::size_t c = 0; c < frames_.size(); ++c) wait_for(static_cast<int>(c), frames_[c]);
}

}  // namespace glance
