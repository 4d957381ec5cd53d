#pragma once
// Which object the natural model may look at, and how much it wants to: the thesis' weight
// (eq. 2.1) over the objects that are present, inside an asymmetric field of view, farther
// from the eyes than the head's safety margin and not hidden behind another object, with
// inhibition of return scaling down the objects left a moment ago. The switching rules
// (dwell, margin, small shifts, no switch during a saccade or blink) live in the model.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/gaze/attention.h"
#include "core/gaze/gaze_params.h"
#include "core/gaze/head_frame.h"
#include "core/io/environment.h"

namespace glance {

// The per-frame constants of attention, made once from the parameters.
struct NaturalAttention {
  AttentionSettings weights;     // eq. 2.1 terms (k1..k3, reference scales in world units)
  double cos_fov_h = 0.0;        // azimuth <= fov_h
  double tan_fov_up = 0.0;       // elevation <= fov_v (infinite at 90 degrees)
  double tan_fov_down = 0.0;     // -elevation <= fov_down
  double safety_distance = 0.0;  // world units from the eye midpoint
  bool occlusion = true;
};

// Converts `params` for a head of length `head_length`.
NaturalAttention make_natural_attention(const GazeParams& params, double head_length);

// True when `local` (a direction in the head's local frame) lies in the field of view.
bool in_natural_view(const NaturalAttention& a, const HeadFrame& head, const glm::dvec3& local);

// Remembers the last few targets left and when, so that they weigh less for ior_time seconds.
class InhibitionOfReturn {
 public:
  static constexpr int kSlots = 8;
  // Forgets every entry.
  void clear();
  // Notes that `object` was left at time `now` (the oldest entry is overwritten when full).
  void left(int object, double now);
  // The weight factor of `object` at `now`: 1 - strength while inhibited, else 1.
  double factor(int object, double now, double ior_time, double strength) const;

 private:
  int object_[kSlots] = {-1, -1, -1, -1, -1, -1, -1, -1};
  double when_[kSlots] = {};
  int next_ = 0;
};

// What attention sees this frame: the captured head and its eye midpoint.
struct AttentionView {
  const HeadFrame* head = nullptr;
  glm::dmat3 to_local{1.0};  // transpose of the head's world rotation
  glm::dvec3 eye_mid{0.0};   // world
};

// True when object `o` is present and outside the safety margin: where a `look` directive
// holds the gaze on it. The field of view, ignores, priorities and occlusion do not matter
// then: a look at something behind turns the eyes to their range and the head to its limits
// toward it at once (eyes first), as an authored look-at does, instead of waiting for the
// captured motion to bring it into view.
bool can_hold_look(const NaturalAttention& a, const AttentionView& view,
                   const EnvironmentFrame& objects, int o);

// The eq. 2.1 weight of object `o`, times its priority factor, when it is selectable
// (EnvironmentFrame::selectable), in view, outside the safety margin and (with occlusion on)
// not hidden; a negative value otherwise. Allocation-free.
double object_weight(const NaturalAttention& a, const AttentionView& view,
                     const EnvironmentFrame& objects, int o);

// The object other than `exclude` with the greatest weight times its inhibition factor
// (ties to the lower index), or -1; `weight` receives that product. Occlusion is tested only
// for objects that would beat the best so far. Allocation-free.
int best_object(const NaturalAttention& a, const AttentionView& view,
                const EnvironmentFrame& objects, int exclude, const InhibitionOfReturn& ior,
                double now, double ior_time, double ior_strength, double& weight);

}  // namespace glance
