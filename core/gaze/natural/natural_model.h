#pragma once
// The natural gaze model: gaze that moves like a person's, frame by frame with state.
// Per frame, at the clip's fps:
// 1. The head chain is posed from the captured channels; A is the captured head rotation, and
//    attention, the field of view and the head's goal are measured in it (the body's frame).
// 2. Blinks advance (blink.h).
// 3. Attention (attention_policy.h), in the captured head turned by the torso's share (so the
//    field of view reaches behind with the torso), may switch target only when min_dwell has
//    passed since the last switch and no saccade or blink is under way: to a better object
//    (weight above the current's by switch_margin, farther than min_shift from the gaze), to
//    any object when the current one is lost from view (its last seen position is held
//    meanwhile), or ahead (idle) after idle_delay with nothing in view. A target that stops
//    existing is left on that very frame, whatever the dwell, a saccade or a blink: no frame
//    names an object absent on it. The object left is inhibited (inhibition of return).
//    Directives (environment.h) come first: a `look` target in reach is taken at once, whatever
//    the dwell, saccade or blink, and when the look ends the dwell no longer holds it; an
//    ignored or zero-priority object is never chosen, and a target that becomes one is left at
//    once; priorities scale the weights.
// 4. Gaze, a world direction from the captured eye midpoint: a switch starts a saccade
//    (saccade.h) toward the goal, along a straight line in yaw and pitch of the body frame (so
//    it never swings through the back); after it, smooth pursuit turns the gaze toward a moving
//    goal at up to pursuit_max_speed, and a lag above catchup_threshold fires a catch-up saccade.
//    Idle: the goal is an idle offset from straight ahead (idle_saccade.h), held in the head.
//    A shift of blink_shift_threshold or more may blink.
// 5. Head, layered on the capture: the model's head is the captured head A times an added turn
//    Q. A switch adds a move (head_motion.h, superposed on any move still under way) to the
//    Andrist goal relative to the captured head (the minimum turn that brings the target inside
//    the eye range's ellipse, then alpha_h toward full alignment), starting head_latency later.
//    While the target is held, Q follows, with time constant head_follow_time, the change of
//    the target's alignment since the switch measured two ways: relative to the captured head
//    (which cancels the captured head's own motion, holding it still in the world) and
//    relative to the head carried by the body as it was at the switch (which keeps it); the
//    blend is head_stabilize (1: the first, 0: the second). The body is the captured parent of
//    the neck chain. Q then passes a limiter (turn_limiter.h): speed at most head_max_speed,
//    acceleration at most head_max_accel, so nothing -- a shift, a lost or vanished target --
//    jolts the head. Beyond torso_threshold the torso (neck_chain.h) takes torso_share of the
//    rest of Q, on a smooth ramp, and the neck joints take what remains within head_yaw_limit /
//    head_pitch_limit; the whole turn is spread over torso and neck and written into their
//    channels. A target behind is never reached by wrapping: its alignment yaw is unwrapped
//    next to the previous one (up to behind_hysteresis past straight behind), then clamped to
//    the reach of neck and torso, so the head never turns through the back and changes side
//    (through the front) only once the target has gone that far round. A zero turn writes
//    nothing, and a zero torso turn leaves the torso's lines alone.
// 6. Eyes, from the turned head: each aims at the point on the gaze line at the object's
//    distance, with the convergence capped at vergence_max and moving at most vergence_speed,
//    plus the fixational offset (fixational.h) once a fixation has lasted 0.5 s; each eye's
//    (yaw, pitch) stays inside its range (eye_range.h: an ellipse per quadrant, omr_in/out/up/
//    down, shrunk by 1 - v / 600 deg/s with v the speed of the added head turn) and changes
//    by at most eye_max_speed per second. Because gaze is held in the world, a moving head or
//    body is compensated by the eyes (VOR), and as the head arrives the eyes roll back toward
//    centre. Each upper lid follows its eye's pitch and closes with the blinks (blink.h).
// GazeFrame: state fixated while an object is attended (idle otherwise); fix is the point on
// the gaze line at the attended object's distance (idle: idle_distance head lengths); head_yaw
// and head_pitch the whole turn actually added to the head over torso and neck; blink, lid and
// the eye range's shrink factor.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/gaze/gaze_params.h"
#include "core/gaze/gaze_solver.h"
#include "core/gaze/head_frame.h"
#include "core/gaze/natural/attention_policy.h"
#include "core/gaze/natural/blink.h"
#include "core/gaze/natural/eye_range.h"
#include "core/gaze/natural/fixational.h"
#include "core/gaze/natural/head_motion.h"
#include "core/gaze/natural/neck_chain.h"
#include "core/gaze/natural/random.h"
#include "core/gaze/natural/saccade.h"
#include "core/gaze/natural/turn_limiter.h"
#include "core/kinematics/pose.h"
#include "core/kinematics/skeleton.h"

