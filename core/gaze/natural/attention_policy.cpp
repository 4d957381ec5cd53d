#include "core/gaze/natural/attention_policy.h"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "core/gaze/natural/occlusion.h"
#include "core/util/portable_math.h"

namespace glance {

namespace {

double tan_or_inf(double deg) {
  return deg >= 90.0 ? std::numeric_limits<double>::infinity() : pmath::tan(deg * M_PI / 180.0);
}

// Weight before the occlusion test, or -1.
double visible_weight(const NaturalAttention& a, const AttentionView& v,
                      const EnvironmentFrame& objects, int o) {
  if (!objects.selectable(o)) return -1.0;
  const glm::dvec3 rel = objects.position[o] - v.eye_mid;
  const double dist = glm::length(rel);
  if (dist <= a.safety_distance) return -1.0;
  if (!in_natural_view(a, *v.head, v.to_local * rel)) return -1.0;
  const double w =
      attention_weight(a.weights, objects.radius[o], dist, glm::length(objects.velocity[o]));
  return objects.priority ? w * objects.priority[o] : w;
}

}  // namespace

NaturalAttention make_natural_attention(const GazeParams& p, double head_length) {
  NaturalAttention a;
  a.weights = make_attention_settings(p, head_length);
  a.cos_fov_h = pmath::cos(p.fov_h * M_PI / 180.0);
  a.tan_fov_up = tan_or_inf(p.fov_v);
  a.tan_fov_down = tan_or_inf(p.natural.fov_down);
  a.safety_distance = p.natural.safety_margin * head_length;
  a.occlusion = p.natural.occlusion != 0.0;
  return a;
}

bool in_natural_view(const NaturalAttention& a, const HeadFrame& head, const glm::dvec3& local) {
  const double f = glm::dot(local, head.forward);
  const double l = glm::dot(local, head.left);
  const double u = glm::dot(local, head.up);
  const double horizontal = std::sqrt(f * f + l * l);
  if (horizontal > 0.0 && f < a.cos_fov_h * horizontal) return false;
  if (u >= 0.0) return std::isinf(a.tan_fov_up) || u <= a.tan_fov_up * horizontal;
  return std::isinf(a.tan_fov_down) || -u <= a.tan_fov_down * horizontal;
}

void InhibitionOfReturn::clear() {
  for (int i = 0; i < kSlots; ++i) object_[i] = -1, when_[i] = 0.0;
  next_ = 0;
}

void InhibitionOfReturn::left(int object, double now) {
  for (int i = 0; i < kSlots; ++i)
    if (object_[i] == object) {
      when_[i] = now;
      return;
    }
  object_[next_] = object;
  when_[next_] = now;
  next_ = (next_ + 1) % kSlots;
}

double InhibitionOfReturn::factor(int object, double now, double ior_time, double strength) const {
  for (int i = 0; i < kSlots; ++i)
    if (object_[i] == object && now - when_[i] < ior_time) return 1.0 - strength;
  return 1.0;
}

bool can_hold_look(const NaturalAttention& a, const AttentionView& v,
                   const EnvironmentFrame& objects, int o) {
  return objects.present[o] && glm::length(objects.position[o] - v.eye_mid) > a.safety_distance;
}

double object_weight(const NaturalAttention& a, const AttentionView& v,
                     const EnvironmentFrame& objects, int o) {
  const double w = visible_weight(a, v, objects, o);
  if (w < 0.0) return -1.0;
  if (a.occlusion && is_occluded(v.eye_mid, objects, o)) return -1.0;
  return w;
}

int best_object(const NaturalAttention& a, const AttentionView& v, const EnvironmentFrame& objects,
                int exclude, const InhibitionOfReturn& ior, double now, double ior_time,
                double ior_strength, double& weight) {
  int best = -1;
  double best_w = -std::numeric_limits<double>::infinity();
  for (int o = 0; o < objects.count; ++o) {
    if (o == exclude) continue;
    double w = visible_weight(a, v, objects, o);
    if (w < 0.0) continue;
    w *= ior.factor(o, now, ior_time, ior_strength);
    if (!(w > best_w)) continue;
    if (a.occlusion && is_occluded(v.eye_mid, objects, o)) continue;
    best = o;
    best_w = w;
  }
  weight = best_w;
  return best;
}

}  // namespace glance
