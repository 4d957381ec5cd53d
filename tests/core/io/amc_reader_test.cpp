// The AMC reader against an independent reading of the same text: every real clip, and the
// same clips laid out in every way the format allows (tabs, runs of spaces, CRLF, trailing
// blanks, comments, bones out of their usual order, numbers with a sign, leading zeros,
// exponents or long digit runs, no final line ending). The reader takes its usual lines
// straight from the text and every other one the general way; both must give every value bit
// for bit and every line where it is, and a broken value must be reported on its own line.

#include <gtest/gtest.h>

#include <charconv>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/file_io.h"
#include "tests/core/support/clip_text_test.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

bool is_blank_char(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank_char(line[i])) ++i;
    std::size_t b = i;
    while (i < line.size() && !is_blank_char(line[i])) ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
  return out;
}

// Reads `text` the plain way (std::from_chars, correctly rounded) and compares every bone
// value and line offset with `m`. Returns the number of values compared.
long check_against_independent_reading(const std::string& text, const Skeleton& s,
                                       const Motion& m) {
  long compared = 0;
  int frame = -1;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t nl = text.find('\n', begin);
    if (nl == std::string::npos) nl = text.size();
    const std::string_view line(text.data() + begin, nl - begin);
    const auto tok = tokens_of(line);
    if (!tok.empty() && tok[0][0] != '#' && tok[0][0] != ':') {
      if (tok[0].find_first_not_of("0123456789") == std::string_view::npos) {
        ++frame;
      } else {
        int bone = -1;
        for (int b = 0; b < s.bone_count(); ++b)
          if (s.name(b) == tok[0]) bone = b;
        EXPECT_GE(bone, 0) << tok[0];
        if (bone < 0) return compared;
        const BoneChannels& ch = s.channels(bone);
        const int given = static_cast<int>(tok.size()) - 1;
        // :FORCE-ALL-JOINTS-BE-3DOF pads a bone's values with zeros to three.
        EXPECT_TRUE(given == ch.count || (m.force_3dof && ch.count < 3 && given == 3)) << line;
        EXPECT_EQ(m.bone_line[static_cast<std::size_t>(frame) * m.line_stride + bone], begin)
            << "frame " << frame << " " << tok[0];
        for (int k = 0; k < ch.count && k + 1 < static_cast<int>(tok.size()); ++k) {
          std::string_view t = tok[k + 1];
          if (t[0] == '+') t.remove_prefix(1);
          double want = 0.0;
          auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), want);
          EXPECT_TRUE(ec == std::errc() && p == t.data() + t.size()) << t;
          const double got = m.frame(frame)[ch.first + k];
          if (std::memcmp(&got, &want, sizeof got) != 0) {
            ADD_FAILURE() << "frame " << frame << " " << tok[0] << " value " << k << ": '"
                          << tok[k + 1] << "' read as " << got;
            return compared;
          }
          ++compared;
        }
      }
    }
    begin = nl + 1;
  }
  EXPECT_EQ(frame + 1, m.frame_count());
  return compared;
}

// The same number written another way: the same decimal value, so the same double.
std::string rewritten_number(std::string_view t, std::mt19937& rng) {
  std::string sign, digits(t);
  if (!digits.empty() && (digits[0] == '-' || digits[0] == '+')) {
    sign = digits.substr(0, 1);
    digits.erase(0, 1);
  }
  const bool plain = digits.find_first_of("eE") == std::string::npos;
  const std::size_t dot = digits.find('.');
  switch (rng() % 7) {
    case 0:  // a plus sign
      return sign.empty() ? "+" + digits : sign + digits;
    case 1:  // leading zeros
      return sign + std::string(1 + rng() % 9, '0') + digits;
    case 2:  // trailing zeros: 8 or more fraction digits, past the eight-digit word
      if (!plain) return std::string(t);
      return sign + digits + (dot == std::string::npos ? "." : "") +
             std::string(1 + rng() % 12, '0');
    case 3: {  // an exponent: the point moved one to three places left
      if (!plain || dot == std::string::npos || dot == 0) return std::string(t);
      const std::size_t shift = 1 + rng() % 3;
      if (shift > dot) return std::string(t);
      std::string moved = digits.substr(0, dot - shift) + "." + digits.substr(dot - shift, shift) +
                          digits.substr(dot + 1);
      return sign + moved + (rng() % 2 ? "e" : "E") + (rng() % 2 ? "+" : "") +
             std::to_string(shift);
    }
    case 4:  // no point: the digits and a negative exponent
      if (!plain || dot == std::string::npos) return std::string(t);
      return sign + digits.substr(0, dot) + digits.substr(dot + 1) + "e-" +
             std::to_string(digits.size() - dot - 1);
    case 5:  // "0.5" as ".5"
      if (digits.rfind("0.", 0) == 0) return sign + digits.substr(1);
      return std::string(t);
    default:
      return std::string(t);
  }
}

