// The writers' shortest number text: format_shortest() must write, for every double, the very
// bytes std::to_chars writes (the AMC, BVH and environment files stay byte for byte what they
// were), and what it writes must read back as the same double.

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/number_format.h"

namespace glance {
namespace {

std::string with_to_chars(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string with_format_shortest(double v) {
  // Room beyond what it may use, filled, to see that it writes no further.
  char buf[kShortestDoubleChars + 8];
  std::fill(std::begin(buf), std::end(buf), '#');
  char* end = format_shortest(buf, v);
  for (char* p = buf + kShortestDoubleChars; p < std::end(buf); ++p) EXPECT_EQ(*p, '#');
  return std::string(buf, end);
}

// Compares every value; returns how many differed (the first few are reported).
int count_differences(const std::vector<double>& values) {
  int differ = 0;
  for (double v : values) {
    const std::string want = with_to_chars(v), got = with_format_shortest(v);
    if (want != got && ++differ <= 5)
      ADD_FAILURE() << std::hexfloat << v << ": to_chars '" << want << "', format_shortest '" << got
                    << "'";
  }
  return differ;
}

TEST(NumberFormat, HandPickedValuesAsToCharsWritesThem) {
  // Written out by hand: the shortest digits, and fixed unless scientific is shorter (a tie
  // stays fixed: 0.001 and 1e-03 are both five characters).
  const std::pair<double, const char*> cases[] = {
      {0.1, "0.1"},        {-12.5, "-12.5"},     {1.0 / 3.0, "0.3333333333333333"},
      {0.001, "0.001"},    {0.0001, "1e-04"},    {10000.0, "10000"},
      {100000.0, "1e+05"}, {123456.0, "123456"}, {1234500000.0, "1234500000"},
      {-0.5, "-0.5"},      {2.5e-11, "2.5e-11"}, {90.00000000000001, "90.00000000000001"},
      {0.0, "0"},          {-0.0, "-0"},         {1e300, "1e+300"},
      {5e-324, "5e-324"}};
  for (const auto& [v, text] : cases) EXPECT_EQ(with_format_shortest(v), text) << text;
}

TEST(NumberFormat, EveryKindOfValueIsWrittenAsToCharsWritesIt) {
  std::mt19937_64 rng(11);
  std::vector<double> values;
  // Any bits at all (most of them outside the fast path's range).
  for (int i = 0; i < 200000; ++i) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isnan(v)) values.push_back(v);
  }
  // Uniform in the bits over the fast path's range and a little beyond it on both sides.
  for (int i = 0; i < 600000; ++i) {
    const std::uint64_t exponent = 1023 - 42 + rng() % 99;
    std::uint64_t bits = (exponent << 52) | (rng() & ((std::uint64_t{1} << 52) - 1));
    if (rng() & 1) bits |= std::uint64_t{1} << 63;
    values.push_back(std::bit_cast<double>(bits));
  }
  // What motion files hold: angles in degrees and positions, as computed.
  std::uniform_real_distribution<double> angle(-180.0, 180.0), small(-1e-3, 1e-3);
  for (int i = 0; i < 200000; ++i) values.push_back(angle(rng)), values.push_back(small(rng));
  // Short decimals (few digits, where fixed and scientific are close in length), integers
  // and their multiples of powers of ten.
  for (int i = 0; i < 200000; ++i) {
    const double m = static_cast<double>(static_cast<long long>(rng() % 2000001) - 1000000);
    values.push_back(m / std::pow(10.0, static_cast<double>(rng() % 17)));
    values.push_back(m * std::pow(10.0, static_cast<double>(rng() % 12)));
  }
  // Powers of two (the value whose lower neighbour is nearer) and the values next to them.
  for (int e = -90; e <= 60; ++e)
    for (int d = -3; d <= 3; ++d)
      values.push_back(std::bit_cast<double>(std::bit_cast<std::uint64_t>(std::ldexp(1.0, e)) +
                                             static_cast<std::uint64_t>(d)));
  // The special ones.
  const double inf = std::numeric_limits<double>::infinity();
  for (double v : {0.0, -0.0, inf, -inf, std::numeric_limits<double>::denorm_min(),
                   std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::lowest(), 4503599627370496.0, 4503599627370495.0})
    values.push_back(v);
  EXPECT_EQ(count_differences(values), 0);
}

TEST(NumberFormat, WhatIsWrittenReadsBackAsTheSameDouble) {
  std::mt19937_64 rng(12);
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t exponent = 1023 - 40 + rng() % 95;
    const double v =
        std::bit_cast<double>((exponent << 52) | (rng() & ((std::uint64_t{1} << 52) - 1)));
    char buf[kShortestDoubleChars];
    char* end = format_shortest(buf, v);
    double back = 0.0;
    const auto r = std::from_chars(buf, end, back);
    ASSERT_EQ(r.ptr, end);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v));
    ++checked;
  }
  EXPECT_EQ(checked, 200000);
}

}  // namespace
}  // namespace glance
