#include "progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glance::cli {

namespace {

constexpr auto kRedraw = std::chrono::milliseconds(50);  // at most 20 draws a second
constexpr const char* kClearLine = "\r\033[K";

void put(const std::string& text) {
  std::fwrite(text.data(), 1, text.size(), stderr);
  std::fflush(stderr);
}

}  // namespace

std::string progress_text(std::size_t done, std::size_t total, const char* items, double mb_per_s,
                          double eta_s, int width) {
  const double fraction = total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
  const int filled = std::clamp(static_cast<int>(fraction * width), 0, width);
  std::string text = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                     std::string(static_cast<std::size_t>(width - filled), '.') + "]";
  char eta[32] = "--:--";
  if (eta_s >= 0 && std::isfinite(eta_s)) {
    const long s = std::lround(eta_s);
    std::snprintf(eta, sizeof eta, "%ld:%02ld", s / 60, s % 60);
  }
  char rest[160];
  std::snprintf(rest, sizeof rest, "  %zu/%zu %s  %3d%%  %6.1f MB/s  ETA %s", done, total, items,
                static_cast<int>(fraction * 100.0), mb_per_s, eta);
  return text + rest;
}

ProgressBar::ProgressBar(std::size_t total, std::uintmax_t total_bytes, const char* items,
                         bool draw)
    : total_(total), total_bytes_(total_bytes), items_(items), draw_(draw) {
  start_ = std::chrono::steady_clock::now();
  if (draw_) {
    std::lock_guard lock(mutex_);
    draw_locked(start_);
  }
}

void ProgressBar::draw_locked(std::chrono::steady_clock::time_point now) {
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double rate = seconds > 0 ? static_cast<double>(done_bytes_) / seconds : 0.0;
  const double eta =
      rate > 0 ? static_cast<double>(total_bytes_ - std::min(done_bytes_, total_bytes_)) / rate
               : -1.0;
  put(std::string(shown_ ? kClearLine : "") +
      progress_text(done_, total_, items_, rate / 1e6, eta));
  shown_ = true;
  last_draw_ = now;
}

void ProgressBar::advance(std::uintmax_t bytes) {
  std::lock_guard lock(mutex_);
  ++done_;
  done_bytes_ += bytes;
  if (!draw_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ >= kRedraw) draw_locked(now);
}

void ProgressBar::print(const std::string& line) {
  std::lock_guard lock(mutex_);
  put((shown_ ? kClearLine : "") + line + "\n");
  shown_ = false;
  if (draw_) draw_locked(std::chrono::steady_clock::now());
}

void ProgressBar::finish() {
  std::lock_guard lock(mutex_);
  if (!draw_) return;
  draw_locked(std::chrono::steady_clock::now());
  put("\n");
  shown_ = false;
}

}  // namespace glance::cli
