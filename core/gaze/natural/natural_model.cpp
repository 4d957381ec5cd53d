#include "core/gaze/natural/natural_model.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/gaze/natural/head_motion.h"
#include "core/gaze/natural/idle_saccade.h"
#include "core/gaze/thesis_model.h"
#include "core/kinematics/fast_sincos.h"
#include "core/util/portable_math.h"

namespace glance {

namespace {

// sqrt(x^2 + y^2) for the angles here (no overflow to guard against; std::hypot's care costs
// tens of nanoseconds a call).
inline double norm(double x, double y) { return std::sqrt(x * x + y * y); }

constexpr double kRad = M_PI / 180.0;
constexpr double kDeg = 180.0 / M_PI;

double unwrap_near(double a, double ref) {
  const double turns = (ref - a) / (2.0 * M_PI);
  if (turns > -0.5 && turns < 0.5) return a;  // the usual case, without rounding
  return a + 2.0 * M_PI * std::round(turns);
}

// The local unit direction of (yaw, pitch).
glm::dvec3 direction(const HeadFrame& h, double yaw, double pitch) {
  double sy, cy, sp, cp;  // the bits of pmath::sin() and cos(), both angles in one pass
  fast_sincos2(yaw, pitch, sy, cy, sp, cp);
  return cp * sy * h.left + sp * h.up + cp * cy * h.forward;
}

double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
  return pmath::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// Turns unit `from` toward unit `to` by at most `step` radians.
glm::dvec3 rotate_toward(const glm::dvec3& from, const glm::dvec3& to, double step) {
  const glm::dvec3 c = glm::cross(from, to);
  const double s = glm::length(c), cs = glm::dot(from, to);
  const double angle = pmath::atan2(s, cs);
  if (angle <= step || !(s > 1e-15)) return to;
  const glm::dvec3 axis = c / s;
  return glm::normalize(from * pmath::cos(step) + glm::cross(axis, from) * pmath::sin(step));
}

// Scales the change (dy, dp) down to a length of at most `limit`.
void limit_step(double& dy, double& dp, double limit) {
  const double n = norm(dy, dp);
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
  // keep_head: the head stays as captured. No turn is allowed, so the solver writes no channel
  // and aims the eyes from the captured head; the eyes alone follow the gaze.
  if (np_.keep_head != 0.0) np_.head_yaw_limit = np_.head_pitch_limit = 0.0;
  eye_step_ = np_.eye_max_speed * kRad * dt_;
  head_speed_ = np_.head_max_speed * kRad;
  head_accel_ = np_.head_max_accel * kRad;
  range_ = EyeRange::from(np_);
  const double margin = np_.omr_margin * kRad;
  reach_side_ = std::max(std::min(range_.in, range_.out) - margin, 0.0);
  reach_up_ = std::max(range_.up - margin, 0.0);
  reach_down_ = std::max(range_.down - margin, 0.0);
  pursuit_step_ = np_.pursuit_max_speed * kRad * dt_;
  catchup_ = np_.catchup_threshold * kRad;
  min_shift_ = np_.min_shift * kRad;
  behind_ = np_.behind_hysteresis * kRad;
  yaw_limit_ = np_.head_yaw_limit * kRad;
  pitch_limit_ = np_.head_pitch_limit * kRad;
  verg_max_ = np_.vergence_max * kRad;
  verg_step_ = np_.vergence_speed * kRad * dt_;
  follow_gain_ = 1.0 - pmath::exp(-dt_ / np_.head_follow_time);
  torso_thr_ = np_.torso_threshold * kRad;
  torso_ramp_ = std::min(10.0 * kRad, torso_thr_);
  torso_share_ = chain_.torso_count > 0 ? np_.torso_share : 0.0;
  torso_reach_ = torso_reach(skeleton, head, chain_, np_.joint_limits != 0.0, angle_scale);
  // The largest whole turn whose neck part (the whole less the torso's) fits the neck's limit,
  // on the side (of the two signs) that reaches less.
  auto reach = [&](double limit, const double torso[2]) {
    constexpr double kMax = 170.0 * kRad;
    double whole = kMax;
    for (double sign : {1.0, -1.0}) {
      auto neck = [&](double x) { return std::abs(sign * x - torso_part(sign * x, torso)); };
      if (neck(kMax) <= limit) continue;
      double lo = std::min(limit, kMax), hi = kMax;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (neck(mid) <= limit ? lo : hi) = mid;
      }
      whole = std::min(whole, lo);
    }
    return whole;
  };
  whole_yaw_limit_ = reach(yaw_limit_, torso_reach_.yaw);
  whole_pitch_limit_ = std::min(reach(pitch_limit_, torso_reach_.pitch), 89.0 * kRad);
  // The body: the captured parent of the neck chain's first joint (thorax on CMU skeletons).
  const int first = chain_.count > 0 ? chain_.bone[0] : head.bone;
  body_bone_ = skeleton.parent(first);
  pose_.resize(skeleton.bone_count());
  reset();
}

void NaturalSolver::reset() {
  rng_.reseed(static_cast<std::uint64_t>(np_.seed));
  blink_.reset(np_, rng_);
  fixational_.reset(np_, static_cast<std::uint64_t>(np_.seed) ^ 0x5F1C0A7E5ull);
  room_.reset(dt_);
  turn_.reset();
  ior_.clear();
  now_ = 0.0;
  started_ = false;
  target_ = -1;
  forced_ = false;
  since_switch_ = 1e300;
  lost_ = 0.0;
  last_pos_ = glm::dvec3(0.0);
  saccade_ = SaccadePlan{};
  saccade_t_ = 0.0;
  saccade_s_ = 0.0;
  saccade_from_yaw_ = saccade_from_pitch_ = 0.0;
  for (int e = 0; e < 2; ++e) eye_from_yaw_[e] = eye_from_pitch_[e] = 0.0;
  trajectory_.reset();
  shift_ = ShiftTiming{};
  shift_saccade_ = false;
  align0_yaw_ = align0_pitch_ = align_prev_ = carried_prev_ = 0.0;
  head_in_body_ = glm::dmat3(1.0);
  follow_yaw_ = follow_pitch_ = 0.0;
  head_yaw_ = head_pitch_ = 0.0;
  torso_yaw_ = torso_pitch_ = 0.0;
  range_scale_ = 1.0;
  eyes_clamped_ = false;
  idle_yaw_ = idle_pitch_ = 0.0;
  idle_next_ = draw_idle_interval(np_, rng_);
  vergence_ = 0.0;
  for (int e = 0; e < 2; ++e) eye_yaw_[e] = eye_pitch_[e] = 0.0;
}

double NaturalSolver::torso_part(double x, const double reach[2]) const {
  if (!(torso_share_ > 0.0)) return 0.0;
  const double a = std::abs(x);
  double excess;
  if (a <= torso_thr_ - torso_ramp_)
    excess = 0.0;
  else if (a >= torso_thr_ + torso_ramp_)
    excess = a - torso_thr_;
  else  // a quadratic blend, so the torso starts moving without a jump in speed
    excess = (a - torso_thr_ + torso_ramp_) * (a - torso_thr_ + torso_ramp_) / (4.0 * torso_ramp_);
  double t = torso_share_ * excess;
  // At most the torso's reach, bent onto it the same way (its speed goes to the neck joints
  // smoothly, with no jump).
  const double cap = reach[x >= 0.0 ? 0 : 1];
  const double w = std::min(torso_ramp_, 0.5 * cap);
  if (t >= cap + w)
    t = cap;
  else if (t > cap - w)
    t -= (t - cap + w) * (t - cap + w) / (4.0 * w);
  return std::copysign(t, x);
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

void NaturalSolver::clamp_eye_goal(double& yaw, double& pitch) const {
  if (np_.keep_head == 0.0) return;
  // The wider of the two eyes' yaw limits: the eye turned toward the nose lands on its edge
  // at the saccade's end, the one turned toward the ear stops on its own (narrower) edge.
  const double sy = std::max(range_.in, range_.out), sp = range_.pitch_axis(pitch, 1.0);
  if (!(sy > 0.0) || !(sp > 0.0)) {
    yaw = pitch = 0.0;
    return;
  }
  const double r = norm(yaw / sy, pitch / sp);
  if (r > 1.0) yaw /= r, pitch /= r;
}

void NaturalSolver::start_saccade(const glm::dvec3& gaze_local, const glm::dvec3& goal_local,
                                  bool shift) {
  double y0, p0, y1, p1;
  head_yaw_pitch(head_, gaze_local, y0, p0);
  head_yaw_pitch(head_, goal_local, y1, p1);
  if (np_.keep_head != 0.0) {  // from where the eyes are (the gaze may be beyond their range)
    y0 = 0.5 * (eye_yaw_[0] + eye_yaw_[1]);
    p0 = 0.5 * (eye_pitch_[0] + eye_pitch_[1]);
    clamp_eye_goal(y1, p1);
  }
  // A straight line in (yaw, pitch) without unwrapping passes in front of the body.
  const double amplitude = norm(y1 - y0, p1 - p0) * kDeg;
  if (shift) blink_.gaze_shift(np_, rng_, amplitude);
  saccade_ = plan_saccade(np_, amplitude);
  saccade_t_ = 0.0;
  saccade_from_yaw_ = y0;
  saccade_from_pitch_ = p0;
  for (int e = 0; e < 2; ++e) eye_from_yaw_[e] = eye_yaw_[e], eye_from_pitch_[e] = eye_pitch_[e];
}

struct NaturalSolver::Captured {
  glm::dmat3 a;      // the captured head rotation: attention and the head's goal use its frame
  glm::dmat3 at;     // its transpose, world to that frame
  glm::dvec3 pivot;  // the head bone's start
  glm::dvec3 mid;    // the captured eye midpoint, where the gaze direction starts
  glm::dmat3 body;   // the captured body's rotation (the neck chain's parent)
};

struct NaturalSolver::Goal {
  glm::dvec3 dir;     // world unit direction from the captured eye midpoint
  double dist = 0.0;  // of the attended object (idle: idle_distance head lengths)
};

struct NaturalSolver::TurnedHead {
  glm::dmat3 rotation;
  glm::dvec3 pivot;
};

NaturalSolver::Captured NaturalSolver::capture_head(double* channels, const BonePose* captured) {
  if (captured)
    set_chain_pose(head_.chain, captured, pose_);
  else
    compute_chain_pose(skeleton_, head_.chain, channels, angle_scale_, pose_);
  Captured c;
  c.a = pose_.rotation[head_.bone];
  c.at = glm::transpose(c.a);
  c.pivot = pose_.start[head_.bone];
  c.mid = c.pivot + c.a * head_.eye_mid_offset;
  c.body = body_bone_ >= 0 ? pose_.rotation[body_bone_] : glm::dmat3(1.0);
  return c;
}

glm::dmat3 NaturalSolver::carried_head(const Captured& c) const { return c.body * head_in_body_; }

double NaturalSolver::track_target(const AttentionView& view, const EnvironmentFrame& objects) {
  if (target_ < 0) return -1.0;
  const double w = object_weight(attention_, view, objects, target_);
  // A look's object is followed wherever it is, in view or not.
  const bool looked = target_ == objects.look && objects.present[target_];
  if (w >= 0.0 || looked) {
    last_pos_ = objects.position[target_];
    lost_ = 0.0;
  } else {
    lost_ += dt_;
  }
  return w;
}

int NaturalSolver::choose_target(const AttentionView& view, const EnvironmentFrame& objects,
                                 double cur_w, bool blinking) {
  // A `look` directive overrides the policy at both ends: its target is taken at once, and
  // when it ends the dwell on it no longer holds the gaze there.
  const bool forced = objects.look >= 0 && can_hold_look(attention_, view, objects, objects.look);
  if (forced != forced_) {
    forced_ = forced;
    if (!forced) since_switch_ = np_.min_dwell;
  }
  if (forced) return objects.look;
  double best_w = 0.0;
  // A target that no longer exists, is ignored or has a zero priority is dropped at once,
  // whatever the dwell, a saccade or a blink: no frame names an object absent on it.
  const bool dropped = target_ >= 0 && !objects.selectable(target_);
  if (!dropped && (since_switch_ < np_.min_dwell || in_saccade() || blinking)) return target_;
  const int best = best_object(attention_, view, objects, target_, ior_, now_, np_.ior_time,
                               np_.ior_strength, best_w);
  if (target_ >= 0 && cur_w >= 0.0) {
    if (best >= 0 && best_w > cur_w * (1.0 + np_.switch_margin) &&
        angle_between(gaze_, glm::normalize(objects.position[best] - view.eye_mid)) >= min_shift_)
      return best;
  } else if (best >= 0) {
    return best;
  } else if (target_ >= 0 && (dropped || lost_ >= np_.idle_delay)) {
    return -1;
  }
  return target_;
}

bool NaturalSolver::switch_target(int next, const EnvironmentFrame& objects) {
  if (next == target_) return false;
  // An object a `look` takes the gaze from is not inhibited: when the look ends, attention
  // chooses as if it had never been left.
  if (target_ >= 0 && !forced_) ior_.left(target_, now_);
  target_ = next;
  since_switch_ = 0.0;
  lost_ = 0.0;
  if (target_ >= 0) {
    last_pos_ = objects.position[target_];
  } else {
    idle_yaw_ = idle_pitch_ = 0.0;  // back to straight ahead
    idle_next_ = draw_idle_interval(np_, rng_);
  }
  return true;
}

bool NaturalSolver::attend(const Captured& c, const EnvironmentFrame& objects, bool blinking) {
  since_switch_ += dt_;
  // The field of view turns with the torso.
  AttentionView view{&head_, c.at, c.mid};
  if (torso_yaw_ != 0.0 || torso_pitch_ != 0.0)
    view.to_local = glm::transpose(c.a * (chain_.basis_is_identity
                                              ? turn_in_head_axes(torso_yaw_, torso_pitch_)
                                              : head_turn(head_, torso_yaw_, torso_pitch_)));
  const double cur_w = track_target(view, objects);
  return switch_target(choose_target(view, objects, cur_w, blinking), objects);
}

void NaturalSolver::idle_glance(const Captured& c, bool blinking) {
  idle_next_ -= dt_;
  if (idle_next_ <= 0.0 && !in_saccade() && !blinking) {
    draw_idle_offset(np_, rng_, idle_yaw_, idle_pitch_);
    idle_next_ = draw_idle_interval(np_, rng_);
    start_saccade(c.at * gaze_, direction(head_, idle_yaw_, idle_pitch_), false);
  }
}

NaturalSolver::Goal NaturalSolver::gaze_goal(const Captured& c, bool shifted, bool blinking) {
  Goal g;
  if (target_ >= 0) {
    const glm::dvec3 rel = last_pos_ - c.mid;
    g.dist = glm::length(rel);
    g.dir = g.dist > 0.0 ? rel / g.dist : c.a * head_.forward;
    return g;
  }
  if (!shifted) idle_glance(c, blinking);
  g.dir = c.a * direction(head_, idle_yaw_, idle_pitch_);
  g.dist = params_.idle_distance * head_.length;
  return g;
}

void NaturalSolver::add_head_move(const Captured& c, double& align_yaw, double& align_pitch) {
  // The follow offset joins the path; the new move starts where the path now ends.
  trajectory_.shift(follow_yaw_, follow_pitch_);
  follow_yaw_ = follow_pitch_ = 0.0;
  const double ey = trajectory_.end_yaw(), ep = trajectory_.end_pitch();
  double ay = 0.0, ap = 0.0, gy = 0.0, gp = 0.0;
  if (target_ >= 0) {
    alignment(c.at, c.pivot, last_pos_, ey, ay, ap);
    head_goal_2d(ay, ap, ey, ep, reach_side_, reach_up_, reach_down_, np_.alpha_h, gy, gp);
  }
  trajectory_.add(np_, now_, std::clamp(gy, -whole_yaw_limit_, whole_yaw_limit_),
                  std::clamp(gp, -whole_pitch_limit_, whole_pitch_limit_));
  align_yaw = ay;
  align_pitch = ap;
}

void NaturalSolver::plan_shift(const Captured& c, const glm::dvec3& goal_dir) {
  start_saccade(c.at * gaze_, c.at * goal_dir, true);
  shift_saccade_ = in_saccade();
  double ay, ap;
  add_head_move(c, ay, ap);
  shift_ = ShiftTiming{now_, shift_saccade_ ? -1.0 : now_, trajectory_.last_start(),
                       trajectory_.last_end()};
  align0_yaw_ = ay;
  align0_pitch_ = ap;
  align_prev_ = carried_prev_ = ay;
  follow_yaw_ = follow_pitch_ = 0.0;
  head_in_body_ = glm::transpose(c.body) * c.a;
}

void NaturalSolver::catch_up(const Captured& c, const glm::dvec3& goal_dir) {
  if (!in_saccade() && target_ >= 0 && angle_between(gaze_, goal_dir) > catchup_) {
    start_saccade(c.at * gaze_, c.at * goal_dir, false);
    shift_saccade_ = false;
  }
}

void NaturalSolver::advance_saccade(const Captured& c, const glm::dvec3& goal_dir) {
  saccade_t_ += dt_;
  const double tau = saccade_t_ / saccade_.duration;
  if (tau >= 1.0) {
    saccade_ = SaccadePlan{};
    gaze_ = goal_dir;
    if (shift_saccade_) shift_.eye_end = now_, shift_saccade_ = false;
  } else {
    double y1, p1;
    head_yaw_pitch(head_, c.at * goal_dir, y1, p1);
    clamp_eye_goal(y1, p1);
    const double s = saccade_progress(saccade_, tau);
    saccade_s_ = s;
    gaze_ = c.a * direction(head_, saccade_from_yaw_ + (y1 - saccade_from_yaw_) * s,
                            saccade_from_pitch_ + (p1 - saccade_from_pitch_) * s);
  }
}

void NaturalSolver::move_gaze(const Captured& c, const glm::dvec3& goal_dir) {
  if (in_saccade()) {
    advance_saccade(c, goal_dir);
  } else if (target_ >= 0) {
    gaze_ = rotate_toward(gaze_, goal_dir, pursuit_step_);  // smooth pursuit
  } else {
    gaze_ = goal_dir;  // idle: held in the head
  }
}

void NaturalSolver::drift_since_shift(const Captured& c, double& yaw, double& pitch) {
  yaw = pitch = 0.0;
  if (target_ < 0) return;
  const double s = np_.head_stabilize;
  double ay = 0.0, ap = 0.0, by = 0.0, bp = 0.0;
  // Relative to the captured head: following it cancels the head's own motion.
  if (s > 0.0) {
    alignment(c.at, c.pivot, last_pos_, align_prev_, ay, ap);
    align_prev_ = ay;
  }
  // Relative to the head as the body carries it: following it keeps the head's own motion.
  if (s < 1.0) {
    alignment(glm::transpose(carried_head(c)), c.pivot, last_pos_, carried_prev_, by, bp);
    carried_prev_ = by;
  }
  // The head does nothing new before the newest move's latency has passed.
  if (now_ >= trajectory_.last_start()) {
    yaw = s * ay + (1.0 - s) * by - align0_yaw_;
    pitch = s * ap + (1.0 - s) * bp - align0_pitch_;
  }
}

void NaturalSolver::follow_drift(double fy, double fp) {
  follow_yaw_ += (fy - follow_yaw_) * follow_gain_;
  follow_pitch_ += (fp - follow_pitch_) * follow_gain_;
  if (std::abs(follow_yaw_) < 1e-9 && fy == 0.0) follow_yaw_ = 0.0;
  if (std::abs(follow_pitch_) < 1e-9 && fp == 0.0) follow_pitch_ = 0.0;
}

void NaturalSolver::advance_head(const Captured& c) {
  double py, pp;
  trajectory_.at(now_, py, pp);
  double fy, fp;
  drift_since_shift(c, fy, fp);
  follow_drift(fy, fp);
  const double gy = std::clamp(py + follow_yaw_, -whole_yaw_limit_, whole_yaw_limit_);
  const double gp = std::clamp(pp + follow_pitch_, -whole_pitch_limit_, whole_pitch_limit_);
  turn_.step(gy, gp, dt_, head_speed_, head_accel_, whole_yaw_limit_, whole_pitch_limit_);
  turn_.clamp(whole_yaw_limit_, whole_pitch_limit_);
  head_yaw_ = turn_.yaw();
  head_pitch_ = turn_.pitch();
  split_torso();
}

void NaturalSolver::split_torso() {
  torso_yaw_ = torso_part(head_yaw_, torso_reach_.yaw);
  torso_pitch_ = torso_part(head_pitch_, torso_reach_.pitch);
}

NaturalSolver::TurnedHead NaturalSolver::turn_neck(const Captured& c, double* channels,
                                                   GazeFrame& out) {
  TurnedHead t{c.a, c.pivot};
  out.head_yaw = 0.0;
  out.head_pitch = 0.0;
  if (head_yaw_ != 0.0 || head_pitch_ != 0.0) {
    apply_body_turn(skeleton_, head_, chain_, torso_yaw_, torso_pitch_, head_yaw_, head_pitch_,
                    np_.joint_limits != 0.0, angle_scale_, channels, pose_, &room_);
    t.rotation = pose_.rotation[head_.bone];
    t.pivot = pose_.start[head_.bone];
    head_yaw_pitch(head_, c.at * (t.rotation * head_.forward), out.head_yaw, out.head_pitch);
  }
  return t;
}

void NaturalSolver::converge(double half, double dist, bool first) {
  const double v_goal =
      dist > 0.0 ? std::min(2.0 * pmath::atan(std::abs(half) / dist), verg_max_) : 0.0;
  if (first) vergence_ = v_goal;
  vergence_ += std::clamp(v_goal - vergence_, -verg_step_, verg_step_);
}

void NaturalSolver::aim_eye(int e, const glm::dmat3& turned, const glm::dvec3& centre,
                            const glm::dvec3& d, const glm::dvec3* saccade_goal, GazeFrame& out) {
  double ey = 0.0, ep = 0.0;
  if (saccade_goal) {
    double gy = 0.0, gp = 0.0;
    if (glm::dot(*saccade_goal, *saccade_goal) > 0.0) head_yaw_pitch(head_, *saccade_goal, gy, gp);
    gy = unwrap_near(gy, eye_from_yaw_[e]);
    range_.clamp(e, range_scale_, gy, gp);
    ey = eye_from_yaw_[e] + (gy - eye_from_yaw_[e]) * saccade_s_;
    ep = eye_from_pitch_[e] + (gp - eye_from_pitch_[e]) * saccade_s_;
  } else if (glm::dot(d, d) > 0.0) {
    head_yaw_pitch(head_, d, ey, ep);
  }
  ey = unwrap_near(ey, eye_yaw_[e]);  // a target behind keeps the eye on its side
  ey += fixational_.yaw();
  ep += fixational_.pitch();
  eyes_clamped_ |= range_.clamp(e, range_scale_, ey, ep);
  double ddy = ey - eye_yaw_[e], ddp = ep - eye_pitch_[e];
  limit_step(ddy, ddp, eye_step_);
  eye_yaw_[e] += ddy;
  eye_pitch_[e] += ddp;
  out.eye_yaw[e] = eye_yaw_[e];
  out.eye_pitch[e] = eye_pitch_[e];
  out.eye_centre[e] = centre;
  out.eye_dir[e] = turned * direction(head_, eye_yaw_[e], eye_pitch_[e]);
}

void NaturalSolver::aim_eyes(const Captured& c, const TurnedHead& t, const Goal& goal, bool first,
                             GazeFrame& out) {
  // The point on the gaze line at the goal's distance, seen from the turned head.
  const glm::dvec3 fix = c.mid + gaze_ * goal.dist;
  const glm::dvec3 mid2 = t.pivot + t.rotation * head_.eye_mid_offset;
  const glm::dvec3 w = fix - mid2;
  const double wl = glm::length(w);
  const glm::dvec3 u = wl > 0.0 ? w / wl : t.rotation * head_.forward;
  const double half = head_.length * params_.eye_half_spacing;
  converge(half, wl, first);
  const bool parallel = !(vergence_ > 0.0);
  const glm::dvec3 aim = parallel ? u : mid2 + u * (std::abs(half) / pmath::tan(0.5 * vergence_));
  const glm::dmat3 to_head = glm::transpose(t.rotation);
  // With the head kept, each eye's saccade lands on the goal or on the edge of its own range.
  const bool eyes_only = np_.keep_head != 0.0 && in_saccade();
  const glm::dvec3 goal_point = c.mid + goal.dir * goal.dist;
  eyes_clamped_ = false;
  for (int e = 0; e < 2; ++e) {
    const glm::dvec3 centre = t.pivot + t.rotation * head_.eye_offset[e];
    const glm::dvec3 to_goal = to_head * (goal_point - centre);
    aim_eye(e, t.rotation, centre, to_head * (parallel ? aim : aim - centre),
            eyes_only ? &to_goal : nullptr, out);
  }
  out.fix = fix;
}

void NaturalSolver::step_posed(double* channels, const BonePose* captured,
                               const EnvironmentFrame& objects, GazeFrame& out) {
  const Captured c = capture_head(channels, captured);
  const bool first = !started_;
  if (first) {
    gaze_ = c.a * head_.forward;
    started_ = true;
  }
  const double blink = blink_.step(np_, rng_, dt_);
  const bool blinking = blink_.blinking();
  const bool shifted = attend(c, objects, blinking);
  const Goal goal = gaze_goal(c, shifted, blinking);
  if (shifted)
    plan_shift(c, goal.dir);
  else
    catch_up(c, goal.dir);
  move_gaze(c, goal.dir);
  advance_head(c);
  const TurnedHead turned = turn_neck(c, channels, out);
  range_scale_ = EyeRange::shrink(turn_.speed());
  fixational_.step(np_, dt_, target_ >= 0 && !in_saccade() && !shifted);
  aim_eyes(c, turned, goal, first, out);
  out.state = target_ >= 0 ? GazeState::fixated : GazeState::idle;
  out.target = target_;
  out.blink = blink;
  for (int e = 0; e < 2; ++e) out.lid[e] = lid_closure(np_, eye_pitch_[e], blink);
  out.eye_range_scale = range_scale_;
  now_ += dt_;
}

}  // namespace glance
