#pragma once
// Forward kinematics for many frames at once: the same maths as compute_pose(), run on eight
// frames side by side so that every multiply-add is a SIMD lane operation (two AVX or one
// AVX-512 vector; eight lanes measured faster than four, README). For whole-clip
// work (glance-cli fk, precomputing a clip); the viewer's one-frame path is compute_pose().

#include <vector>

#include "core/kinematics/pose.h"
#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"

namespace glance {

class BatchPoser {
 public:
  static constexpr int kLanes = 8;

  // Sizes its scratch for `skeleton` (which must outlive it); nothing is allocated later.
  explicit BatchPoser(const Skeleton& skeleton);

  // Poses of frames `first` .. `first + count - 1` of `motion` into `out[0 .. count-1]`
  // (each sized for the skeleton with Pose::resize). Results equal compute_pose()'s to
  // rounding (1e-12 of a bone length).
  void run(const Motion& motion, int first, int count, Pose* out);

 private:
  struct alignas(64) Mat {
    double m[9][kLanes];  // column-major element c * 3 + r, one value per lane
  };
  struct alignas(64) Vec {
    double v[3][kLanes];
  };
  void run_lanes(const Motion& motion, int first, int lanes, Pose* out);

  const Skeleton& skeleton_;
  std::vector<Mat> frame_, rotation_;
  std::vector<Vec> end_, start_;  // start_: only for bones with translation or length dofs
  std::vector<double> angle_, sine_, cosine_;  // [channel * kLanes + lane]
};

}  // namespace glance
