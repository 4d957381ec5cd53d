#pragma once
// The natural gaze model (issue 5): gaze that moves like a person's, frame by frame with state.
// Per frame, at the clip's fps:
// 1. The head chain is posed from the captured channels; A is the captured head rotation, and
//    attention, the field of view and the head's goal are measured in it (the body's frame).
// 2. Blinks advance (blink.h).
// 3. Attention (attention_policy.h) may switch target only when min_dwell has passed since the
//    last switch and no saccade or blink is under way: to a better object (weight above the
//    current's by switch_margin, farther than min_shift from the gaze), to any object when the
//    current one is lost (its last seen position is held meanwhile), or ahead (idle) after
//    idle_delay with nothing in view. The object left is inhibited (inhibition of return).
// 4. Gaze, a world direction from the captured eye midpoint: a switch starts a saccade
//    (saccade.h) toward the goal, along a straight line in yaw and pitch of the body frame (so
//    it never swings through the back); after it, smooth pursuit turns the gaze toward a moving
//    goal at up to pursuit_max_speed, and a lag above catchup_threshold fires a catch-up saccade.
//    Idle: the goal is an idle offset from straight ahead (idle_saccade.h), held in the head.
//    A shift of blink_shift_threshold or more may blink.
// 5. Head: a switch adds a move (head_motion.h, superposed on any move still under way) to the
//    Andrist goal, starting head_latency later; once it has started the head also follows the
//    goal's drift since the switch with time constant head_follow_time. The
//    whole turn (yaw, pitch) stays within the head limits and changes by at most
//    head_max_speed per second; it is spread over the neck chain (neck_chain.h) and written
//    into those joints' channels. A target behind is never reached by wrapping: its alignment
//    yaw is unwrapped next to the previous one (up to behind_hysteresis past straight behind),
//    then clamped to the yaw limit, so the head never turns through the back and changes side
//    (through the front) only once the target has gone that far round. A zero turn writes
//    nothing.
// 6. Eyes, from the turned head: each eye aims at the point on the gaze line at the object's
//    distance, with the convergence capped at vergence_max and moving at most vergence_speed;
//    yaw and pitch within +-omr, changing by at most eye_max_speed per second. Because gaze is
//    held in the world, a moving head or body is compensated by the eyes (VOR), and as the head
//    arrives the eyes roll back toward centre.
// GazeFrame: state fixated while an object is attended (idle otherwise); fix is the point on
// the gaze line at the attended object's distance (idle: idle_distance head lengths); head_yaw
// and head_pitch the whole turn actually added to the head over all neck joints; blink the lid.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/gaze/gaze_params.h"
#include "core/gaze/gaze_solver.h"
#include "core/gaze/head_frame.h"
#include "core/gaze/natural/attention_policy.h"
#include "core/gaze/natural/blink.h"
#include "core/gaze/natural/head_motion.h"
#include "core/gaze/natural/neck_chain.h"
#include "core/gaze/natural/random.h"
#include "core/gaze/natural/saccade.h"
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
  void step(double* channels, const EnvironmentFrame& objects, GazeFrame& out) override;

  // The joints that share the head's turn.
  const NeckChain& neck_chain() const { return chain_; }
  // True while a saccade (target, catch-up or idle) is under way after the last step().
  bool in_saccade() const { return saccade_.duration > 0.0; }
  // The timing of the last shift, as of the last step().
  const ShiftTiming& last_shift() const { return shift_; }

 private:
  // Starts a saccade from the current gaze toward `goal_local` (body frame); `shift` marks a
  // target switch (it may blink).
  void start_saccade(const glm::dvec3& gaze_local, const glm::dvec3& goal_local, bool shift);
  // The head alignment angles (thesis eq. 3.2, full turn) toward world point `p`, the yaw
  // unwrapped next to `near_yaw`.
  void alignment(const glm::dmat3& at, const glm::dvec3& pivot, const glm::dvec3& p,
                 double near_yaw, double& yaw, double& pitch) const;

  const Skeleton& skeleton_;
  HeadFrame head_;
  GazeParams params_;
  NaturalParams np_;
  NaturalAttention attention_;
  NeckChain chain_;
  double angle_scale_;
  double dt_;
  // Radians and radians per second of the parameters.
  double omr_, eye_step_, head_step_, pursuit_step_, catchup_, min_shift_, behind_;
  double yaw_limit_, pitch_limit_, verg_max_, verg_step_, follow_gain_;
  Pose pose_;
  Random rng_;
  BlinkGenerator blink_;
  InhibitionOfReturn ior_;

  // State carried between frames.
  double now_ = 0.0;
  bool started_ = false;
  int target_ = -1;
  double since_switch_ = 0.0;
  double lost_ = 0.0;
  glm::dvec3 last_pos_{0.0};
  glm::dvec3 gaze_{0.0, 0.0, 1.0};  // world unit gaze direction from the captured eye midpoint
  SaccadePlan saccade_;
  double saccade_from_yaw_ = 0.0, saccade_from_pitch_ = 0.0;  // body frame, radians
  double saccade_t_ = 0.0;
  HeadTrajectory trajectory_;
  ShiftTiming shift_;
  bool shift_saccade_ = false;                    // the saccade under way is the last shift's
  double align0_yaw_ = 0.0, align0_pitch_ = 0.0;  // head alignment at the last shift
  double align_prev_ = 0.0;                       // alignment yaw of the previous frame
  double follow_yaw_ = 0.0, follow_pitch_ = 0.0;
  double head_yaw_ = 0.0, head_pitch_ = 0.0;  // the commanded whole turn
  double idle_yaw_ = 0.0, idle_pitch_ = 0.0;  // idle offset from straight ahead
  double idle_next_ = 0.0;
  double vergence_ = 0.0;
  double eye_yaw_[2] = {0.0, 0.0}, eye_pitch_[2] = {0.0, 0.0};
};

}  // namespace glance
