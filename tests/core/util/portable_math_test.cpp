// The portable functions against glibc's: within a few ulp over the ranges the models use and
// far beyond, the special values of IEEE 754, and the same bits as hand-checked identities.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "core/util/portable_math.h"

namespace glance {
namespace {

// The distance in units in the last place between two finite doubles of the same sign.
double ulps(double a, double b) {
  if (a == b) return 0.0;
  const auto order = [](double v) {
    const std::int64_t i = std::bit_cast<std::int64_t>(v);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  return std::fabs(static_cast<double>(order(a) - order(b)));
}

template <class F, class G>
double worst_ulps(F ours, G libm, double lo, double hi, int n = 200000) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(lo, hi);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = u(rng);
    const double want = libm(x);
    if (std::fabs(want) < 1e-300) continue;  // near a zero ulps say nothing
    worst = std::max(worst, ulps(ours(x), want));
  }
  return worst;
}

TEST(PortableMath, WithinAFewUlpOfLibm) {
  using namespace pmath;
  EXPECT_LE(worst_ulps([](double x) { return pmath::sin(x); }, [](double x) { return std::sin(x); },
                       -10.0, 10.0),
            2.0);
  EXPECT_LE(worst_ulps([](double x) { return pmath::cos(x); }, [](double x) { return std::cos(x); },
                       -1e4, 1e4),
            2.0);
  EXPECT_LE(worst_ulps([](double x) { return pmath::tan(x); }, [](double x) { return std::tan(x); },
                       -1.5, 1.5),
            4.0);
  EXPECT_LE(worst_ulps([](double x) { return pmath::atan(x); },
                       [](double x) { return std::atan(x); }, -50.0, 50.0),
            2.0);
  EXPECT_LE(worst_ulps([](double x) { return pmath::atan(x); },
                       [](double x) { return std::atan(x); }, -1e-3, 1e-3),
            2.0);
  EXPECT_LE(worst_ulps([](double x) { return pmath::asin(x); },
                       [](double x) { return std::asin(x); }, -1.0, 1.0),
            3.0);
  EXPECT_LE(worst_ulps([](double x) { return pmath::acos(x); },
                       [](double x) { return std::acos(x); }, -1.0, 1.0),
            3.0);
  EXPECT_LE(worst_ulps([](double x) { return pmath::exp(x); }, [](double x) { return std::exp(x); },
                       -700.0, 700.0),
            2.0);
  EXPECT_LE(worst_ulps([](double x) { return pmath::log(x); }, [](double x) { return std::log(x); },
                       1e-300, 1e300),
            2.0);
  EXPECT_LE(worst_ulps([](double x) { return pmath::log(x); }, [](double x) { return std::log(x); },
                       0.5, 2.0),
            2.0);
  // e^(y ln x) carries ln x's rounding times |y ln x| (here up to 17) into the result: 1e-14
  // relative at worst, far below anything the models show.
  EXPECT_LE(worst_ulps([](double x) { return pmath::pow(x, 3.7); },
                       [](double x) { return std::pow(x, 3.7); }, 0.01, 1.0),
            32.0);
}

TEST(PortableMath, Atan2InEveryQuadrantAndAtTheAxes) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = u(rng), x = u(rng);
    worst = std::max(worst, ulps(pmath::atan2(y, x), std::atan2(y, x)));
  }
  EXPECT_LE(worst, 3.0);
  // Near the largest doubles, where d + c n of the reduction would overflow unscaled.
  const double big = std::numeric_limits<double>::max();
  for (double y : {big, -big / 3, 0x1p1001, 1e300})
    for (double x : {big / 2, -big, 0x1p1002, -3e300})
      EXPECT_LE(ulps(pmath::atan2(y, x), std::atan2(y, x)), 3.0)
          << "atan2(" << y << ", " << x << ")";
  const double inf = std::numeric_limits<double>::infinity();
  for (double y : {0.0, -0.0, 1.0, -1.0, inf, -inf})
    for (double x : {0.0, -0.0, 1.0, -1.0, inf, -inf}) {
      const double want = std::atan2(y, x), got = pmath::atan2(y, x);
      EXPECT_EQ(got, want) << "atan2(" << y << ", " << x << ")";
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << "atan2(" << y << ", " << x << ")";
    }
  EXPECT_TRUE(std::isnan(pmath::atan2(std::nan(""), 1.0)));
}

// The paired atan2 is a speed-up only: it must give atan2()'s bits in both lanes, for every
// magnitude (ratios below and above 1, at the eighths where atan_ratio switches, tiny and
// huge), every sign, and the special inputs that take the scalar path.
TEST(PortableMath, Atan2PairHasTheBitsOfTwoAtan2Calls) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0), exponent(-30.0, 30.0);
  auto draw = [&] { return mantissa(rng) * std::exp2(std::floor(exponent(rng))); };
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  std::vector<double> specials = {0.0,    -0.0,   1.0,    -1.0,  inf,      -inf,    nan,
                                  0.0625, 0.1875, 1e-310, 1e308, 0x1p1000, 0x1p1001};
  for (int k = 0; k <= 8; ++k) specials.push_back((k - 0.5) / 8.0);  // atan_ratio's switch points
  auto same = [](double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
           (std::isnan(a) && std::isnan(b));
  };
  int checked = 0;
  for (int i = 0; i < 400000; ++i) {
    double v[4];
    for (double& x : v) x = (i % 16 == 0) ? specials[rng() % specials.size()] : draw();
    if (i % 3 == 0) v[2] = v[0] * (1.0 + 1e-15), v[3] = v[1];  // neighbours
    double r0, r1;
    pmath::atan2_pair(v[0], v[1], v[2], v[3], r0, r1);
    ASSERT_TRUE(same(r0, pmath::atan2(v[0], v[1]))) << "atan2(" << v[0] << ", " << v[1] << ")";
    ASSERT_TRUE(same(r1, pmath::atan2(v[2], v[3]))) << "atan2(" << v[2] << ", " << v[3] << ")";
    ++checked;
  }
  EXPECT_EQ(checked, 400000);
}

TEST(PortableMath, SpecialValues) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(pmath::exp(0.0), 1.0);
  EXPECT_EQ(pmath::exp(1000.0), inf);
  EXPECT_EQ(pmath::exp(-1000.0), 0.0);
  EXPECT_EQ(pmath::log(1.0), 0.0);
  EXPECT_EQ(pmath::log(0.0), -inf);
  EXPECT_TRUE(std::isnan(pmath::log(-1.0)));
  EXPECT_EQ(pmath::log(inf), inf);
  EXPECT_EQ(pmath::pow(0.0, 2.0), 0.0);
  EXPECT_EQ(pmath::pow(-2.0, 3.0), -8.0);
  EXPECT_EQ(pmath::pow(-2.0, 2.0), 4.0);
  EXPECT_TRUE(std::isnan(pmath::pow(-2.0, 0.5)));
  EXPECT_EQ(pmath::asin(1.0), M_PI / 2.0);
  EXPECT_EQ(pmath::acos(-1.0), M_PI);
  EXPECT_TRUE(std::isnan(pmath::asin(1.5)));
  EXPECT_EQ(pmath::sin(0.0), 0.0);
  EXPECT_EQ(pmath::cos(0.0), 1.0);
  EXPECT_TRUE(std::isnan(pmath::sin(inf)));
  // Far outside the range of angles: still finite, within [-1, 1].
  EXPECT_LE(std::fabs(pmath::sin(1e12)), 1.0);
}

}  // namespace
}  // namespace glance
