#pragma once
// Forward kinematics for many frames at once: the same maths as compute_pose(), run on eight
// frames side by side so that every multiply-add is a SIMD lane operation (four SSE2, two AVX
// or one AVX-512 vector, chosen at run time with the same bits; eight lanes measured faster
// than four, README). For whole-clip
// work (glance-cli fk, precomputing a clip); the viewer's one-frame path is compute_pose().

#include <utility>
#include <vector>

#include "core/util/simd_level.h"

#include "core/kinematics/pose.h"
#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"

namespace glance {

class BatchPoser {
 public:
  static constexpr int kLanes = 8;

  // Sizes its scratch for `skeleton` (which must outlive it); nothing is allocated later.
  explicit BatchPoser(const Skeleton& skeleton);
  // The SIMD level run() uses (simd_level() unless set; tests compare every level).
  void set_simd_level(SimdLevel level) { level_ = level; }
  SimdLevel level() const { return level_; }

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
  // One block of up to kLanes frames; the body is compiled once per SIMD level
  // (core/util/simd_level.h) and run_lanes() calls the level chosen at run time.
  void run_lanes(const Motion& motion, int first, int lanes, Pose* out);
  void lanes_baseline(const Motion& motion, int first, int lanes, Pose* out);
  void lanes_avx2(const Motion& motion, int first, int lanes, Pose* out);
  void lanes_avx512(const Motion& motion, int first, int lanes, Pose* out);
  inline void pose_lanes(const Motion& motion, int first, int lanes, Pose* out);

  const Skeleton& skeleton_;
  std::vector<Mat> frame_, rotation_;
  // start_: the parent's end, except where translation or length dofs move it.
  std::vector<Vec> end_, start_;
  std::vector<double> angle_, sine_, cosine_;       // [channel * kLanes + lane]
  std::vector<std::pair<int, int>> rotation_rows_;  // [begin, end) runs of rotation channels
  SimdLevel level_;
};

// The pose of one chain of bones (a root-first list from Skeleton::chain_to: each bone's parent
// just before it) for many frames, eight side by side as BatchPoser does them, with the bits
// compute_chain_pose() gives one frame at a time: the gaze models pose the captured root-to-head
// chain of every frame, and a whole-clip run does it this way (GazeSolver::step_posed).
class ChainBatchPoser {
 public:
  static constexpr int kLanes = BatchPoser::kLanes;

  // Sizes its scratch for `chain` of `skeleton` (which must outlive it); nothing is allocated
  // later. valid() is false when a bone of the chain but its first has its parent outside it,
  // or the first is not the root (run() then poses nothing).
  ChainBatchPoser(const Skeleton& skeleton, std::vector<int> chain);
  bool valid() const { return valid_; }
  void set_simd_level(SimdLevel level) { level_ = level; }
  SimdLevel level() const { return level_; }
  const std::vector<int>& chain() const { return chain_; }

  // Poses frames `first` .. `first + count - 1` of `motion` (count <= kLanes).
  void run(const Motion& motion, int first, int count);
  // The chain's pose on frame `first + i` of the last run(): element k is chain()[k]'s.
  const BonePose* frame(int i) const {
    return out_.data() + static_cast<size_t>(i) * chain_.size();
  }
  // The chain's pose on frame `f` of `motion`, running the eight frames from f first unless
  // the last run() holds it: stepping through a clip poses each block once, just before its
  // first frame is used (so frames a caller rewrites after using them are read before).
  // Null when the chain is not valid() or f is not a frame of the clip.
  const BonePose* pose_of(const Motion& motion, int f);

 private:
  struct alignas(64) Mat {
    double m[9][kLanes];
  };
  struct alignas(64) Vec {
    double v[3][kLanes];
  };
  void lanes_baseline(const Motion& motion, int first, int lanes);
  void lanes_avx2(const Motion& motion, int first, int lanes);
  void lanes_avx512(const Motion& motion, int first, int lanes);
  inline void pose_lanes(const Motion& motion, int first, int lanes);

  const Skeleton& skeleton_;
  std::vector<int> chain_;
  std::vector<int> parent_;    // [k]: the chain index of chain_[k]'s parent (-1: the root)
  std::vector<int> channels_;  // the channels the chain reads, each once: rotations first
  int rotation_rows_ = 0;      // how many of them are rotation channels
  std::vector<int> slot_;      // [channel]: its row in angle_/sine_/cosine_, -1 if unread
  // A chain bone's lanes in BonePose's order, 24 rows of kLanes doubles: one transpose per
  // bone writes each frame's BonePose.
  struct BoneLanes {
    Mat rotation, frame;
    Vec start, end;
  };
  std::vector<BoneLanes> bone_;
  std::vector<double> angle_, sine_, cosine_;  // [slot * kLanes + lane]
  std::vector<BonePose> out_;                  // [lane * chain size + k]
  SimdLevel level_;
  bool valid_ = true;
  const Motion* ran_motion_ = nullptr;  // what the last run() posed: frames ran_first_ ...
  int ran_first_ = 0, ran_count_ = 0;
};

}  // namespace glance
