// A gazed clip's AMC text made on two cores while it is written (amc_file_content() with a
// FramesReady): the helper's frames, claimed once every frame is final, are written after the
// writing thread's, and the text is format_amc()'s byte for byte, whenever the frames become
// final and wherever the helper's part begins: with changed head lines, a changed root value
// (found by the frame's fingerprint), lines added for a bone a frame lacked, CRLF lines and
// no line ending at the end.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include "core/evaluate/gaze_progress.h"
#include "core/io/amc_reader.h"
#include "core/io/amc_source.h"
#include "core/io/amc_writer.h"
#include "core/io/asf_reader.h"
#include "core/io/file_io.h"
#include "core/util/parallel_for.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

struct Gazed {
  Skeleton skeleton;
  Motion motion;
};

// 135_06 (3261 frames), its text changed by `edit` (before reading), then its values as a
// gaze run leaves them: the head turned on every frame (its channels kept as read), the root
// moved on every 101st, and lhand, which some frames lack, given values there.
Gazed gazed_martial_arts(std::string (*edit)(std::string)) {
  Gazed g;
  g.skeleton = *load_asf(test::shared_path("mocap/135-martialArts.asf"));
  std::string text = edit(*read_file(test::shared_path("mocap/135_06-martialArts.amc")));
  auto m = parse_amc(std::move(text), g.skeleton, "135_06");
  EXPECT_TRUE(m) << m.error().str();
  g.motion = std::move(*m);
  const Skeleton& s = g.skeleton;
  const int head = s.find("head"), hand = s.find("lhand");
  const int chain[] = {head};
  keep_values_as_read(g.motion, s, chain);
  for (int f = 0; f < g.motion.frame_count(); ++f) {
    double* v = g.motion.frame(f);
    v[s.channels(head).first] += 0.25 * std::sin(0.01 * f);
    v[s.channels(head).first + 2] = 1.0 / 3.0 + f;
    if (f % 101 == 0) v[0] += 1e-7;
    if (g.motion.bone_line[static_cast<std::size_t>(f) * g.motion.line_stride +
                           static_cast<std::size_t>(hand)] == Motion::kNoLine)
      v[s.channels(hand).first] = 2.5;
  }
  return g;
}

// Without lhand's line in frames 100-199 and 3000-3099.
std::string without_some_hand_lines(std::string text) {
  std::string out;
  int frame = 0;
  for (std::size_t b = 0; b < text.size();) {
    std::size_t e = text.find('\n', b);
    e = e == std::string::npos ? text.size() : e + 1;
    const std::string_view line(text.data() + b, e - b);
    if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0]))) ++frame;
    const bool drop = line.rfind("lhand ", 0) == 0 &&
                      ((frame >= 100 && frame < 200) || (frame >= 3000 && frame < 3100));
    if (!drop) out.append(line);
    b = e;
  }
  return out;
}
std::string as_crlf_without_final_ending(std::string text) {
  std::string out;
  for (char c : without_some_hand_lines(std::move(text))) {
    if (c == '\n') out.push_back('\r');
    out.push_back(c);
  }
  out.resize(out.size() - 2);
  return out;
}

// The content consumed here while a "gaze" on another thread makes the frames final, `step`
// frames at a time every `pause` (0: all at once before reading starts; then the writing
// thread, making its first stretch, waits until the helper has asked for every frame and a
// while more, so that the helper claims its part while the writing has taken 256 frames).
std::string written_while_gazed(const Motion& m, const Skeleton& s, int step,
                                std::chrono::microseconds pause, int& second_core_first) {
  GazeProgress progress({m.frame_count()});
  std::thread gaze([&] {
    if (pause.count() == 0) {
      progress.publish(0, m.frame_count());
      return;
    }
    for (int f = step; f < m.frame_count() + step; f += step) {
      std::this_thread::sleep_for(pause);
      progress.publish(0, std::min(f, m.frame_count()));
    }
  });
  if (pause.count() == 0) gaze.join();
  std::atomic<bool> all_asked{false};
  auto ready = [&](int frames) {
    if (frames == m.frame_count()) all_asked = true;
    if (pause.count() == 0 && frames == 256) {
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (!all_asked && std::chrono::steady_clock::now() < until) std::this_thread::yield();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    progress.wait_for(0, frames);
  };
  FileContent c = amc_file_content(m, s, {}, 0, ready, &second_core_first);
  std::string out;
  c.consume([&](std::string_view p) { out.append(p); });
  if (gaze.joinable()) gaze.join();
  return out;
}

TEST(AmcWriterTwoCores, TheTextIsFormatAmcsWheneverTheFramesBecomeFinal) {
  for (auto edit : {without_some_hand_lines, as_crlf_without_final_ending}) {
    const Gazed g = gazed_martial_arts(edit);
    const std::string want = format_amc(g.motion, g.skeleton);
    ASSERT_GT(want.size(), 2000000u);
    int helped = 0;
    struct Pace {
      int step;
      int pause_us;
    } paces[] = {{0, 0}, {3261, 2000}, {1024, 1000}, {256, 300}, {64, 50}};
    for (const Pace& pace : paces) {
      int first = -2;
      const std::string got = written_while_gazed(g.motion, g.skeleton, pace.step,
                                                  std::chrono::microseconds(pace.pause_us), first);
      EXPECT_TRUE(got == want) << "step " << pace.step << ", helper from frame " << first;
      EXPECT_GE(first, -1);
      if (first >= 0) {
        ++helped;
        EXPECT_GE(g.motion.frame_count() - first, 512);
      }
      // All frames final at once: the helper takes the second half of what is left.
      if (pace.step == 0) {
        EXPECT_EQ(first, (256 + g.motion.frame_count()) / 2);
      }
    }
    EXPECT_GE(helped, 1);
  }
}

TEST(AmcWriterTwoCores, OneCoreOrAddedLinesMakeTheTextOnOneThread) {
  const Gazed g = gazed_martial_arts(without_some_hand_lines);
  const std::string want = format_amc(g.motion, g.skeleton);
  {
    ParallelForCap one_core(1);
    int first = -2;
    EXPECT_TRUE(written_while_gazed(g.motion, g.skeleton, 0, {}, first) == want);
    EXPECT_EQ(first, -1);
  }
  // Lines added to every frame (eye bones) are made in frame order, on the writing thread.
  GazeProgress progress({g.motion.frame_count()});
  progress.publish(0, g.motion.frame_count());
  int last = -1, out_of_order = 0;
  int first = -2;
  FileContent c = amc_file_content(
      g.motion, g.skeleton,
      [&](int frame, std::string_view eol, std::string& out) {
        out_of_order += frame != last + 1;
        last = frame;
        out.append("extra ").append(std::to_string(frame)).append(eol);
      },
      0, [&](int frames) { progress.wait_for(0, frames); }, &first);
  std::string got;
  c.consume([&](std::string_view p) { got.append(p); });
  EXPECT_EQ(first, -1);
  EXPECT_EQ(out_of_order, 0);
  EXPECT_EQ(last, g.motion.frame_count() - 1);
}

}  // namespace
}  // namespace glance
