#pragma once
// Idle saccades (Lee, Badler, Badler 2002, "Eyes Alive"): while nothing holds attention, the
// eyes jump about the straight-ahead direction. Each idle saccade picks a new eye offset from
// straight ahead: magnitude A = -6.9 ln(P / 15.7) degrees with P uniform in (0, 15], capped at
// idle_max_amplitude, in one of eight directions 0, 45, ..., 315 degrees (0 toward the
// character's left, 90 up) with the published frequencies 15.5, 6.5, 17.7, 7.4, 16.8, 7.9,
// 20.4, 7.8 percent. The next one follows after idle_interval times a uniform factor in
// [0.5, 1.5].

#include "core/gaze/natural/natural_params.h"
#include "core/gaze/natural/random.h"

namespace glance {

// The Eyes Alive magnitude for a uniform draw `p` in (0, 15] (degrees, uncapped).
double idle_saccade_magnitude(double p);

// The direction (degrees) of the histogram bin that the uniform draw `u` in [0, 1) falls in.
double idle_saccade_direction(double u);

// Draws one idle offset: yaw and pitch in radians from straight ahead.
void draw_idle_offset(const NaturalParams& p, Random& rng, double& yaw, double& pitch);

// Draws the time to the next idle saccade, seconds.
double draw_idle_interval(const NaturalParams& p, Random& rng);

}  // namespace glance