namespace glance {

// When the last target switch (or return ahead) moved the eyes and the head, in seconds of
// clip time (frame index / fps).
struct ShiftTiming {
  double eye_start = -1.0;   // the switch: the saccade starts on its frame
  double eye_end = -1.0;     // the saccade's last frame (-1 while under way; the switch's
                             // frame when no saccade was needed)
  double head_start = -1.0;  // the head's new move starts (eye_start + head_latency)
  double head_end = -1.0;    // and ends
};

class NaturalSolver final : public GazeSolver {
 public:
  // Keeps a reference to `skeleton` (it must outlive the solver), copies `head`, finds the neck
  // chain and sizes every buffer (the only allocations); `angle_scale` is the clip's radians
  // per stored angle. `params` must have passed validate_params().
  NaturalSolver(const Skeleton& skeleton, const HeadFrame& head, const GazeParams& params,
                double angle_scale);

  void reset() override;
  using GazeSolver::step;
  void step_posed(double* channels, const BonePose* captured, const EnvironmentFrame& objects,
                  GazeFrame& out) override;
  std::unique_ptr<GazeSolver> clone() const override {
    return std::make_unique<NaturalSolver>(*this);
  }

  // The joints that share the head's turn.
  const NeckChain& neck_chain() const { return chain_; }
  // True while a saccade (target, catch-up or idle) is under way after the last step().
  bool in_saccade() const { return saccade_.duration > 0.0; }
  // The timing of the last shift, as of the last step().
  const ShiftTiming& last_shift() const { return shift_; }
  // True when an eye was held at the edge of its range on the last step().
  bool eyes_clamped() const { return eyes_clamped_; }
  // True while a microsaccade is under way after the last step().
  bool in_microsaccade() const { return fixational_.in_microsaccade(); }
  // The torso's part of the turn (yaw, pitch, radians) on the last step().
  double torso_yaw() const { return torso_yaw_; }
  double torso_pitch() const { return torso_pitch_; }
  // The largest whole turn (yaw, pitch) that torso and neck can take together.
  double reach_yaw() const { return whole_yaw_limit_; }

 private:
  // Starts a saccade from the current gaze toward `goal_local` (body frame); `shift` marks a
  // target switch (it may blink).
  void start_saccade(const glm::dvec3& gaze_local, const glm::dvec3& goal_local, bool shift);
  // With the head kept as captured, the eyes alone gaze: a saccade runs from where the eyes
  // are to the nearest direction within their range, so that it has the duration of the eyes'
  // own movement and lands on the range's edge; the rest waits for the captured head.
  void clamp_eye_goal(double& yaw, double& pitch) const;
  // The torso's share of a whole-turn angle `x` (radians): torso_share of the part beyond
  // torso_threshold, on a ramp that is smooth across the threshold, and at most what the torso
  // joints can take (`reach`: toward positive, negative angles), reached on a smooth bend.
  double torso_part(double x, const double reach[2]) const;
  // The head alignment angles (thesis eq. 3.2, full turn) toward world point `p`, the yaw
  // unwrapped next to `near_yaw`.
  void alignment(const glm::dmat3& at, const glm::dvec3& pivot, const glm::dvec3& p,
                 double near_yaw, double& yaw, double& pitch) const;

  // The steps of step(), in order. They are defined in natural_model.cpp, the only caller, and
  // inline so that step() still compiles as one function: no calls per frame, and the compiler
  // fuses the same multiply-adds as before, which keeps every output bit.
  // The head as captured this frame (before any turn).
  struct Captured;
  // The captured head relative to the body frame, frozen at the last shift, carried by the
  // body now: where the head would be had the actor not moved it since.
  inline glm::dmat3 carried_head(const Captured& c) const;
  // Where the gaze goes: a world direction from the captured eye midpoint, and its distance.
  struct Goal;
  // The head bone after the neck turn.
  struct TurnedHead;
  // Poses the head chain from the captured channels (or takes `captured`, that pose).
  inline Captured capture_head(double* channels, const BonePose* captured);
  // Attention: keeps, switches or drops the target; true when it changed (a shift).
  inline bool attend(const Captured& c, const EnvironmentFrame& objects, bool blinking);
  // The current target's weight (negative when lost), updating its last seen position.
  inline double track_target(const AttentionView& view, const EnvironmentFrame& objects);
  // The target to attend next (the current one while no switch is allowed or better).
  inline int choose_target(const AttentionView& view, const EnvironmentFrame& objects, double cur_w,
                           bool blinking);
  // Makes `next` the target (inhibiting the one left); true when it differs.
  inline bool switch_target(int next, const EnvironmentFrame& objects);
  inline Goal gaze_goal(const Captured& c, bool shifted, bool blinking);
  // Idle: counts down to the next idle saccade and starts it.
  inline void idle_glance(const Captured& c, bool blinking);
  // A shift: the saccade toward `goal_dir` and the head's new move.
  inline void plan_shift(const Captured& c, const glm::dvec3& goal_dir);
  // Adds the head's move toward the new target; its alignment angles at the shift.
  inline void add_head_move(const Captured& c, double& align_yaw, double& align_pitch);
  // A catch-up saccade when pursuit lags too far behind the goal.
  inline void catch_up(const Captured& c, const glm::dvec3& goal_dir);
  // Gaze: saccade, smooth pursuit or held in the head (idle).
  inline void move_gaze(const Captured& c, const glm::dvec3& goal_dir);
  inline void advance_saccade(const Captured& c, const glm::dvec3& goal_dir);
  // Head: the planned moves plus the followed drift, within the limits and speed.
  inline void advance_head(const Captured& c);
  // The goal's alignment change since the last shift (zero idle or before the latency).
  inline void drift_since_shift(const Captured& c, double& yaw, double& pitch);
  // Splits the whole turn into the torso's part (torso_yaw_, torso_pitch_).
  inline void split_torso();
  // Follows the drift (fy, fp) with time constant head_follow_time.
  inline void follow_drift(double fy, double fp);
  // Spreads the head turn over the neck chain (into `channels`); writes out's head angles.
  inline TurnedHead turn_neck(const Captured& c, double* channels, GazeFrame& out);
  // Eyes: each aims at the point on the gaze line at the goal's distance; writes out's eyes.
  inline void aim_eyes(const Captured& c, const TurnedHead& t, const Goal& goal, bool first,
                       GazeFrame& out);
  // Moves the vergence toward that of a point `dist` away (capped, at most verg_step_).
  inline void converge(double half, double dist, bool first);
  // Turns eye `e` toward head-frame direction `d` within +-omr and at most eye_step_. During
  // an eyes-only saccade (`saccade_goal`: the head-frame direction from the eye to the goal),
  // the eye instead runs on its own path from where it started to that goal within its range.
  inline void aim_eye(int e, const glm::dmat3& turned, const glm::dvec3& centre,
                      const glm::dvec3& d, const glm::dvec3* saccade_goal, GazeFrame& out);

