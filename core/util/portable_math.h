#pragma once
// sin, cos, tan, atan, atan2, asin, acos, exp, log and pow that give the same bits on every
// x86-64 CPU. glibc picks its own implementations of these at run time (FMA variants where the
// CPU has FMA), and they differ in the last bit now and then: a clip augmented on another CPU
// would differ in a few AMC lines. These are written from the usual reductions and series, use
// only +, -, *, /, sqrt and exact scalings (all correctly rounded by IEEE 754, so the same
// everywhere; the build forbids fusing, -ffp-contract=off), and are accurate to a few ulp.
// Everything the gaze, kinematics and exports compute goes through them (a test checks that
// core/ calls no libm function of this list directly).

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace glance::pmath {

namespace detail {

constexpr double kPiHi = 3.14159265358979311600e+00;  // pi = kPiHi + kPiLo
constexpr double kPiLo = 1.22464679914735317720e-16;
constexpr double kPio2Hi = 1.57079632679489655800e+00;  // pi/2 = kPio2Hi + kPio2Lo
constexpr double kPio2Lo = 6.12323399573676588613e-17;
constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2; k * kLn2Hi is exact for |k| < 2^11
constexpr double kLn2Lo = 1.90821492927058770002e-10;
constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer

// sin and cos of x for |x| < 1.6e6 (k < 2^20, so that k times each 33-bit part of pi/2 is
// exact): the reduction x = k pi/2 + r, |r| <= pi/4 (pi/2 in three
// parts, Cody-Waite; k rounded by the 1.5 * 2^52 trick, no libm call), then fdlibm's minimax
// polynomials (k_sin.c, k_cos.c: sin to r^13, cos to r^14, each within 2^-58 of the function on
// [-pi/4, pi/4]) in r^2, by Estrin's scheme (pairs of terms, then pairs of pairs: two dependent
// multiply-adds fewer than Horner's, four and five for sin and cos), then the quadrant. Against
// Taylor series to r^17 and r^16 by Horner, which this used before, four multiply-adds fewer, a
// shorter chain and the same accuracy: on 10 M values of [-pi/4, pi/4] the worst error is 0.77 ulp
// for sin and 1.13 for cos (Taylor: 0.75 and 1.13).
inline void sincos_reduced(double x, double& s, double& c) {
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kP1 = 1.5707963267341256e+00;
  constexpr double kP2 = 6.07710050630396597660e-11;
  constexpr double kP3 = 2.02226624879595063154e-21;
  const double t = x * kTwoOverPi + kRound;
  const std::uint64_t q = std::bit_cast<std::uint64_t>(t);  // k mod 4 in the low bits
  const double k = t - kRound;
  const double r = ((x - k * kP1) - k * kP2) - k * kP3;
  const double r2 = r * r;
  const double r4 = r2 * r2;
  const double sp = (-1.66666666666666324348e-01 + r2 * 8.33333333332248946124e-03) +
                    r4 * ((-1.98412698298579493134e-04 + r2 * 2.75573137070700676789e-06) +
                          r4 * (-2.50507602534068634195e-08 + r2 * 1.58969099521155010221e-10));
  const double sr = r + r * r2 * sp;
  const double cq = (4.16666666666666019037e-02 + r2 * -1.38888888888741095749e-03) +
                    r4 * ((2.48015872894767294178e-05 + r2 * -2.75573143513906633035e-07) +
                          r4 * (2.08757232129817482790e-09 + r2 * -1.13596475577881948265e-11));
  const double cr = 1.0 + r2 * (-0.5 + r2 * cq);
  // Quadrant q rotates (sin, cos) by q * 90 degrees: odd q swaps them, then sin is negated
  // for q = 2, 3 and cos for q = 1, 2. Done on the bits (no branches, no conversions), so
  // that loops over it vectorise even on baseline SSE2.
  const std::uint64_t swap = 0 - (q & 1);
  const std::uint64_t sb = std::bit_cast<std::uint64_t>(sr), cb = std::bit_cast<std::uint64_t>(cr);
  const std::uint64_t s0 = (cb & swap) | (sb & ~swap);
  const std::uint64_t c0 = (sb & swap) | (cb & ~swap);
  s = std::bit_cast<double>(s0 ^ ((q & 2) << 62));
  c = std::bit_cast<double>(c0 ^ (((q + 1) & 2) << 62));
}

// atan(k/8) for k = 0..8, each as hi + lo (hi the nearest double, lo the rest).
constexpr double kAtanEighth[9][2] = {
    {0.0, 0.0},
    {0.12435499454676144, -3.1253241424539383e-18},
    {0.24497866312686414, 1.0698755618734451e-17},
    {0.35877067027057225, -2.4623815582638635e-17},
    {0.4636476090008061, 2.2698777452961687e-17},
    {0.5585993153435624, -5.4556305485916264e-18},
    {0.6435011087932844, 1.5834785051444286e-17},
    {0.7188299996216245, -2.1478388444456983e-17},
    {0.7853981633974483, 3.061616997868383e-17},
};

// atan(n / d) for 0 <= n <= d, d finite and positive, with d + n finite: atan(n/d) = atan(c) +
// atan(t), c = k/8 the nearest eighth of n/d and t = (n - c d) / (d + c n), |t| <= 1/16, by the
// series of atan(t) to t^13. t comes straight from n and d, one division fewer than forming
// (u - c) / (1 + u c) from u = n/d (two fewer for a ratio above one, which took 1/a too). For
// k = 0, t is n / d exactly.
// atan(t) - t = -t^3 p(t^2) for |t| <= 1/16: p to t^13 by Estrin's scheme (three dependent
// steps, Horner's five), for a double or a vector of them (atan2_pair), with the same
// operations in the same order. The first term left out, t^15 / 15, is below 1e-18 of t
// (0.01 ulp).
template <class T>
inline T atan_series(T t2) {
  const T t4 = t2 * t2;
  return (1.0 / 3.0 - t2 * (1.0 / 5.0)) +
         t4 * ((1.0 / 7.0 - t2 * (1.0 / 9.0)) + t4 * (1.0 / 11.0 - t2 * (1.0 / 13.0)));
}

inline double atan_ratio(double n, double d) {
  const int k = static_cast<int>((n / d) * 8.0 + 0.5);
  const double c = k * 0.125;
  const double t = (n - c * d) / (d + c * n);
  const double t2 = t * t;
  const double p = atan_series(t2);
  return kAtanEighth[k][0] + (kAtanEighth[k][1] + (t - t * t2 * p));
}

// atan(a) for a >= 0 (+inf included).
inline double atan_positive(double a) {
  if (a <= 1.0) return atan_ratio(a, 1.0);
  if (std::isinf(a)) return kPio2Hi + kPio2Lo;
  return (kPio2Hi - atan_ratio(1.0, a)) + kPio2Lo;  // atan(a) = pi/2 - atan(1/a)
}

}  // namespace detail

// sin and cos together. Beyond |x| = 1.6e6 radians (never an angle of a motion file) the
// argument is first reduced by an exact fmod with 2 pi rounded, which keeps the bits the same
// everywhere at the cost of accuracy there.
inline void sincos(double x, double& s, double& c) {
  if (!(std::fabs(x) < 1.6e6)) {
    if (!std::isfinite(x)) {
      s = c = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    x = std::fmod(x, 2.0 * detail::kPiHi);
  }
  detail::sincos_reduced(x, s, c);
}
inline double sin(double x) {
  double s, c;
  sincos(x, s, c);
  return s;
}
inline double cos(double x) {
  double s, c;
  sincos(x, s, c);
  return c;
}
inline double tan(double x) {
  double s, c;
  sincos(x, s, c);
  return s / c;
}

inline double atan(double x) {
  if (std::isnan(x)) return x;
  const double r = detail::atan_positive(std::fabs(x));
  return std::signbit(x) ? -r : r;
}

inline double atan2(double y, double x) {
  using namespace detail;
  if (std::isnan(x) || std::isnan(y)) return x + y;
  if (y == 0.0) return std::signbit(x) ? std::copysign(kPiHi, y) : y;
  if (x == 0.0) return std::copysign(kPio2Hi, y);
  if (std::isinf(x)) {
    if (std::isinf(y)) return std::copysign(std::signbit(x) ? 3.0 * kPiHi / 4.0 : kPiHi / 4.0, y);
    return std::signbit(x) ? std::copysign(kPiHi, y) : std::copysign(0.0, y);
  }
  if (std::isinf(y)) return std::copysign(kPio2Hi, y);
  double n = std::fabs(y), d = std::fabs(x);
  const bool steep = n > d;  // atan(n/d) = pi/2 - atan(d/n)
  if (steep) std::swap(n, d);
  if (d > 0x1p1000) n *= 0x1p-8, d *= 0x1p-8;  // exact, and keeps d + c n finite
  double t = atan_ratio(n, d);
  if (steep) t = (kPio2Hi - t) + kPio2Lo;
  if (std::signbit(x)) t = (kPiHi - t) + kPiLo;
  return std::copysign(t, y);
}

// atan2 of two pairs at once, with the bits of two atan2() calls: every lane goes through the
// same operations in the same order (GCC vector extensions: one SSE2 instruction for both
// lanes, even on baseline x86-64), so independent angles (a yaw and a pitch, two Euler angles)
// cost about one. Special inputs (a NaN, an infinity, a zero, a value beyond 2^1000) take the
// scalar path.
inline void atan2_pair(double y0, double x0, double y1, double x1, double& r0, double& r1) {
  using namespace detail;
  using V = double __attribute__((vector_size(16)));
  using M = long long __attribute__((vector_size(16)));
  const auto ordinary = [](double y, double x) {
    return std::fabs(x) <= 0x1p1000 && std::fabs(y) <= 0x1p1000 && x != 0.0 && y != 0.0;
  };
  if (!ordinary(y0, x0) || !ordinary(y1, x1)) {
    r0 = atan2(y0, x0);
    r1 = atan2(y1, x1);
    return;
  }
  const V y = {y0, y1}, x = {x0, x1};
  const V ay = {std::fabs(y0), std::fabs(y1)}, ax = {std::fabs(x0), std::fabs(x1)};
  const M steep = ay > ax;  // atan(n/d) = pi/2 - atan(d/n)
  const V n = steep ? ax : ay, d = steep ? ay : ax;
  const V k8 = (n / d) * 8.0 + 0.5;
  const int k[2] = {static_cast<int>(k8[0]), static_cast<int>(k8[1])};
  const V c = {k[0] * 0.125, k[1] * 0.125};
  const V t = (n - c * d) / (d + c * n);
  const V t2 = t * t;
  const V p = atan_series(t2);
  const V hi = {kAtanEighth[k[0]][0], kAtanEighth[k[1]][0]};
  const V lo = {kAtanEighth[k[0]][1], kAtanEighth[k[1]][1]};
  V r = hi + (lo + (t - t * t2 * p));
  r = steep ? (kPio2Hi - r) + kPio2Lo : r;
  r = x < 0.0 ? (kPiHi - r) + kPiLo : r;
  r = y < 0.0 ? -r : r;  // copysign: r >= 0 here
  r0 = r[0];
  r1 = r[1];
}

inline double asin(double x) {
  if (!(std::fabs(x) <= 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return atan2(x, std::sqrt((1.0 - x) * (1.0 + x)));
}
inline double acos(double x) {
  if (!(std::fabs(x) <= 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return atan2(std::sqrt((1.0 - x) * (1.0 + x)), x);
}

// e^x: x = k ln 2 + r with |r| <= ln(2)/2, the series of e^r to r^13, times 2^k exactly.
inline double exp(double x) {
  using namespace detail;
  if (std::isnan(x)) return x;
  if (x > 709.782712893384) return std::numeric_limits<double>::infinity();
  if (x < -745.1332191019412) return 0.0;
  const double k = (x * 1.4426950408889634 + kRound) - kRound;
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  double p = 1.0 / 6227020800.0;
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = 1.0 + (r + r * r * p);
  return std::ldexp(p, static_cast<int>(k));
}

// ln x: x = 2^e m with m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s), s = (m - 1) / (m + 1),
// |s| < 0.172, by its series to s^23.
inline double log(double x) {
  using namespace detail;
  if (std::isnan(x) || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return -std::numeric_limits<double>::infinity();
  if (std::isinf(x)) return x;
  int e = 0;
  double m = std::frexp(x, &e);  // exact
  if (m < 0.70710678118654752440) {
    m *= 2.0;
    --e;
  }
  const double f = m - 1.0;  // exact (Sterbenz)
  const double s = f / (2.0 + f);
  const double s2 = s * s;
  double p = 1.0 / 23.0;
  p = p * s2 + 1.0 / 21.0;
  p = p * s2 + 1.0 / 19.0;
  p = p * s2 + 1.0 / 17.0;
  p = p * s2 + 1.0 / 15.0;
  p = p * s2 + 1.0 / 13.0;
  p = p * s2 + 1.0 / 11.0;
  p = p * s2 + 1.0 / 9.0;
  p = p * s2 + 1.0 / 7.0;
  p = p * s2 + 1.0 / 5.0;
  p = p * s2 + 1.0 / 3.0;
  // ln m = f - f^2/2 + ... written as 2s + 2s^3 p, with f - 2s = s f (so that the leading
  // term is f itself and the rounding of s matters less).
  const double lm = f - s * (f - 2.0 * s2 * p);
  const double k = e;
  return k * kLn2Hi + (lm + k * kLn2Lo);
}

// x^y: by squaring for whole |y| <= 64, else as e^(y ln x) (accurate while |y ln x| is
// moderate: the models' uses); x^0 = 1, 1^y = 1, 0^y, and a negative x with an integer y.
inline double pow(double x, double y) {
  if (y == 0.0 || x == 1.0) return 1.0;
  if (std::isnan(x) || std::isnan(y)) return x + y;
  if (x == 0.0) return y > 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  const bool integer = std::nearbyint(y) == y;
  if (integer && std::fabs(y) <= 64.0) {  // by squaring: exact where the result is
    double r = 1.0, b = x;
    for (int n = static_cast<int>(std::fabs(y)); n > 0; n >>= 1, b *= b)
      if (n & 1) r *= b;
    return y < 0.0 ? 1.0 / r : r;
  }
  if (x < 0.0) {
    if (!integer) return std::numeric_limits<double>::quiet_NaN();
    const double r = exp(y * log(-x));
    return std::fmod(std::fabs(y), 2.0) == 1.0 ? -r : r;
  }
  return exp(y * log(x));
}

}  // namespace glance::pmath