// `text` with a share of its lines laid out otherwise, every value kept.
std::string relaid(const std::string& text, unsigned seed) {
  std::mt19937 rng(seed);
  std::string out;
  std::size_t begin = 0;
  std::string prev_bone_line;
  while (begin < text.size()) {
    std::size_t nl = text.find('\n', begin);
    const bool has_newline = nl != std::string::npos;
    if (!has_newline) nl = text.size();
    std::string line = text.substr(begin, nl - begin);
    std::string ending = has_newline ? "\n" : "";
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
      ending = "\r" + ending;
    }
    begin = nl + 1;
    const auto tok = tokens_of(line);
    const bool bone_line = !tok.empty() && std::isalpha(static_cast<unsigned char>(tok[0][0]));
    if (!bone_line || rng() % 3 != 0) {
      out += line + ending;
      continue;
    }
    std::string made(tok[0]);
    for (std::size_t k = 1; k < tok.size(); ++k) {
      static const char* const gaps[] = {" ", "  ", "\t", " \t ", "   "};
      made += rng() % 3 ? " " : gaps[rng() % 5];
      made += rng() % 2 ? rewritten_number(tok[k], rng) : std::string(tok[k]);
    }
    switch (rng() % 8) {
      case 0:
        made += rng() % 2 ? " " : "\t ";
        break;
      case 1:
        if (!ending.empty()) ending = "\r\n";
        break;
      case 2:
        out += rng() % 2 ? "# a comment between bone lines\n" : "\n";
        break;
      default:
        break;
    }
    out += made + ending;
  }
  return out;
}

using AmcReader = test::ClipTextTest;

TEST_P(AmcReader, EveryValueAndLineIsWhereAnIndependentReadingPutsIt) {
  auto m = parse_amc(text_, skeleton_, GetParam().amc);
  ASSERT_TRUE(m) << m.error().str();
  EXPECT_EQ(m->frame_count(), GetParam().frames);
  // Every channel of every frame (a bone missing from a frame has nothing to compare).
  EXPECT_GT(check_against_independent_reading(text_, skeleton_, *m),
            static_cast<long>(skeleton_.channel_count() - 6) * GetParam().frames);
}

TEST_P(AmcReader, EveryLayoutTheFormatAllowsReadsTheSameValues) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    std::string text = relaid(text_, seed);
    if (seed % 2 == 0)  // no line ending after the last line
      while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    auto m = parse_amc(text, skeleton_, GetParam().amc);
    ASSERT_TRUE(m) << "seed " << seed << ": " << m.error().str();
    EXPECT_EQ(m->frame_count(), GetParam().frames);
    check_against_independent_reading(text, skeleton_, *m);
    if (HasFailure()) FAIL() << "seed " << seed;
  }
}