  const Skeleton& skeleton_;
  HeadFrame head_;
  GazeParams params_;
  NaturalParams np_;
  NaturalAttention attention_;
  NeckChain chain_;
  double angle_scale_;
  double dt_;
  // Radians and radians per second of the parameters.
  double eye_step_, head_speed_, head_accel_, pursuit_step_, catchup_, min_shift_, behind_;
  double yaw_limit_, pitch_limit_, verg_max_, verg_step_, follow_gain_;
  EyeRange range_;
  double reach_side_, reach_up_, reach_down_;  // the eye range less omr_margin, for the head
  double torso_thr_, torso_ramp_, torso_share_;
  TorsoReach torso_reach_;                      // how far the torso joints can turn together
  double whole_yaw_limit_, whole_pitch_limit_;  // neck and torso together
  int body_bone_ = -1;                          // the captured body the head moves against
  Pose pose_;
  Random rng_;
  BlinkGenerator blink_;
  InhibitionOfReturn ior_;
  FixationalMovements fixational_;
  TurnLimiter turn_;
  NeckRoom room_;  // each turned joint's room to its limits

  // State carried between frames.
  double now_ = 0.0;
  bool started_ = false;
  int target_ = -1;
  bool forced_ = false;  // a `look` directive holds the target
  double since_switch_ = 0.0;
  double lost_ = 0.0;
  glm::dvec3 last_pos_{0.0};
  glm::dvec3 gaze_{0.0, 0.0, 1.0};  // world unit gaze direction from the captured eye midpoint
  SaccadePlan saccade_;
  double saccade_from_yaw_ = 0.0, saccade_from_pitch_ = 0.0;  // body frame, radians
  double saccade_t_ = 0.0;
  double saccade_s_ = 0.0;  // its progress this frame, 0..1
  // Each eye where an eyes-only saccade (keep_head) started, radians in the head.
  double eye_from_yaw_[2] = {0.0, 0.0}, eye_from_pitch_[2] = {0.0, 0.0};
  HeadTrajectory trajectory_;
  ShiftTiming shift_;
  bool shift_saccade_ = false;                    // the saccade under way is the last shift's
  double align0_yaw_ = 0.0, align0_pitch_ = 0.0;  // head alignment at the last shift
  double align_prev_ = 0.0;                       // alignment yaw of the previous frame
  double carried_prev_ = 0.0;                     // and relative to the carried head
  glm::dmat3 head_in_body_{1.0};                  // captured head in the body at the shift
  double follow_yaw_ = 0.0, follow_pitch_ = 0.0;
  double head_yaw_ = 0.0, head_pitch_ = 0.0;    // the whole turn, after the limiter
  double torso_yaw_ = 0.0, torso_pitch_ = 0.0;  // the torso's part of it
  double range_scale_ = 1.0;                    // the eye range's shrink this frame
  bool eyes_clamped_ = false;
  double idle_yaw_ = 0.0, idle_pitch_ = 0.0;  // idle offset from straight ahead
  double idle_next_ = 0.0;
  double vergence_ = 0.0;
  double eye_yaw_[2] = {0.0, 0.0}, eye_pitch_[2] = {0.0, 0.0};
};

}  // namespace glance
