// A clip read on two cores beside other work (parse_amc_beside(), as a lone clip is read
// beside its environment) is the very Motion one parser reads, or fails with the very error:
// wherever the second core's part begins (claimed once the other work is done), with padded
// lines, bones missing before and after the split, and broken lines on either side of it.

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <string>
#include <thread>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/file_io.h"
#include "core/util/parallel_for.h"
#include "tests/core/support/clip_text_test.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

void expect_same_motion(const Motion& a, const Motion& b) {
  EXPECT_EQ(a.channel_count, b.channel_count);
  ASSERT_EQ(a.values.size(), b.values.size());
  EXPECT_EQ(std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(double)), 0);
  EXPECT_EQ(a.frame_numbers, b.frame_numbers);
  EXPECT_EQ(a.angle_unit, b.angle_unit);
  EXPECT_EQ(a.fully_specified, b.fully_specified);
  EXPECT_EQ(a.force_3dof, b.force_3dof);
  EXPECT_EQ(a.frame_begin, b.frame_begin);
  EXPECT_EQ(a.line_stride, b.line_stride);
  EXPECT_EQ(a.bone_line, b.bone_line);
  EXPECT_EQ(a.value_print, b.value_print);
  EXPECT_EQ(a.line_ending, b.line_ending);
  EXPECT_EQ(a.warnings, b.warnings);
  EXPECT_EQ(a.warning_lines, b.warning_lines);
}

// The other work: nothing, a sleep, or a busy loop of about `ms` milliseconds.
std::function<void()> work_of(int kind, int ms, int& runs) {
  return [kind, ms, &runs] {
    ++runs;
    if (kind == 1) std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    if (kind == 2) {
      const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
      volatile double x = 1.0;
      while (std::chrono::steady_clock::now() < until) x = x * 1.0000001;
    }
  };
}

bool starts_a_frame(const std::string& text, std::size_t at) {
  return at > 0 && at < text.size() && text[at - 1] == '\n' &&
         std::isdigit(static_cast<unsigned char>(text[at]));
}

using AmcTwoCoreRead = test::ClipTextTest;

TEST_P(AmcTwoCoreRead, GivesTheMotionOfOneParserWhereverTheSecondPartBegins) {
  auto one = parse_amc(text_, skeleton_, "clip.amc");
  ASSERT_TRUE(one) << one.error().str();
  int splits = 0;
  // The second core's thread may start late and then claim nothing: this VM's idle vCPU wakes
  // slowly, and beside another busy process (as under ctest -j2) ten rounds of these nine calls
  // gave a long clip only one or two splits. So a long clip gets up to twenty rounds for one.
  const bool long_clip = text_.size() >= (std::size_t{1} << 20);
  for (int round = 0; round < (long_clip ? 20 : 1) && (round == 0 || splits == 0); ++round)
    for (int kind = 0; kind < 3; ++kind)
      for (int ms : {0, 1, 3}) {
        int runs = 0;
        std::size_t second = 0;
        auto two = parse_amc_beside(TextBuffer(text_), skeleton_, "clip.amc",
                                    work_of(kind, ms, runs), &second);
        ASSERT_TRUE(two) << two.error().str();
        EXPECT_EQ(runs, 1);
        expect_same_motion(*one, *two);
        if (second != std::string::npos) {
          ++splits;
          EXPECT_TRUE(starts_a_frame(text_, second)) << second;
        }
        if (HasFailure()) FAIL() << "work " << kind << " for " << ms << " ms, split at " << second;
      }
  // The long clips are split when the other work is short: half of what is left is worth it.
  if (long_clip) {
    EXPECT_GE(splits, 1);
  }
  if (text_.size() < (std::size_t{256} << 10)) {
    EXPECT_EQ(splits, 0);
  }
}

TEST_P(AmcTwoCoreRead, OneCoreReadsTheWholeTextAndDoesTheOtherWork) {
  ParallelForCap one_core(1);
  int runs = 0;
  std::size_t second = 0;
  auto two =
      parse_amc_beside(TextBuffer(text_), skeleton_, "clip.amc", work_of(0, 0, runs), &second);
  ASSERT_TRUE(two) << two.error().str();
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(second, std::string::npos);
  expect_same_motion(*parse_amc(text_, skeleton_, "clip.amc"), *two);
}

INSTANTIATE_TEST_SUITE_P(AllClips, AmcTwoCoreRead, ::testing::ValuesIn(test::shared_clips()),
                         test::ClipTestName());

class AmcTwoCoreReadLong : public ::testing::Test {
 protected:
  void SetUp() override {
    auto skeleton = load_asf(test::shared_path("mocap/135-martialArts.asf"));
    ASSERT_TRUE(skeleton);
    skeleton_ = std::move(*skeleton);
    auto text = read_file(test::shared_path("mocap/135_06-martialArts.amc"));
    ASSERT_TRUE(text);
    text_ = std::move(*text);
  }
  // The offset of the `n`th line (1-based) of `text`.
  static std::size_t line_start(const std::string& text, int n) {
    std::size_t at = 0;
    for (int i = 1; i < n; ++i) at = text.find('\n', at) + 1;
    return at;
  }
  // `text` without the lines from `first` (1-based) that start with `bone` + " ", `count`
  // of them.
  static std::string without_bone_lines(std::string text, const std::string& bone, int first,
                                        int count) {
    std::size_t at = line_start(text, first);
    for (int removed = 0; removed < count;) {
      at = text.find("\n" + bone + " ", at);
      if (at == std::string::npos) break;
      const std::size_t end = text.find('\n', at + 1);
      text.erase(at, end - at);
      ++removed;
    }
    return text;
  }
  Skeleton skeleton_;
  std::string text_;
};

