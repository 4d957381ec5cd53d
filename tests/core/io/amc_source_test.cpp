// What a clip keeps of its AMC text for exact writing: the values as read only of the channels
// kept (a gaze run's), the others found changed by their frame's fingerprint and read back
// from the text; long files written a stretch at a time give the whole text.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/gaze/head_frame.h"
#include "core/io/amc_reader.h"
#include "core/io/amc_source.h"
#include "core/io/amc_writer.h"
#include "core/io/asf_reader.h"
#include "core/io/eye_csv_writer.h"
#include "core/io/file_io.h"
#include "tests/core/support/shared_data.h"
#include "tests/core/support/text.h"

namespace glance {
namespace {

using test::split_lines;

struct Clip {
  Skeleton skeleton;
  std::string text;
  Motion motion;
};

Clip read_clip(const std::string& asf, const std::string& text) {
  Clip c;
  auto skeleton = load_asf(test::shared_path("mocap/" + asf));
  EXPECT_TRUE(skeleton) << skeleton.error().str();
  if (skeleton) c.skeleton = std::move(*skeleton);
  c.text = text;
  auto motion = parse_amc(text, c.skeleton, "clip.amc");
  EXPECT_TRUE(motion) << motion.error().str();
  if (motion) c.motion = std::move(*motion);
  return c;
}

Clip martial_arts() {
  auto text = read_file(test::shared_path("mocap/135_06-martialArts.amc"));
  EXPECT_TRUE(text);
  return read_clip("135-martialArts.asf", text ? *text : "");
}

// 135_06's frames `times` over, renumbered 1, 2, ... (as tests/scale/make_long_clip.py does).
std::string repeated_martial_arts(int times) {
  auto text = read_file(test::shared_path("mocap/135_06-martialArts.amc"));
  EXPECT_TRUE(text);
  std::string header, body;
  bool in_frames = false;
  for (const std::string& line : split_lines(text ? *text : "")) {
    const bool number = !line.empty() && line.find_first_not_of("0123456789") == std::string::npos;
    in_frames |= number;
    if (!in_frames)
      header += line + "\n";
    else
      body += number ? "#\n" : line + "\n";  // '#': the place of a frame number
  }
  std::string out = header;
  int frame = 0;
  for (int t = 0; t < times; ++t)
    for (const std::string& line : split_lines(body))
      out += line == "#" ? std::to_string(++frame) + "\n" : line + "\n";
  return out;
}

// The head bone and the bones above it, the root left out: the bones a gaze run turns.
std::vector<int> gazed_bones(const Skeleton& s) {
  std::vector<int> chain = s.chain_to(find_head_bone(s));
  chain.erase(chain.begin());
  return chain;
}

std::string consumed(FileContent content) {
  std::string out;
  content.consume([&](std::string_view p) { out.append(p); });
  return out;
}

// Lines of `a` and `b` that differ (same line count asserted).
int differing_lines(const std::string& a, const std::string& b) {
  auto x = split_lines(a), y = split_lines(b);
  EXPECT_EQ(x.size(), y.size());
  int n = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) n += x[i] != y[i];
  return n;
}

TEST(AmcSource, ReadingKeepsNoValueCopy) {
  Clip c = martial_arts();
  const Motion& m = c.motion;
  ASSERT_EQ(m.frame_count(), 3261);
  EXPECT_TRUE(m.kept_channels.empty());
  EXPECT_TRUE(m.kept_values.empty());
  ASSERT_EQ(m.value_print.size(), 3261u);
  ASSERT_EQ(m.bone_line.size(), 3261u * static_cast<std::size_t>(c.skeleton.bone_count()));
  // Frame 1's number line and its head line, by their text.
  const int head = c.skeleton.find("head");
  ASSERT_GE(head, 0);
  EXPECT_EQ(c.text.substr(m.frame_begin[0], 2), "1\n");
  const std::uint32_t at = m.bone_line[static_cast<std::size_t>(head)];
  EXPECT_EQ(c.text.substr(at, 5), "head ");
  EXPECT_EQ(m.value_print[0], frame_print(m.frame(0), m.channel_count));
}

TEST(AmcSource, ChangingAnyOneValueChangesTheFingerprint) {
  Clip c = martial_arts();
  std::vector<double> frame(c.motion.frame(100), c.motion.frame(100) + c.motion.channel_count);
  const std::uint64_t print = frame_print(frame.data(), c.motion.channel_count);
  EXPECT_EQ(print, c.motion.value_print[100]);
  for (int ch = 0; ch < c.motion.channel_count; ++ch) {
    const double was = frame[static_cast<std::size_t>(ch)];
    frame[static_cast<std::size_t>(ch)] = std::nextafter(was, 1e300);  // one ulp
    EXPECT_NE(frame_print(frame.data(), c.motion.channel_count), print) << ch;
    frame[static_cast<std::size_t>(ch)] = -was;  // the sign bit alone (0 becomes -0)
    EXPECT_NE(frame_print(frame.data(), c.motion.channel_count), print) << ch;
    frame[static_cast<std::size_t>(ch)] = was;
  }
}

// Kept channels (the head's) compared directly, others (a toe's, the root's) found by the
// fingerprint and read back: the same text either way, every change read back exactly, only
// the changed lines differ from the source.
TEST(AmcSource, KeptAndOtherChannelsAreWrittenExactly) {
  Clip c = martial_arts();
  Motion& m = c.motion;
  const Skeleton& s = c.skeleton;
  const std::vector<int> kept = gazed_bones(s);
  const int head = s.find("head"), toes = s.find("ltoes");
  ASSERT_GE(head, 0);
  ASSERT_GE(toes, 0);
  keep_values_as_read(m, s, kept);
  // lowerback, upperback, thorax, lowerneck, upperneck, head: rx ry rz each.
  ASSERT_EQ(m.kept_channels.size(), 18u);
  ASSERT_EQ(m.kept_values.size(), 18u * 3261u);
  int changed = 0;
  for (int f = 0; f < m.frame_count(); ++f) {
    double* v = m.frame(f);
    v[s.channels(head).first + 1] += 1.0 / 3.0;
    ++changed;
    if (f % 11 == 0) {
      v[s.channels(toes).first] -= 0.1;
      ++changed;
    }
    if (f % 101 == 0) {
      v[0] += 1e-9;  // root tx
      ++changed;
    }
  }
  const std::string written = format_amc(m, s);
  Motion none = m;  // nothing kept: every change found by the fingerprints
  none.kept_channels.clear();
  none.kept_values.clear();
  EXPECT_TRUE(format_amc(none, s) == written);
  EXPECT_EQ(differing_lines(c.text, written), changed);
  auto reread = parse_amc(written, s, "rewritten.amc");
  ASSERT_TRUE(reread) << reread.error().str();
  ASSERT_EQ(reread->values.size(), m.values.size());
  for (std::size_t i = 0; i < m.values.size(); ++i) ASSERT_EQ(reread->values[i], m.values[i]) << i;
}

// A kept bone whose values did not change keeps its text as it was, however it was written
// ("1.50", "-0.0", "+2"): the writer compares values to the kept values as read and leaves
// such a line alone; only the lines of the changed bone are rewritten.
TEST(AmcSource, AKeptBoneThatDidNotChangeKeepsItsOwnText) {
  auto text = read_file(test::shared_path("mocap/135_06-martialArts.amc"));
  ASSERT_TRUE(text);
  // Every upperneck line (a kept bone of the gaze chain) written another way, same values.
  std::string odd;
  int rewritten = 0;
  for (const std::string& line : split_lines(*text)) {
    if (line.rfind("upperneck ", 0) == 0) {
      std::vector<std::string> token;
      std::size_t i = 0;
      while (i < line.size()) {
        const std::size_t b = line.find_first_not_of(' ', i);
        if (b == std::string::npos) break;
        const std::size_t e = std::min(line.find(' ', b), line.size());
        token.push_back(line.substr(b, e - b));
        i = e;
      }
      ASSERT_EQ(token.size(), 4u) << line;
      odd += token[0];
      for (std::size_t t = 1; t < token.size(); ++t)
        odd += "  " + (token[t][0] == '-' ? token[t] : "+" + token[t]) +
               (token[t].find('.') != std::string::npos ? "0" : "");  // the same value
      odd += "\n";
      ++rewritten;
    } else {
      odd += line + "\n";
    }
  }
  ASSERT_EQ(rewritten, 3261);
  Clip c = read_clip("135-martialArts.asf", odd);
  Motion& m = c.motion;
  const Skeleton& s = c.skeleton;
  keep_values_as_read_just_read(m, s, gazed_bones(s));
  const int head = s.find("head");
  ASSERT_GE(head, 0);
  for (int f = 0; f < m.frame_count(); ++f) m.frame(f)[s.channels(head).first] += 0.25;
  const std::string written = format_amc(m, s);
  EXPECT_EQ(differing_lines(odd, written), m.frame_count());  // the head lines, no other
  int upperneck_kept = 0;
  for (const std::string& line : split_lines(written))
    upperneck_kept += line.rfind("upperneck  +", 0) == 0 || line.rfind("upperneck  -", 0) == 0;
  EXPECT_EQ(upperneck_kept, 3261);
}

// A changed line far longer than a bone line usually is (wide separators, a comment-like
// tail of extra values) is rewritten whole: its separators and extra tokens as they were.
TEST(AmcSource, AVeryLongChangedLineKeepsItsSeparators) {
  auto text = read_file(test::shared_path("mocap/135_06-martialArts.amc"));
  ASSERT_TRUE(text);
  const std::string wide(700, ' ');
  std::string odd;
  bool first = true;
  for (const std::string& line : split_lines(*text)) {
    if (first && line.rfind("head ", 0) == 0) {
      first = false;
      odd += "head" + wide + line.substr(5) + "\t\t" + wide + "\n";
    } else {
      odd += line + "\n";
    }
  }
  ASSERT_FALSE(first);
  Clip c = read_clip("135-martialArts.asf", odd);
  const int head = c.skeleton.find("head");
  ASSERT_GE(head, 0);
  double* v = c.motion.frame(0) + c.skeleton.channels(head).first;
  v[0] = 1.0 / 3.0;
  const std::string written = format_amc(c.motion, c.skeleton);
  const auto a = split_lines(odd), b = split_lines(written);
  ASSERT_EQ(a.size(), b.size());
  std::size_t at = 0;
  while (at < a.size() && a[at] == b[at]) ++at;
  ASSERT_LT(at, a.size());
  // The first value replaced by its shortest text, everything around it as it was.
  const std::string& was = a[at];
  const std::size_t value = was.find_first_not_of(' ', 4);
  const std::size_t value_end = was.find(' ', value);
  EXPECT_EQ(b[at], was.substr(0, value) + "0.3333333333333333" + was.substr(value_end));
  for (std::size_t i = at + 1; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
}

// Kept after the values changed, the values as read still come from the text.
TEST(AmcSource, KeepingAfterAChangeIsExact) {
  Clip c = martial_arts();
  Motion& m = c.motion;
  const int head = c.skeleton.find("head");
  ASSERT_GE(head, 0);
  const int channel = c.skeleton.channels(head).first;
  for (int f = 0; f < m.frame_count(); f += 3) m.frame(f)[channel] = 12.5;
  const std::string before = format_amc(m, c.skeleton);
  keep_values_as_read(m, c.skeleton, gazed_bones(c.skeleton));
  EXPECT_TRUE(format_amc(m, c.skeleton) == before);
  EXPECT_EQ(differing_lines(c.text, before), (m.frame_count() + 2) / 3);
  // The kept values are those read, not the changed ones.
  auto fresh = parse_amc(c.text, c.skeleton, "clip.amc");
  ASSERT_TRUE(fresh);
  const std::size_t k = m.kept_channels.size();
  std::size_t i = 0;
  while (i < k && m.kept_channels[i] != channel) ++i;
  ASSERT_LT(i, k);
  for (int f = 0; f < m.frame_count(); ++f)
    ASSERT_EQ(m.kept_values[static_cast<std::size_t>(f) * k + i], fresh->frame(f)[channel]) << f;
}

// Kept right after reading (as the loader does), the values are copied as they are: the very
// values keep_values_as_read() finds, and keeping a share of them again changes nothing.
TEST(AmcSource, KeptJustAfterReadingAreTheValuesAsRead) {
  Clip c = martial_arts();
  Motion& m = c.motion;
  const std::vector<int> bones = gazed_bones(c.skeleton);
  Motion checked = m;
  keep_values_as_read(checked, c.skeleton, bones);
  keep_values_as_read_just_read(m, c.skeleton, bones);
  EXPECT_EQ(m.kept_channels, checked.kept_channels);
  ASSERT_EQ(m.kept_values.size(), checked.kept_values.size());
  for (std::size_t i = 0; i < m.kept_values.size(); ++i)
    ASSERT_EQ(m.kept_values[i], checked.kept_values[i]) << i;
  // The head's channels change; keeping the head's bone alone again keeps what was read.
  const int head = c.skeleton.find("head");
  ASSERT_GE(head, 0);
  for (int f = 0; f < m.frame_count(); ++f) m.frame(f)[c.skeleton.channels(head).first] += 2.0;
  const std::vector<double> kept = m.kept_values;
  const int only_head[] = {head};
  keep_values_as_read(m, c.skeleton, only_head);
  EXPECT_EQ(m.kept_channels, checked.kept_channels);
  EXPECT_TRUE(m.kept_values == kept);
  // A bone not kept yet: all are kept again from the text, the head's as read.
  const int toes[] = {c.skeleton.find("ltoes"), head};
  keep_values_as_read(m, c.skeleton, toes);
  ASSERT_EQ(m.kept_channels.size(), 4u);
  auto fresh = parse_amc(c.text, c.skeleton, "clip.amc");
  ASSERT_TRUE(fresh);
  for (int f = 0; f < m.frame_count(); f += 97)
    for (std::size_t i = 0; i < 4; ++i)
      ASSERT_EQ(m.kept_values[static_cast<std::size_t>(f) * 4 + i],
                fresh->frame(f)[m.kept_channels[i]])
          << f;
}

// A long clip's file content, made a stretch of frames at a time, is the whole text: unchanged,
// with changed lines, with lines added to every frame; the eye file likewise.
TEST(AmcSource, LongFilesWrittenInStretchesAreTheWholeText) {
  Clip c = read_clip("135-martialArts.asf", repeated_martial_arts(3));
  Motion& m = c.motion;
  const Skeleton& s = c.skeleton;
  ASSERT_EQ(m.frame_count(), 3 * 3261);
  EXPECT_TRUE(consumed(amc_file_content(m, s)) == c.text);
  keep_values_as_read(m, s, gazed_bones(s));
  const int head = s.find("head");
  for (int f = 0; f < m.frame_count(); ++f) m.frame(f)[s.channels(head).first + 2] -= 0.25;
  const std::string written = format_amc(m, s);
  EXPECT_EQ(differing_lines(c.text, written), m.frame_count());
  EXPECT_TRUE(consumed(amc_file_content(m, s)) == written);
  const AmcFrameLines extra = [](int f, std::string_view eol, std::string& out) {
    out.append("extra ").append(std::to_string(f)).append(eol);
  };
  std::string generated;
  std::vector<std::string_view> pieces;
  format_amc_pieces(m, s, generated, pieces, extra);
  std::string whole;
  for (std::string_view p : pieces) whole.append(p);
  EXPECT_EQ(split_lines(whole).size(), split_lines(written).size() + 3 * 3261);
  EXPECT_TRUE(consumed(amc_file_content(m, s, extra)) == whole);

  GazeTrack track;
  track.resize(m.frame_count());
  GazeFrame g;
  for (int f = 0; f < m.frame_count(); ++f) {
    g.head_yaw = 0.001 * f;
    g.eye_yaw[0] = -0.0001 * f;
    g.target = f % 2;
    g.state = f % 3 ? GazeState::fixated : GazeState::idle;
    track.set(f, g);
  }
  const std::vector<std::string> names = {"ball", "bee"};
  const std::string csv = format_eye_csv(track, m.frame_numbers, names, true);
  EXPECT_EQ(split_lines(csv).size(), 1u + 3u * 3261u);
  EXPECT_TRUE(consumed(eye_csv_content(track, m.frame_numbers, names, true)) == csv);
}

}  // namespace
}  // namespace glance
