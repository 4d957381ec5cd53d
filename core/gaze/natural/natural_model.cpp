#include "core/gaze/natural/natural_model.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/gaze/natural/idle_saccade.h"
#include "core/gaze/thesis_model.h"

namespace glance {

namespace {

constexpr double kRad = M_PI / 180.0;
constexpr double kDeg = 180.0 / M_PI;

double unwrap_near(double a, double ref) {
  return a + 2.0 * M_PI * std::round((ref - a) / (2.0 * M_PI));
}

// Yaw (about up, toward left positive) and pitch (up positive) of a local direction.
void yaw_pitch(const HeadFrame& h, const glm::dvec3& d, double& yaw, double& pitch) {
  const double l = glm::dot(d, h.left), u = glm::dot(d, h.up), f = glm::dot(d, h.forward);
  yaw = std::atan2(l, f);
  pitch = std::atan2(u, std::sqrt(l * l + f * f));
}

// The local unit direction of (yaw, pitch).
glm::dvec3 direction(const HeadFrame& h, double yaw, double pitch) {
  const double cp = std::cos(pitch);
  return cp * std::sin(yaw) * h.left + std::sin(pitch) * h.up + cp * std::cos(yaw) * h.forward;
}

double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// Turns unit `from` toward unit `to` by at most `step` radians.
glm::dvec3 rotate_toward(const glm::dvec3& from, const glm::dvec3& to, double step) {
  const glm::dvec3 c = glm::cross(from, to);
  const double s = glm::length(c), cs = glm::dot(from, to);
  const double angle = std::atan2(s, cs);
  if (angle <= step || !(s > 1e-15)) return to;
  const glm::dvec3 axis = c / s;
  return glm::normalize(from * std::cos(step) + glm::cross(axis, from) * std::sin(step));
}

// Scales the change (dy, dp) down to a length of at most `limit`.
void limit_step(double& dy, double& dp, double limit) {
  const double n = std::hypot(dy, dp);
  if (n > limit) {
    const double k = limit / n;
    dy *= k;
    dp *= k;
  }
}

}  // namespace

NaturalSolver::NaturalSolver(const Skeleton& skeleton, const HeadFrame& head,
                             const GazeParams& params, double angle_scale)
    : skeleton_(skeleton),
      head_(head),
      params_(params),
      np_(params.natural),
      attention_(make_natural_attention(params, head.length)),
      chain_(find_neck_chain(skeleton, head, params.natural, angle_scale)),
      angle_scale_(angle_scale),
      dt_(1.0 / params.fps) {
  omr_ = np_.omr * kRad;
  eye_step_ = np_.eye_max_speed * kRad * dt_;
  head_step_ = np_.head_max_speed * kRad * dt_;
  pursuit_step_ = np_.pursuit_max_speed * kRad * dt_;
  catchup_ = np_.catchup_threshold * kRad;
  min_shift_ = np_.min_shift * kRad;
  behind_ = np_.behind_hysteresis * kRad;
  yaw_limit_ = np_.head_yaw_limit * kRad;
  pitch_limit_ = np_.head_pitch_limit * kRad;
  verg_max_ = np_.vergence_max * kRad;
  verg_step_ = np_.vergence_speed * kRad * dt_;
  follow_gain_ = 1.0 - std::exp(-dt_ / np_.head_follow_time);
  pose_.resize(skeleton.bone_count());
  reset();
}

void NaturalSolver::reset() {
  rng_.reseed(static_cast<std::uint64_t>(np_.seed));
  blink_.reset(np_, rng_);
  ior_.clear();
  now_ = 0.0;
  started_ = false;
  target_ = -1;
  since_switch_ = 1e300;
  lost_ = 0.0;
  last_pos_ = glm::dvec3(0.0);
  saccade_ = SaccadePlan{};
  saccade_t_ = 0.0;
  saccade_from_yaw_ = saccade_from_pitch_ = 0.0;
  trajectory_.reset();
  shift_ = ShiftTiming{};
  shift_saccade_ = false;
  align0_yaw_ = align0_pitch_ = align_prev_ = 0.0;
  follow_yaw_ = follow_pitch_ = 0.0;
  head_yaw_ = head_pitch_ = 0.0;
  idle_yaw_ = idle_pitch_ = 0.0;
  idle_next_ = draw_idle_interval(np_, rng_);
  vergence_ = 0.0;
  for (int e = 0; e < 2; ++e) eye_yaw_[e] = eye_pitch_[e] = 0.0;
}

void NaturalSolver::alignment(const glm::dmat3& at, const glm::dvec3& pivot, const glm::dvec3& p,
                              double near_yaw, double& yaw, double& pitch) const {
  thesis_head_angles(head_, at * (p - pivot), yaw, pitch);
  // Next to the reference, but never more than behind_hysteresis past straight behind: a
  // target that keeps going round makes the head change side (through the front) only then.
  yaw = unwrap_near(yaw, near_yaw);
  if (yaw > M_PI + behind_) yaw -= 2.0 * M_PI;
  if (yaw < -M_PI - behind_) yaw += 2.0 * M_PI;
}

void NaturalSolver::start_saccade(const glm::dvec3& gaze_local, const glm::dvec3& goal_local,
                                  bool shift) {
  double y0, p0, y1, p1;
  yaw_pitch(head_, gaze_local, y0, p0);
  yaw_pitch(head_, goal_local, y1, p1);
  // A straight line in (yaw, pitch) without unwrapping passes in front of the body.
  const double amplitude = std::hypot(y1 - y0, p1 - p0) * kDeg;
  if (shift) blink_.gaze_shift(np_, rng_, amplitude);
  saccade_ = plan_saccade(np_, amplitude);
  saccade_t_ = 0.0;
  saccade_from_yaw_ = y0;
  saccade_from_pitch_ = p0;
}

void NaturalSolver::step(double* channels, const EnvironmentFrame& objects, GazeFrame& out) {
  const int hb = head_.bone;
  const double L = head_.length;
  compute_chain_pose(skeleton_, head_.chain, channels, angle_scale_, pose_);
  const glm::dmat3 a = pose_.rotation[hb];
  const glm::dmat3 at = glm::transpose(a);
  const glm::dvec3 pivot = pose_.start[hb];
  const glm::dvec3 mid = pivot + a * head_.eye_mid_offset;
  const bool first = !started_;
  if (first) {
    gaze_ = a * head_.forward;
    started_ = true;
  }

  // Blinks.
  const double blink = blink_.step(np_, rng_, dt_);
  const bool blinking = blink_.blinking();

  // Attention.
  since_switch_ += dt_;
  const AttentionView view{&head_, at, mid};
  double cur_w = -1.0;
  if (target_ >= 0) {
    cur_w = object_weight(attention_, view, objects, target_);
    if (cur_w >= 0.0) {
      last_pos_ = objects.position[target_];
      lost_ = 0.0;
    } else {
      lost_ += dt_;
    }
  }
  int next = target_;
  if (since_switch_ >= np_.min_dwell && !in_saccade() && !blinking) {
    double best_w = 0.0;
    const int best = best_object(attention_, view, objects, target_, ior_, now_, np_.ior_time,
                                 np_.ior_strength, best_w);
    if (target_ >= 0 && cur_w >= 0.0) {
      if (best >= 0 && best_w > cur_w * (1.0 + np_.switch_margin) &&
          angle_between(gaze_, glm::normalize(objects.position[best] - mid)) >= min_shift_)
        next = best;
    } else if (best >= 0) {
      next = best;
    } else if (target_ >= 0 && lost_ >= np_.idle_delay) {
      next = -1;
    }
  }
  bool shifted = false;
  if (next != target_) {
    if (target_ >= 0) ior_.left(target_, now_);
    target_ = next;
    since_switch_ = 0.0;
    lost_ = 0.0;
    shifted = true;
    if (target_ >= 0) {
      last_pos_ = objects.position[target_];
    } else {
      idle_yaw_ = idle_pitch_ = 0.0;  // back to straight ahead
      idle_next_ = draw_idle_interval(np_, rng_);
    }
  }

  // The goal: a world direction from the captured eye midpoint, and its distance.
  glm::dvec3 goal_dir;
  double dist;
  if (target_ >= 0) {
    const glm::dvec3 rel = last_pos_ - mid;
    dist = glm::length(rel);
    goal_dir = dist > 0.0 ? rel / dist : a * head_.forward;
  } else {
    if (!shifted) {
      idle_next_ -= dt_;
      if (idle_next_ <= 0.0 && !in_saccade() && !blinking) {
        draw_idle_offset(np_, rng_, idle_yaw_, idle_pitch_);
        idle_next_ = draw_idle_interval(np_, rng_);
        start_saccade(at * gaze_, direction(head_, idle_yaw_, idle_pitch_), false);
      }
    }
    goal_dir = a * direction(head_, idle_yaw_, idle_pitch_);
    dist = params_.idle_distance * L;
  }

  // Gaze.
  if (shifted) {
    start_saccade(at * gaze_, at * goal_dir, true);
    shift_saccade_ = in_saccade();
    // The follow offset joins the path; the new move starts where the path now ends.
    trajectory_.shift(follow_yaw_, follow_pitch_);
    follow_yaw_ = follow_pitch_ = 0.0;
    const double ey = trajectory_.end_yaw(), ep = trajectory_.end_pitch();
    double ay = 0.0, ap = 0.0;
    if (target_ >= 0) alignment(at, pivot, last_pos_, ey, ay, ap);
    const double reach = std::max(omr_ - np_.omr_margin * kRad, 0.0);
    const double gy = target_ >= 0 ? head_goal(ay, ey, reach, np_.alpha_h) : 0.0;
    const double gp = target_ >= 0 ? head_goal(ap, ep, reach, np_.alpha_h) : 0.0;
    trajectory_.add(np_, now_, std::clamp(gy, -yaw_limit_, yaw_limit_),
                    std::clamp(gp, -pitch_limit_, pitch_limit_));
    shift_ = ShiftTiming{now_, shift_saccade_ ? -1.0 : now_, trajectory_.last_start(),
                         trajectory_.last_end()};
    align0_yaw_ = ay;
    align0_pitch_ = ap;
    align_prev_ = ay;
    follow_yaw_ = follow_pitch_ = 0.0;
  } else if (!in_saccade() && target_ >= 0 && angle_between(gaze_, goal_dir) > catchup_) {
    start_saccade(at * gaze_, at * goal_dir, false);
    shift_saccade_ = false;
  }
  if (in_saccade()) {
    saccade_t_ += dt_;
    const double tau = saccade_t_ / saccade_.duration;
    if (tau >= 1.0) {
      saccade_ = SaccadePlan{};
      gaze_ = goal_dir;
      if (shift_saccade_) shift_.eye_end = now_, shift_saccade_ = false;
    } else {
      double y1, p1;
      yaw_pitch(head_, at * goal_dir, y1, p1);
      const double s = saccade_progress(saccade_, tau);
      gaze_ = a * direction(head_, saccade_from_yaw_ + (y1 - saccade_from_yaw_) * s,
                            saccade_from_pitch_ + (p1 - saccade_from_pitch_) * s);
    }
  } else if (target_ >= 0) {
    gaze_ = rotate_toward(gaze_, goal_dir, pursuit_step_);  // smooth pursuit
  } else {
    gaze_ = goal_dir;  // idle: held in the head
  }

  // Head: the planned moves plus the goal's drift since the shift (followed once the newest
  // move has started: the head does nothing new before its latency).
  double py, pp;
  trajectory_.at(now_, py, pp);
  double fy = 0.0, fp = 0.0;
  if (target_ >= 0) {
    double ay, ap;
    alignment(at, pivot, last_pos_, align_prev_, ay, ap);
    align_prev_ = ay;
    if (now_ >= trajectory_.last_start()) {
      fy = ay - align0_yaw_;
      fp = ap - align0_pitch_;
    }
  }
  follow_yaw_ += (fy - follow_yaw_) * follow_gain_;
  follow_pitch_ += (fp - follow_pitch_) * follow_gain_;
  if (std::abs(follow_yaw_) < 1e-9 && fy == 0.0) follow_yaw_ = 0.0;
  if (std::abs(follow_pitch_) < 1e-9 && fp == 0.0) follow_pitch_ = 0.0;
  double dy = std::clamp(py + follow_yaw_, -yaw_limit_, yaw_limit_) - head_yaw_;
  double dp = std::clamp(pp + follow_pitch_, -pitch_limit_, pitch_limit_) - head_pitch_;
  limit_step(dy, dp, head_step_);
  head_yaw_ += dy;
  head_pitch_ += dp;

  // Neck chain.
  glm::dmat3 turned = a;
  glm::dvec3 turned_pivot = pivot;
  out.head_yaw = 0.0;
  out.head_pitch = 0.0;
  if (head_yaw_ != 0.0 || head_pitch_ != 0.0) {
    apply_neck_turn(skeleton_, head_, chain_, head_yaw_, head_pitch_, np_.joint_limits != 0.0,
                    angle_scale_, channels, pose_);
    turned = pose_.rotation[hb];
    turned_pivot = pose_.start[hb];
    yaw_pitch(head_, at * (turned * head_.forward), out.head_yaw, out.head_pitch);
  }

  // Eyes: aim at the point on the gaze line at the goal's distance, vergence capped.
  const glm::dvec3 fix = mid + gaze_ * dist;
  const glm::dvec3 mid2 = turned_pivot + turned * head_.eye_mid_offset;
  const glm::dvec3 w = fix - mid2;
  const double wl = glm::length(w);
  const glm::dvec3 u = wl > 0.0 ? w / wl : turned * head_.forward;
  const double half = L * params_.eye_half_spacing;
  const double v_goal = wl > 0.0 ? std::min(2.0 * std::atan(std::abs(half) / wl), verg_max_) : 0.0;
  if (first) vergence_ = v_goal;
  vergence_ += std::clamp(v_goal - vergence_, -verg_step_, verg_step_);
  const bool parallel = !(vergence_ > 0.0);
  const glm::dvec3 aim = parallel ? u : mid2 + u * (std::abs(half) / std::tan(0.5 * vergence_));
  const glm::dmat3 to_head = glm::transpose(turned);
  for (int e = 0; e < 2; ++e) {
    const glm::dvec3 centre = turned_pivot + turned * head_.eye_offset[e];
    const glm::dvec3 d = to_head * (parallel ? aim : aim - centre);
    double ey = 0.0, ep = 0.0;
    if (glm::dot(d, d) > 0.0) yaw_pitch(head_, d, ey, ep);
    ey = unwrap_near(ey, eye_yaw_[e]);  // a target behind keeps the eye on its side
    ey = std::clamp(ey, -omr_, omr_);
    ep = std::clamp(ep, -omr_, omr_);
    double ddy = ey - eye_yaw_[e], ddp = ep - eye_pitch_[e];
    limit_step(ddy, ddp, eye_step_);
    eye_yaw_[e] += ddy;
    eye_pitch_[e] += ddp;
    out.eye_yaw[e] = eye_yaw_[e];
    out.eye_pitch[e] = eye_pitch_[e];
    out.eye_centre[e] = centre;
    out.eye_dir[e] = turned * direction(head_, eye_yaw_[e], eye_pitch_[e]);
  }

  out.state = target_ >= 0 ? GazeState::fixated : GazeState::idle;
  out.target = target_;
  out.fix = fix;
  out.blink = blink;
  now_ += dt_;
}

}  // namespace glance
