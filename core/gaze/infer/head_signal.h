#pragma once
// The signal in which the actor's gaze shifts show (after Pejsa, Rakita, Mutlu & Gleicher 2016):
// per frame, the captured head's forward direction on the torso (the head's world rotation
// relative to the torso's) as yaw and pitch, smoothed by a Gaussian, and its angular speed and
// acceleration; and the same direction with a share of the torso's own heading and elevation
// added (the gaze the body carries: a torso turning with the head extends the shift, one
// turning against a head that holds its target cancels it). Only the root-to-head chain is
// posed.

#include <vector>

#include "core/gaze/head_frame.h"
#include "core/gaze/natural/natural_params.h"
#include "core/kinematics/batch_pose.h"
#include "core/kinematics/pose.h"
#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"

namespace glance {

// One clip's signal; index = clip frame.
struct HeadSignal {
  double fps = 120.0;
  std::vector<double> yaw, pitch;  // radians: the smoothed signal direction (yaw unwrapped)
  std::vector<double> speed;       // rad/s, its angular speed
  std::vector<double> accel;       // rad/s^2, the change of that speed
  // Radians: the direction on the torso plus infer_torso_weight times the torso's own heading
  // and elevation, smoothed (equal to yaw, pitch at weight 0), and its angular speed.
  std::vector<double> carried_yaw, carried_pitch;
  std::vector<double> carried_speed;
  std::vector<double> raw_yaw, raw_pitch;  // before smoothing (scratch kept for reuse)
  std::vector<double> raw_carried_yaw, raw_carried_pitch;

  int frame_count() const { return static_cast<int>(speed.size()); }
};

// The bone whose rotation is "the torso": the parent of the neck chain's first joint (thorax on
// CMU skeletons; lowerneck / upperneck / head form the chain), or the head's parent without
// neck joints, or the head itself for a skeleton of one bone.
int find_torso_bone(const Skeleton& skeleton, const HeadFrame& head);

// Computes the signal of every frame of one clip. Holds its scratch (the chain poser's lanes);
// run() allocates only when a clip has more frames than any before.
class HeadSignalPass {
 public:
  // Keeps a reference to `skeleton`; run() takes the clip's radians per stored angle from its
  // motion.
  HeadSignalPass(const Skeleton& skeleton, const HeadFrame& head, const NaturalParams& params,
                 double fps);

  void run(const Motion& motion, HeadSignal& out);

  int torso() const { return torso_; }

 private:
  HeadFrame head_;
  int torso_;
  double fps_, torso_weight_;
  std::vector<double> kernel_;  // Gaussian taps, centre first (symmetric)
  // The root-to-head chain posed eight frames at a time (compute_chain_pose's bits); the
  // torso's and the head's places in it.
  ChainBatchPoser chain_poser_;
  int torso_slot_ = 0, head_slot_ = 0;
};

}  // namespace glance
