#pragma once
// sin and cos together, branch-free, accurate to a few ulp for |x| < 1e5 rad: the angles of
// motion files. Several times faster than two libm calls, and inlined into the FK loop.

#include <cmath>
#include <cstdint>

#include "core/util/portable_math.h"

namespace glance {

// The branch-free core, valid for |x| < 1e5 (portable_math.h: the same bits on every CPU).
inline void fast_sincos_small(double x, double& s, double& c) {
  pmath::detail::sincos_reduced(x, s, c);
}

inline void fast_sincos(double x, double& s, double& c) {
  if (!(std::fabs(x) < 1e5)) {
    pmath::sincos(x, s, c);
    return;
  }
  fast_sincos_small(x, s, c);
}

// sin and cos of two angles in one vectorised pass (even on baseline SSE2), with the bits of
// two fast_sincos calls: the yaw and pitch of a turn or a direction.
inline void fast_sincos2(double a, double b, double& sa, double& ca, double& sb, double& cb) {
  if (!(std::fabs(a) < 1e5) || !(std::fabs(b) < 1e5)) {
    fast_sincos(a, sa, ca);
    fast_sincos(b, sb, cb);
    return;
  }
  const double x[2] = {a, b};
  double s[2], c[2];
  for (int i = 0; i < 2; ++i) fast_sincos_small(x[i], s[i], c[i]);
  sa = s[0], ca = c[0], sb = s[1], cb = c[1];
}

// sin and cos of `scale * x[i]` for n values; values outside the fast range are recomputed
// afterwards (pmath::sincos).
inline void fast_sincos_batch(const double* x, double scale, int n, double* s, double* c) {
  // Whether any value is out of range is gathered in the vectorised pass (a lane mask), so
  // the usual block takes no per-value branch.
  std::uint64_t out_of_range = 0;
  for (int i = 0; i < n; ++i) {
    const double a = x[i] * scale;
    fast_sincos_small(a, s[i], c[i]);
    out_of_range |= std::fabs(a) < 1e5 ? 0 : 1;
  }
  if (out_of_range == 0) return;
  for (int i = 0; i < n; ++i) {
    double a = x[i] * scale;
    if (!(std::fabs(a) < 1e5)) pmath::sincos(a, s[i], c[i]);
  }
}

}  // namespace glance
