#include "core/gaze/dof_rotation.h"
#include "core/util/portable_math.h"

#include <algorithm>
#include <cmath>

namespace glance {

namespace {

// M(row, col) of a column-major glm matrix.
inline double at(const glm::dmat3& m, int row, int col) { return m[col][row]; }

double unwrap_near(double angle, double reference) {
  const double two_pi = 2.0 * M_PI;
  // The usual case, within 0.49 turns, without the division and the libm call (baseline x86-64
  // has no rounding instruction): round() would give a zero of the sign of the difference,
  // and adding it keeps the same bits.
  const double diff = reference - angle;
  if (std::abs(diff) < 0.49 * two_pi) return angle + std::copysign(0.0, diff);
  return angle + two_pi * std::round(diff / two_pi);
}

glm::dmat3 compose(const int* axis, const double* x, int n) {
  glm::dmat3 m(1.0);
  for (int i = 0; i < n; ++i) m = rotation_about_axis(axis[i], x[i]) * m;
  return m;
}

double residual(const glm::dmat3& a, const glm::dmat3& b) {
  double r = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) r += (a[c][k] - b[c][k]) * (a[c][k] - b[c][k]);
  return r;
}

// Damped Gauss-Newton on the Frobenius distance, with a forward-difference Jacobian.
void fit(const int* axis, int n, const glm::dmat3& target, double* x) {
  double lambda = 1e-6;
  double r = residual(compose(axis, x, n), target);
  for (int iter = 0; iter < 50 && r > 1e-24; ++iter) {
    const glm::dmat3 m0 = compose(axis, x, n);
    double J[9][3] = {}, e[9];
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) e[c * 3 + k] = target[c][k] - m0[c][k];
    const double h = 1e-7;
    for (int i = 0; i < n; ++i) {
      double xi[3] = {x[0], x[1], x[2]};
      xi[i] += h;
      const glm::dmat3 mi = compose(axis, xi, n);
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) J[c * 3 + k][i] = (mi[c][k] - m0[c][k]) / h;
    }
    double A[3][3] = {}, g[3] = {};
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j)
        for (int q = 0; q < 9; ++q) A[i][j] += J[q][i] * J[q][j];
      for (int q = 0; q < 9; ++q) g[i] += J[q][i] * e[q];
      A[i][i] += lambda * (1.0 + A[i][i]);
    }
    // Solve A d = g (n <= 3) by Gaussian elimination with partial pivoting.
    double d[3] = {0, 0, 0};
    int piv[3] = {0, 1, 2};
    for (int c = 0; c < n; ++c) {
      int best = c;
      for (int rr = c + 1; rr < n; ++rr)
        if (std::abs(A[piv[rr]][c]) > std::abs(A[piv[best]][c])) best = rr;
      std::swap(piv[c], piv[best]);
      const double p = A[piv[c]][c];
      if (std::abs(p) < 1e-300) return;
      for (int rr = c + 1; rr < n; ++rr) {
        const double f = A[piv[rr]][c] / p;
        for (int k = c; k < n; ++k) A[piv[rr]][k] -= f * A[piv[c]][k];
        g[piv[rr]] -= f * g[piv[c]];
      }
    }
    for (int c = n - 1; c >= 0; --c) {
      double s = g[piv[c]];
      for (int k = c + 1; k < n; ++k) s -= A[piv[c]][k] * d[k];
      d[c] = s / A[piv[c]][c];
    }
    double xn[3] = {x[0], x[1], x[2]};
    for (int i = 0; i < n; ++i) xn[i] += d[i];
    const double rn = residual(compose(axis, xn, n), target);
    if (rn < r) {
      for (int i = 0; i < n; ++i) x[i] = xn[i];
      r = rn;
      lambda = std::max(lambda * 0.1, 1e-12);
    } else {
      lambda *= 10.0;
      if (lambda > 1e6) break;
    }
  }
}

}  // namespace

glm::dmat3 rotation_about_axis(int axis, double angle) {
  const double c = pmath::cos(angle), s = pmath::sin(angle);
  glm::dmat3 m(1.0);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  // Columns i and j span the plane of rotation: e_i -> c e_i + s e_j, e_j -> -s e_i + c e_j.
  m[i][i] = c;
  m[i][j] = s;
  m[j][i] = -s;
  m[j][j] = c;
  return m;
}

bool nearest_euler_angles(int i, int j, const EulerEntries& m, const double old[3], double x[3]) {
  // M = R_k(c) R_j(b) R_i(a), i applied first; s = +1 for a cyclic (i, j, k).
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const double sb = -s * m.ki;
  if (!(std::abs(sb) < 1.0 - 1e-12)) return false;
  const double b = pmath::asin(sb);
  double a, c;  // independent: both in one paired pass
  pmath::atan2_pair(s * m.kj, m.kk, s * m.ji, m.ii, a, c);
  double s1[3] = {unwrap_near(a, old[0]), unwrap_near(b, old[1]), unwrap_near(c, old[2])};
  double d1 = 0;
  for (int q = 0; q < 3; ++q) d1 += (s1[q] - old[q]) * (s1[q] - old[q]);
  // The other solution's first and last angles lie half a turn from these, so it is at least
  // (pi - e0)^2 + (pi - e2)^2 away (e the first solution's distances): when the first is
  // clearly nearer than that, the second need not be worked out (with a margin far above
  // rounding, so the choice is the one the full comparison makes).
  const double g0 = M_PI - std::abs(s1[0] - old[0]), g2 = M_PI - std::abs(s1[2] - old[2]);
  const double* best = s1;
  double s2[3];
  if (!(g0 >= 0.0 && g2 >= 0.0 && d1 < 0.99 * (g0 * g0 + g2 * g2) - 1e-9)) {
    s2[0] = unwrap_near(a + M_PI, old[0]);
    s2[1] = unwrap_near(M_PI - b, old[1]);
    s2[2] = unwrap_near(c + M_PI, old[2]);
    double d2 = 0;
    for (int q = 0; q < 3; ++q) d2 += (s2[q] - old[q]) * (s2[q] - old[q]);
    if (!(d1 <= d2)) best = s2;
  }
  for (int q = 0; q < 3; ++q) x[q] = best[q];
  return true;
}

bool write_bone_rotation(const Skeleton& skeleton, int bone, const glm::dmat3& m,
                         double angle_scale, double* channels) {
  const BoneChannels& bc = skeleton.channels(bone);
  const int n = bc.rot_count;
  if (n == 0) return residual(m, glm::dmat3(1.0)) <= 1e-9;
  int axis[3];
  double old[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    axis[i] = bc.rot_axis[i];
    old[i] = channels[bc.rot_channel[i]] * angle_scale;
  }
  double x[3] = {old[0], old[1], old[2]};
  bool solved = false;
  if (has_distinct_euler_axes(bc)) {
    const int i = axis[0], j = axis[1], k = axis[2];
    solved = nearest_euler_angles(
        i, j, {at(m, k, i), at(m, k, j), at(m, k, k), at(m, j, i), at(m, i, i)}, old, x);
  }
  if (!solved) fit(axis, n, m, x);
  for (int i = 0; i < n; ++i) channels[bc.rot_channel[i]] = x[i] / angle_scale;
  return solved || residual(compose(axis, x, n), m) <= 1e-9;
}

}  // namespace glance
