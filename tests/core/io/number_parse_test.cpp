// The motion files' number parsing: the one-pass path the AMC reader takes for plain numbers
// gives exactly what the token parser gives, and refuses (moving nothing) what it does not
// handle, so the reader falls back with the same result and the same messages.

#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/io/number_parse.h"

namespace glance {
namespace {

TEST(NumberParse, PlainNumbersParseInOnePassExactly) {
  struct Case {
    const char* text;
    double value;
    std::size_t used;  // characters consumed
  };
  const Case cases[] = {{"-12.3456 7", -12.3456, 8},
                        {"0", 0.0, 1},
                        {"+3.5\t", 3.5, 4},
                        {"7.6e-16 ", 7.6e-16, 7},
                        {"5.", 5.0, 2},
                        {".25\r", 0.25, 3},
                        {"1E5", 1e5, 3},
                        {"-0.000", -0.0, 6},
                        {"123456789012345", 123456789012345.0, 15}};
  for (const Case& c : cases) {
    const char* p = c.text;
    double v = 1.0;
    ASSERT_TRUE(parse_plain_double(p, c.text + std::strlen(c.text), v)) << c.text;
    EXPECT_EQ(v, c.value) << c.text;
    EXPECT_EQ(std::signbit(v), std::signbit(c.value)) << c.text;
    EXPECT_EQ(static_cast<std::size_t>(p - c.text), c.used) << c.text;
  }
  // Not plain: too many digits, a far exponent, junk after it, nothing: false, nothing moved.
  for (const char* text :
       {"1234567890123456", "1e23", "1.5x", "nan", "inf", "-", ".", "1e", "1,5", "", "2.5\f"}) {
    const char* p = text;
    double v = 7.0;
    EXPECT_FALSE(parse_plain_double(p, text + std::strlen(text), v)) << text;
    EXPECT_EQ(p, text) << text;
    EXPECT_EQ(v, 7.0) << text;
  }
}

TEST(NumberParse, OnePassAgreesWithTheTokenParserOnRandomNumbers) {
  std::mt19937_64 rng(42);
  const char alphabet[] = "0123456789.-+eE";
  int plain = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string t;
    const int len = 1 + static_cast<int>(rng() % 14);
    // Mostly well-formed numbers (sign, digits, point, digits, maybe an exponent), some junk.
    if (rng() % 4) {
      if (rng() % 2) t += "-";
      for (int d = static_cast<int>(rng() % 9); d > 0; --d) t += char('0' + rng() % 10);
      if (rng() % 3) t += ".";
      for (int d = static_cast<int>(rng() % 9); d > 0; --d) t += char('0' + rng() % 10);
      if (rng() % 5 == 0) t += "e" + std::to_string(static_cast<int>(rng() % 60) - 30);
    } else {
      for (int k = 0; k < len; ++k) t += alphabet[rng() % (sizeof alphabet - 1)];
    }
    double slow = 0.0;
    const bool ok = parse_double(t, slow);
    const char* p = t.data();
    double fast = 0.0;
    if (parse_plain_double(p, t.data() + t.size(), fast)) {
      ++plain;
      ASSERT_TRUE(ok) << t;
      ASSERT_EQ(p, t.data() + t.size()) << t;
      ASSERT_EQ(std::memcmp(&fast, &slow, sizeof fast), 0) << t;  // bit for bit, -0 too
    }
  }
  EXPECT_GT(plain, 100000);  // the one-pass path is the common one
}

// The eight-digits-at-a-time reading inside a text accepts exactly the tokens the one-pass
// path accepts, ending at a space, tab, CR or LF, with the same bits, whether the text goes on
// for a long way after the number or ends right after it (where it reads a byte at a time).
TEST(NumberParse, InTextAgreesWithTheOnePassPathOnRandomNumbers) {
  std::mt19937_64 rng(7);
  const char alphabet[] = "0123456789.-+eE";
  const char ends[] = {' ', '\t', '\r', '\n'};
  int accepted = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string t;
    if (rng() % 4) {
      if (rng() % 2) t += rng() % 4 ? "-" : "+";
      for (int d = static_cast<int>(rng() % 10); d > 0; --d) t += char('0' + rng() % 10);
      if (rng() % 3) t += ".";
      for (int d = static_cast<int>(rng() % 10); d > 0; --d) t += char('0' + rng() % 10);
      if (rng() % 5 == 0)
        t += (rng() % 2 ? "e" : "E") + std::to_string(static_cast<int>(rng() % 60) - 30);
    } else {
      for (int k = 1 + static_cast<int>(rng() % 14); k > 0; --k)
        t += alphabet[rng() % (sizeof alphabet - 1)];
    }
    double want = 0.0;
    const char* w = t.data();
    const bool plain = parse_plain_double(w, t.data() + t.size(), want) && w == t.data() + t.size();
    const char end = ends[rng() % 4];
    for (const std::size_t after : {std::size_t{40}, std::size_t{1}}) {
      const std::string text = t + end + std::string(after - 1, rng() % 2 ? '7' : ' ');
      const char* p = text.data();
      double got = -1.0;
      const bool ok = parse_plain_double_in_text(p, text.data() + text.size(), got);
      ASSERT_EQ(ok, plain) << t << " followed by " << after;
      if (ok) {
        ++accepted;
        ASSERT_EQ(p, text.data() + t.size()) << t;
        ASSERT_EQ(std::memcmp(&got, &want, sizeof got), 0) << t;  // bit for bit, -0 too
      } else {
        ASSERT_EQ(p, text.data()) << t;
      }
    }
  }
  EXPECT_GT(accepted, 150000);
}

}  // namespace
}  // namespace glance