TEST_F(AmcTwoCoreReadLong, BonesMissingOnEitherSideOfTheSplitAreCountedOnce) {
  // lhand missing from 3 frames near the start and 4 near the end, rtoes only near the end:
  // the warnings count all of them and name the first line each is missing from.
  const int lines = static_cast<int>(std::count(text_.begin(), text_.end(), '\n'));
  std::string text = without_bone_lines(text_, "lhand", 200, 3);
  text = without_bone_lines(text, "lhand", lines - 400, 4);
  text = without_bone_lines(text, "rtoes", lines - 600, 2);
  auto one = parse_amc(text, skeleton_, "clip.amc");
  ASSERT_TRUE(one) << one.error().str();
  ASSERT_EQ(one->warnings.size(), 2u);
  for (int ms : {0, 1}) {
    // With no delay the second core splits the text in one call of up to a hundred (see
    // NoOtherWorkReadsTheTextAsTwoHalves); each gives the one parser's Motion and warnings.
    std::size_t second = std::string::npos;
    for (int tries = 0; tries < (ms == 0 ? 100 : 1) && second == std::string::npos; ++tries) {
      int runs = 0;
      auto two =
          parse_amc_beside(TextBuffer(text), skeleton_, "clip.amc", work_of(1, ms, runs), &second);
      ASSERT_TRUE(two) << two.error().str();
      expect_same_motion(*one, *two);
    }
    if (ms == 0) {
      EXPECT_NE(second, std::string::npos);
    }
  }
}

// No other work (a clip without an environment): the long text is read as two halves, a short
// one on the calling thread alone.
TEST_F(AmcTwoCoreReadLong, NoOtherWorkReadsTheTextAsTwoHalves) {
  auto one = parse_amc(text_, skeleton_, "clip.amc");
  ASSERT_TRUE(one);
  // The second core claims half of what is left when its thread starts, and none of it when
  // the first has already read too much: on this VM that is up to four calls in five (its idle
  // vCPU wakes late), more on a loaded machine; the Motion is the same either way. So the
  // split is asked of one call in up to a hundred, each checked.
  std::size_t second = std::string::npos;
  for (int tries = 0; tries < 100 && second == std::string::npos; ++tries) {
    auto two = parse_amc_beside(TextBuffer(text_), skeleton_, "clip.amc", {}, &second);
    ASSERT_TRUE(two) << two.error().str();
    expect_same_motion(*one, *two);
  }
  EXPECT_NE(second, std::string::npos);
  const std::string short_text = text_.substr(0, text_.find("\n100\n") + 1);
  auto short_one = parse_amc(short_text, skeleton_, "clip.amc");
  ASSERT_TRUE(short_one);
  auto short_two = parse_amc_beside(TextBuffer(short_text), skeleton_, "clip.amc", {}, &second);
  ASSERT_TRUE(short_two);
  expect_same_motion(*short_one, *short_two);
  EXPECT_EQ(second, std::string::npos);
}

TEST_F(AmcTwoCoreReadLong, ABrokenLineOnEitherSideOfTheSplitGivesTheErrorOfOneParser) {
  const int lines = static_cast<int>(std::count(text_.begin(), text_.end(), '\n'));
  // Broken lines near the start (before any split), in the middle and near the end (in the
  // second part), one at a time and two at once (the first is the one reported).
  const int at[] = {40, lines / 2, lines - 100};
  for (int mask = 1; mask < 8; ++mask) {
    std::string text = text_;
    for (int k = 2; k >= 0; --k) {
      if (!(mask & (1 << k))) continue;
      std::size_t b = line_start(text, at[k]);
      while (!std::isalpha(static_cast<unsigned char>(text[b]))) b = text.find('\n', b) + 1;
      text.insert(text.find(' ', b) + 1, "x");  // "x-12.5": a bad value
    }
    auto one = parse_amc(text, skeleton_, "clip.amc");
    ASSERT_FALSE(one);
    for (int ms : {0, 2}) {
      int runs = 0;
      auto two = parse_amc_beside(TextBuffer(text), skeleton_, "clip.amc", work_of(1, ms, runs));
      ASSERT_FALSE(two) << mask;
      EXPECT_EQ(runs, 1);
      EXPECT_EQ(two.error().str(), one.error().str()) << mask;
    }
  }
}

TEST_F(AmcTwoCoreReadLong, BinaryDataAndATruncatedEndGiveTheErrorsOfOneParser) {
  std::string binary = text_;
  binary[binary.size() / 2] = '\0';
  std::string truncated = text_.substr(0, text_.size() - 30);
  // No frame at all in 400 KB: the second core, waiting for the first to reach one, is told
  // there is none.
  std::string no_frames = ":FULLY-SPECIFIED\n:DEGREES\n";
  while (no_frames.size() < (std::size_t{400} << 10)) no_frames += "# a long comment line\n";
  std::string bad_header = no_frames + ":UNKNOWN\n";
  for (const std::string& text : {binary, truncated, no_frames, bad_header}) {
    auto one = parse_amc(text, skeleton_, "clip.amc");
    ASSERT_FALSE(one);
    int runs = 0;
    auto two = parse_amc_beside(TextBuffer(text), skeleton_, "clip.amc", work_of(0, 0, runs));
    ASSERT_FALSE(two);
    EXPECT_EQ(runs, 1);
    EXPECT_EQ(two.error().str(), one.error().str());
  }
}

}  // namespace
}  // namespace glance
