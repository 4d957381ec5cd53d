#include "core/gaze/infer/head_signal.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/gaze/natural/neck_chain.h"
#include "core/util/portable_math.h"

namespace glance {

namespace {

double unwrap_near(double a, double ref) {
  return a + 2.0 * M_PI * std::round((ref - a) / (2.0 * M_PI));
}

// out[i] = sum_k kernel[|k|] * in[clamp(i + k)]: edges hold the first and last values.
void smooth(const std::vector<double>& in, const std::vector<double>& kernel, int n,
            std::vector<double>& out) {
  const int r = static_cast<int>(kernel.size()) - 1;
  for (int i = 0; i < n; ++i) {
    double s = kernel[0] * in[i];
    if (i >= r && i + r < n) {
      for (int k = 1; k <= r; ++k) s += kernel[k] * (in[i - k] + in[i + k]);
    } else {
      for (int k = 1; k <= r; ++k)
        s += kernel[k] * (in[std::max(i - k, 0)] + in[std::min(i + k, n - 1)]);
    }
    out[i] = s;
  }
}

// Angular speed of the direction (yaw, pitch) by central differences (one-sided at the ends);
// yaw steps shrink with cos(pitch).
void angular_speed(const std::vector<double>& yaw, const std::vector<double>& pitch, double fps,
                   int n, std::vector<double>& out) {
  for (int i = 0; i < n; ++i) {
    const int a = std::max(i - 1, 0), b = std::min(i + 1, n - 1);
    const double scale = b > a ? fps / (b - a) : 0.0;
    const double dy = (yaw[b] - yaw[a]) * pmath::cos(pitch[i]);
    const double dp = pitch[b] - pitch[a];
    out[i] = std::sqrt(dy * dy + dp * dp) * scale;
  }
}

}  // namespace

int find_torso_bone(const Skeleton& skeleton, const HeadFrame& head) {
  NaturalParams p;
  const NeckChain chain = find_neck_chain(skeleton, head, p, 1.0);
  const int first = chain.count > 0 ? chain.bone[0] : head.bone;
  const int parent = skeleton.parent(first);
  return parent == kNoParent ? first : parent;
}

HeadSignalPass::HeadSignalPass(const Skeleton& skeleton, const HeadFrame& head,
                               const NaturalParams& params, double fps)
    : head_(head),
      torso_(find_torso_bone(skeleton, head)),
      fps_(fps),
      torso_weight_(params.infer_torso_weight),
      chain_poser_(skeleton, skeleton.chain_to(head.bone)) {
  // The root-to-head chain ends at the head, and the torso is one of its bones (an ancestor
  // of the head, or the head itself).
  const std::vector<int>& chain = chain_poser_.chain();
  head_slot_ = static_cast<int>(chain.size()) - 1;
  torso_slot_ = static_cast<int>(std::find(chain.begin(), chain.end(), torso_) - chain.begin());
  const double sigma = params.infer_smoothing * fps;
  const int r = sigma >= 0.25 ? static_cast<int>(std::ceil(3.0 * sigma)) : 0;
  kernel_.resize(r + 1);
  double sum = 0.0;
  for (int k = 0; k <= r; ++k) {
    kernel_[k] = r == 0 ? 1.0 : pmath::exp(-0.5 * k * k / (sigma * sigma));
    sum += k == 0 ? kernel_[k] : 2.0 * kernel_[k];
  }
  for (double& w : kernel_) w /= sum;
}

void HeadSignalPass::run(const Motion& motion, HeadSignal& out) {
  const int n = motion.frame_count();
  out.fps = fps_;
  for (std::vector<double>* v : {&out.yaw, &out.pitch, &out.speed, &out.accel, &out.carried_yaw,
                                 &out.carried_pitch, &out.carried_speed, &out.raw_yaw,
                                 &out.raw_pitch, &out.raw_carried_yaw, &out.raw_carried_pitch})
    v->resize(n);
  const glm::dvec3 f = head_.forward, u = head_.up, l = head_.left;
  double prev_rel = 0.0, prev_heading = 0.0;
  for (int i = 0; i < n; ++i) {
    const BonePose* chain = chain_poser_.pose_of(motion, i);
    const glm::dmat3& rt = chain[torso_slot_].rotation;
    const glm::dmat3& rh = chain[head_slot_].rotation;
    // The head's forward on the torso, in the rest frame (every bone's rest rotation is I).
    const glm::dvec3 rel = glm::transpose(rt) * (rh * f);
    double rel_yaw = pmath::atan2(glm::dot(rel, l), glm::dot(rel, f));
    if (i > 0) rel_yaw = unwrap_near(rel_yaw, prev_rel);
    prev_rel = rel_yaw;
    out.raw_yaw[i] = out.raw_carried_yaw[i] = rel_yaw;
    out.raw_pitch[i] = out.raw_carried_pitch[i] =
        pmath::asin(std::clamp(glm::dot(rel, u), -1.0, 1.0));
    if (torso_weight_ != 0.0) {  // the torso's own heading and elevation (skipped at 0)
      const glm::dvec3 tf = rt * f;
      double heading = pmath::atan2(glm::dot(tf, l), glm::dot(tf, f));
      if (i > 0) heading = unwrap_near(heading, prev_heading);
      prev_heading = heading;
      out.raw_carried_yaw[i] += torso_weight_ * heading;
      out.raw_carried_pitch[i] +=
          torso_weight_ * pmath::asin(std::clamp(glm::dot(tf, u), -1.0, 1.0));
    }
  }
  smooth(out.raw_yaw, kernel_, n, out.yaw);
  smooth(out.raw_pitch, kernel_, n, out.pitch);
  angular_speed(out.yaw, out.pitch, fps_, n, out.speed);
  if (torso_weight_ != 0.0) {
    smooth(out.raw_carried_yaw, kernel_, n, out.carried_yaw);
    smooth(out.raw_carried_pitch, kernel_, n, out.carried_pitch);
    angular_speed(out.carried_yaw, out.carried_pitch, fps_, n, out.carried_speed);
  } else {
    out.carried_yaw = out.yaw;
    out.carried_pitch = out.pitch;
    out.carried_speed = out.speed;
  }
  const double h = 0.5 * fps_;
  for (int i = 0; i < n; ++i) {
    const int a = std::max(i - 1, 0), b = std::min(i + 1, n - 1);
    out.accel[i] = b > a ? (out.speed[b] - out.speed[a]) * (b - a == 2 ? h : fps_) : 0.0;
  }
}

}  // namespace glance