TEST_P(AmcReader, BonesOutOfTheirUsualOrderReadTheSameValues) {
  // Every 5th frame lists its bones in reverse: the reader's guess of the next bone misses.
  std::vector<std::string> lines;
  for (std::size_t b = 0; b < text_.size();) {
    std::size_t nl = text_.find('\n', b);
    if (nl == std::string::npos) nl = text_.size() - 1;
    lines.push_back(text_.substr(b, nl + 1 - b));
    b = nl + 1;
  }
  std::string text;
  int frame = 0;
  for (std::size_t i = 0; i < lines.size();) {
    const auto tok = tokens_of(lines[i]);
    const bool number = !tok.empty() && std::isdigit(static_cast<unsigned char>(tok[0][0]));
    text += lines[i++];
    if (!number) continue;
    std::size_t j = i;
    while (j < lines.size() && !tokens_of(lines[j]).empty() &&
           std::isalpha(static_cast<unsigned char>(tokens_of(lines[j])[0][0])))
      ++j;
    if (++frame % 5 == 0)
      for (std::size_t k = j; k > i; --k) text += lines[k - 1];
    else
      for (std::size_t k = i; k < j; ++k) text += lines[k];
    i = j;
  }
  auto m = parse_amc(text, skeleton_, GetParam().amc);
  ASSERT_TRUE(m) << m.error().str();
  EXPECT_EQ(m->frame_count(), GetParam().frames);
  check_against_independent_reading(text, skeleton_, *m);
}

TEST_P(AmcReader, ABrokenValueIsReportedOnItsOwnLine) {
  // Bone lines across the clip, each broken once: a bad number, one value too few or too many.
  std::vector<std::size_t> starts;  // of the bone lines with values
  std::vector<int> numbers;         // their line numbers
  int line = 1;
  for (std::size_t b = 0; b < text_.size(); ++line) {
    std::size_t nl = text_.find('\n', b);
    if (nl == std::string::npos) nl = text_.size();
    const auto tok = tokens_of(std::string_view(text_).substr(b, nl - b));
    if (tok.size() > 1 && std::isalpha(static_cast<unsigned char>(tok[0][0]))) {
      starts.push_back(b);
      numbers.push_back(line);
    }
    b = nl + 1;
  }
  ASSERT_GT(starts.size(), 100u);
  const char* const bad[] = {"1.2.3", "1e", "--1", "0x1", "1,5", "nan", "1e5000", "12a", "."};
  for (int round = 0; round < 24; ++round) {
    const std::size_t pick = (starts.size() - 1) * static_cast<std::size_t>(round) / 23;
    const std::size_t b = starts[pick];
    const std::size_t e = text_.find('\n', b);
    std::string line_text = text_.substr(b, e - b);
    const std::size_t space = line_text.find(' ');
    const std::size_t next = line_text.find(' ', space + 1);
    std::string broken;
    const char* expected;
    const bool crlf = line_text.back() == '\r';
    if (crlf) line_text.pop_back();
    if (round % 3 == 0) {  // too many values (two: one more may be :FORCE-ALL-JOINTS padding)
      broken = line_text + " 1.5 1.5";
      expected = "value(s), expected";
    } else if (round % 3 == 1 && next != std::string::npos) {  // the first value replaced
      broken = line_text.substr(0, space + 1) + bad[round % 9] + line_text.substr(next);
      expected = "bad value";
    } else {  // values dropped from the end until the count is not one the bone takes
      const int count = skeleton_.channels(skeleton_.find(tokens_of(line_text)[0])).count;
      const bool padded = text_.find(":FORCE-ALL-JOINTS-BE-3DOF") != std::string::npos;
      broken = line_text;
      int given;
      do {
        broken = broken.substr(0, broken.find_last_of(" \t"));
        given = static_cast<int>(tokens_of(broken).size()) - 1;
      } while (given == count || (padded && count < 3 && given == 3));
      expected = "value(s), expected";
    }
    if (crlf) broken += '\r';
    std::string text = text_.substr(0, b) + broken + text_.substr(e);
    auto m = parse_amc(text, skeleton_, "broken.amc");
    ASSERT_FALSE(m) << "round " << round << ": " << broken;
    EXPECT_EQ(m.error().line, numbers[pick]) << m.error().str();
    EXPECT_NE(m.error().message.find(expected), std::string::npos) << m.error().str();
  }
}

INSTANTIATE_TEST_SUITE_P(AllClips, AmcReader, ::testing::ValuesIn(test::shared_clips()),
                         test::ClipTestName());

}  // namespace
}  // namespace glance
