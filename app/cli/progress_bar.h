#pragma once
// A one-line progress bar on stderr for a long glance-cli run: items done of the total, the
// input read per second and the time left, redrawn in place ('\r') at most 20 times a second
// and ended at 100% with a newline. It draws only when told to (glance-cli: when stderr is a
// terminal); lines printed through it go above the bar either way. Thread-safe.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>

namespace glance::cli {

// The bar's text: "[#####.....]  12/40 clips   30%   35.2 MB/s  ETA 0:03" (`eta_s` < 0:
// "ETA --:--"), the bar `width` characters inside its brackets.
std::string progress_text(std::size_t done, std::size_t total, const char* items, double mb_per_s,
                          double eta_s, int width = 30);

class ProgressBar {
 public:
  // `total` items of `total_bytes` in all, named `items` ("clips"); draws the empty bar now
  // when `draw` is true, never otherwise.
  ProgressBar(std::size_t total, std::uintmax_t total_bytes, const char* items, bool draw);
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // One more item done, of `bytes`; redraws unless it drew less than 50 ms ago.
  void advance(std::uintmax_t bytes);
  // Prints `line` and a newline to stderr, the bar cleared before and redrawn after.
  void print(const std::string& line);
  // Draws the bar as it ends (100% when every item is done) and ends its line.
  void finish();

 private:
  void draw_locked(std::chrono::steady_clock::time_point now);

  std::mutex mutex_;
  const std::size_t total_;
  const std::uintmax_t total_bytes_;
  const char* items_;
  const bool draw_;
  std::size_t done_ = 0;
  std::uintmax_t done_bytes_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool shown_ = false;  // the bar is on the terminal's last line
};

}  // namespace glance::cli
