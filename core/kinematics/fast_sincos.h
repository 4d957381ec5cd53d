#pragma once
// sin and cos together, branch-free, accurate to a few ulp for |x| < 1e5 rad: the angles of
// motion files. Several times faster than two libm calls, and inlined into the FK loop.

#include <bit>
#include <cmath>
#include <cstdint>

namespace glance {

// The branch-free core, valid for |x| < 1e5. Quadrant selection and sign flips are done on
// the bits with 64-bit integer and/or/xor (no conversions, no branches), so loops over it
// vectorise even on baseline SSE2.
inline void fast_sincos_small(double x, double& s, double& c) {
  // x = k * pi/2 + r, |r| <= pi/4, with pi/2 split in three parts (Cody-Waite).
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kP1 = 1.5707963267341256e+00;
  constexpr double kP2 = 6.07710050630396597660e-11;
  constexpr double kP3 = 2.02226624879595063154e-21;
  // Round to nearest by the 1.5 * 2^52 trick: no SSE4.1 round instruction, no libm call.
  constexpr double kRound = 6755399441055744.0;
  double t = x * kTwoOverPi + kRound;
  std::uint64_t q = std::bit_cast<std::uint64_t>(t);  // k mod 4 sits in the low bits
  double k = t - kRound;
  double r = ((x - k * kP1) - k * kP2) - k * kP3;
  double r2 = r * r;
  // Taylor series to r^17 / r^16: error below 1e-17 on [-pi/4, pi/4].
  double sp = -1.0 / 355687428096000.0;
  sp = sp * r2 + 1.0 / 1307674368000.0;
  sp = sp * r2 - 1.0 / 6227020800.0;
  sp = sp * r2 + 1.0 / 39916800.0;
  sp = sp * r2 - 1.0 / 362880.0;
  sp = sp * r2 + 1.0 / 5040.0;
  sp = sp * r2 - 1.0 / 120.0;
  sp = sp * r2 + 1.0 / 6.0;
  double sr = r - r * r2 * sp;
  double cp = 1.0 / 20922789888000.0;
  cp = cp * r2 - 1.0 / 87178291200.0;
  cp = cp * r2 + 1.0 / 479001600.0;
  cp = cp * r2 - 1.0 / 3628800.0;
  cp = cp * r2 + 1.0 / 40320.0;
  cp = cp * r2 - 1.0 / 720.0;
  cp = cp * r2 + 1.0 / 24.0;
  cp = cp * r2 - 0.5;
  double cr = 1.0 + r2 * cp;
  // Quadrant q rotates (sin, cos) by q * 90 degrees: odd q swaps them, then sin is negated
  // for q = 2, 3 and cos for q = 1, 2.
  std::uint64_t swap = 0 - (q & 1);
  std::uint64_t sb = std::bit_cast<std::uint64_t>(sr), cb = std::bit_cast<std::uint64_t>(cr);
  std::uint64_t s0 = (cb & swap) | (sb & ~swap);
  std::uint64_t c0 = (sb & swap) | (cb & ~swap);
  s = std::bit_cast<double>(s0 ^ ((q & 2) << 62));
  c = std::bit_cast<double>(c0 ^ (((q + 1) & 2) << 62));
}

inline void fast_sincos(double x, double& s, double& c) {
  if (!(std::fabs(x) < 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  fast_sincos_small(x, s, c);
}

// sin and cos of `scale * x[i]` for n values; values outside the fast range are recomputed
// with libm afterwards, so every result is accurate.
inline void fast_sincos_batch(const double* x, double scale, int n, double* s, double* c) {
  for (int i = 0; i < n; ++i) fast_sincos_small(x[i] * scale, s[i], c[i]);
  for (int i = 0; i < n; ++i) {
    double a = x[i] * scale;
    if (!(std::fabs(a) < 1e5)) {
      s[i] = std::sin(a);
      c[i] = std::cos(a);
    }
  }
}

}  // namespace glance
