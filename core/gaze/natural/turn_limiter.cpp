#include "core/gaze/natural/turn_limiter.h"

#include <algorithm>
#include <cmath>

namespace glance {

namespace {

// sqrt(x^2 + y^2) for the angles here (no overflow to guard against; std::hypot's care costs
// tens of nanoseconds a call).
inline double norm(double x, double y) { return std::sqrt(x * x + y * y); }

// The highest speed from which braking at `accel`, one step of `dt` at a time, still stops
// within `room`: v dt + v^2 / (2 accel) = room, and never more than the room in one step.
double braking_speed(double room, double accel, double dt) {
  const double h = 0.5 * accel * dt;
  return std::min(-h + std::sqrt(h * h + 2.0 * accel * room), room / dt);
}

// The share of the acceleration that braking for a limit plans with (see step()): under
// 1 / sqrt(2), so that yaw and pitch braking for their limits at once fit the bound together.
constexpr double kLimitBraking = 0.7;

}  // namespace

void TurnLimiter::reset() {
  y_ = p_ = vy_ = vp_ = gy_ = gp_ = 0.0;
  started_ = false;
}

double TurnLimiter::speed() const { return norm(vy_, vp_); }

void TurnLimiter::step(double gy, double gp, double dt, double speed, double accel, double ly,
                       double lp) {
  // The goal's own velocity (zero on the first frame).
  double gvy = 0.0, gvp = 0.0;
  if (started_) gvy = (gy - gy_) / dt, gvp = (gp - gp_) / dt;
  started_ = true;
  gy_ = gy;
  gp_ = gp;
  const double gv = norm(gvy, gvp);
  // A goal velocity that jumps (a discontinuous goal) is not followed through its velocity.
  if (gv > speed) gvy = gvp = 0.0;
  // Where the goal will be after this frame, and how far the turn is from it.
  const double ey = gy + gvy * dt - y_, ep = gp + gvp * dt - p_;
  const double e = norm(ey, ep);
  // The closing speed that can still brake to a stop over the remaining distance at `accel`
  // (time-optimal), without covering more than the distance in one frame.
  double close = 0.0;
  if (e > 0.0) close = std::min(braking_speed(e, accel, dt), speed);
  double wy = gvy + (e > 0.0 ? ey / e * close : 0.0);
  double wp = gvp + (e > 0.0 ? ep / e * close : 0.0);
  // Toward a limit, no faster than it can still brake before it -- at kLimitBraking of the
  // acceleration, so that the other component keeps a share (seven tenths) of it meanwhile:
  // a component braking at the whole acceleration while the other one also changes its speed
  // would be short of it, overshoot the limit, and the clamp would stop the turn dead.
  const double brake = kLimitBraking * accel;
  // Whether speed v (its sign the direction) toward the nearer limit from x can still brake
  // before it at `brake` (true away from it).
  auto can_brake = [&](double v, double x, double limit) {
    if ((v > 0.0) != (x >= 0.0)) return true;  // away from the nearer limit
    const double room = std::max(limit - std::abs(x), 0.0);
    // Far enough (v^2 <= brake room and room >= brake dt^2 imply v <= braking_speed(room)):
    // no need to work the cap out.
    if (v * v <= brake * room && room >= brake * dt * dt && std::abs(v) * dt <= room) return true;
    return std::abs(v) <= braking_speed(room, brake, dt);
  };
  auto toward_limit = [&](double w, double x, double limit) {
    if (can_brake(w, x, limit)) return w;
    const double room = std::max(limit - std::abs(x), 0.0);
    return std::copysign(braking_speed(room, brake, dt), w);
  };
  // The change of speed a component needs this frame to be able to brake before its limit
  // again (0 when it can): a new goal behind it, or the other component, took the
  // acceleration it had planned with.
  auto needed = [&](double v, double x, double limit) {
    if (can_brake(v, x, limit)) return 0.0;
    const double room = std::max(limit - std::abs(x), 0.0);
    return std::copysign(std::abs(v) - braking_speed(room, brake, dt), -v);
  };
  const double ny = needed(vy_, y_, ly), np = needed(vp_, p_, lp);
  wy = toward_limit(wy, y_, ly);
  wp = toward_limit(wp, p_, lp);
  // Accelerate toward the wanted velocity by at most accel * dt. When the two want more than
  // that, what each needs to brake before its limit comes first (a goal overshot is only
  // returned from, a limit overshot is a dead stop at its clamp); then a component that slows
  // down: its stop (a goal, which it closes on at the whole acceleration, or a limit) was
  // planned with the acceleration it needs, and sharing it with the other component speeding
  // up (a pitch starting while the yaw lands on a goal at its limit) would overshoot the stop;
  // else the two share it in proportion to what they want beyond those needs.
  double dy = wy - vy_, dp = wp - vp_;
  const double dv = norm(dy, dp), max_dv = accel * dt;
  if (dv > max_dv) {
    const double nn = norm(ny, np);
    const bool slow_y = dy * vy_ < 0.0, slow_p = dp * vp_ < 0.0;
    if (nn >= max_dv) {
      dy = ny * max_dv / nn, dp = np * max_dv / nn;
    } else if (slow_y != slow_p) {
      double& first = slow_y ? dy : dp;
      double& other = slow_y ? dp : dy;
      const double kept = std::abs(slow_y ? np : ny);  // the other's need
      const double most = std::sqrt(max_dv * max_dv - kept * kept);
      first = std::clamp(first, -most, most);
      const double left = std::sqrt(std::max(max_dv * max_dv - first * first, 0.0));
      other = std::clamp(other, -left, left);
    } else {
      // The largest t with |n + t (d - n)| = max_dv (n its needs, inside the bound).
      const double ey = dy - ny, ep = dp - np;
      const double qa = ey * ey + ep * ep, qb = 2.0 * (ny * ey + np * ep);
      const double qc = nn * nn - max_dv * max_dv;
      const double t =
          qa > 0.0 ? (-qb + std::sqrt(std::max(qb * qb - 4.0 * qa * qc, 0.0))) / (2.0 * qa) : 0.0;
      dy = ny + t * ey, dp = np + t * ep;
    }
  }
  vy_ += dy;
  vp_ += dp;
  const double v = norm(vy_, vp_);
  if (v > speed) vy_ *= speed / v, vp_ *= speed / v;
  y_ += vy_ * dt;
  p_ += vp_ * dt;
  // Settled on a still goal: land exactly (so a return to rest ends at exactly zero).
  if (gvy == 0.0 && gvp == 0.0 && norm(gy - y_, gp - p_) < 1e-9 && norm(vy_, vp_) < 1e-6) {
    y_ = gy, p_ = gp, vy_ = vp_ = 0.0;
  }
}

void TurnLimiter::clamp(double ly, double lp) {
  if (y_ > ly || y_ < -ly) y_ = std::clamp(y_, -ly, ly), vy_ = 0.0;
  if (p_ > lp || p_ < -lp) p_ = std::clamp(p_, -lp, lp), vp_ = 0.0;
}

}  // namespace glance
