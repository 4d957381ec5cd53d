#pragma once
// The parameters of the natural gaze model, in one plain struct of doubles, and a
// table that describes each of them (flag, label, unit, range, default, member) so that
// glance-cli's flags, its --help and the viewer's panel are all driven from one list.
// Defaults are the figures of ../shared/research/gaze-anchors.md. Angles in degrees, times in
// seconds, speeds in degrees per second (as the user types them); the model converts once.
// The natural model also reads these GazeParams fields: k1/k2/k3 and the reference scales
// (eq. 2.1 weights), fov_h and fov_v (field of view; fov_v is the upward half, fov_down below
// the downward one), fps, the eye placement and idle_distance. It ignores k and eye_limit (its
// head share is alpha_h, its eye range omr_in/out/up/down).

#include <span>
#include <string>

namespace glance {

struct NaturalParams {
  // Saccades (Lee et al. 2002; main sequence as in Andrist et al. 2012).
  double saccade_base = 0.025;    // s, duration D = base + slope * amplitude
  double saccade_slope = 0.0024;  // s per degree of amplitude
  double saccade_vmax = 473.0;    // deg/s, peak velocity vmax * (1 - exp(-A / vconst))
  double saccade_vconst = 7.8;    // deg, amplitude constant of the main sequence
  double eye_max_speed = 600.0;   // deg/s, no eye rotation in the head is ever faster
  // Oculomotor range per direction: each eye's (yaw, pitch) in the head stays inside an
  // ellipse per quadrant with these semi-axes (inward = toward the nose), shrunk by
  // (1 - v / 600 deg/s) while the head turns at v (Andrist et al. 2012; Guitton & Volle 1987).
  double omr_in = 55.0;     // deg, toward the nose (older gaze code: 55 inward)
  double omr_out = 45.0;    // deg, toward the ear (about 45 in every direction)
  double omr_up = 40.0;     // deg (older gaze code: 40 up)
  double omr_down = 45.0;   // deg
  double omr_margin = 2.0;  // deg, the head brings a target this far inside the OMR (both eyes
                            // sit off the midpoint and converge, so each needs a little more)
  double pursuit_max_speed = 30.0;  // deg/s, smooth pursuit follows targets up to this
  double catchup_threshold = 3.0;   // deg, a pursuit lag above this fires a catch-up saccade

  // Head (Andrist et al. 2012).
  double alpha_h = 0.5;           // head alignment: 0 minimum turn (target at the OMR edge), 1 full
  double head_latency = 0.05;     // s, the head starts this long after the eyes
  double head_v0 = 28.0;          // deg/s, head peak velocity v0 + v_slope * A ((2/5) * 70)
  double head_v_slope = 1.86667;  // deg/s per degree ((4/3) / 50 * 70)
  double head_max_speed = 250.0;  // deg/s, no head turn is ever faster
  double head_yaw_limit = 75.0;   // deg, the whole turn's yaw stays within +-this
  double head_pitch_limit = 40.0;  // deg, and its pitch
  double head_max_accel = 2500.0;  // deg/s^2, no change of the added turn's speed is faster
  double head_follow_time = 0.2;   // s, time constant of the head following a moving target
  // How much of the captured head's own motion relative to the body the gaze cancels while
  // fixating: 0 keeps the actor's nods and looks (the eyes' VOR holds the target), 1 holds the
  // head still in the world.
  double head_stabilize = 0.25;
  double behind_hysteresis = 30.0;  // deg a target may pass behind before the head changes side
  double weight_lowerneck = 0.2;    // share of the turn taken by the lower neck joint
  double weight_upperneck = 0.3;    // by the upper neck joint
  double weight_head = 0.5;         // by the head joint (shares are normalised)
  double joint_limits = 1.0;        // 1: keep neck-chain channels within the ASF limits

  // Torso (McCluskey & Cullen 2007; gaze-anchors: the torso joins shifts beyond 20-40 deg).
  double torso_threshold = 30.0;  // deg of head turn beyond which the torso takes a share
  double torso_share = 0.5;       // share of the turn beyond the threshold the torso takes
  double weight_upperback = 0.5;  // share of the torso's turn taken by the upper back
  double weight_thorax = 0.5;     // by the thorax (shares are normalised)

  // Attention (Pejsa 2016; Itti 2003).
  double min_dwell = 0.4;      // s, no target switch sooner than this after the last one
  double min_shift = 3.0;      // deg, a better target closer than this to the gaze is ignored
  double switch_margin = 0.1;  // a switch needs a weight this fraction above the current's
  double ior_time = 1.5;       // s, inhibition of return lasts this long after leaving a target
  double ior_strength = 0.5;   // weight of an inhibited target is scaled by (1 - strength)
  double idle_delay = 0.75;    // s, with nothing in view this long, gaze returns ahead
  double fov_down = 75.0;      // deg, field of view below the head's forward axis
  double safety_margin = 1.5;  // head lengths; objects nearer the eyes are ignored
  double occlusion = 1.0;      // 1: an object hidden behind another (spheres) is not attended

  // Idle saccades (Eyes Alive).
  double idle_interval = 1.0;        // s, mean time between idle saccades (uniform +-50%)
  double idle_max_amplitude = 15.0;  // deg, cap of A = -6.9 ln(P / 15.7)

  // Near targets.
  double vergence_max = 15.0;    // deg, the eyes' convergence never exceeds this
  double vergence_speed = 50.0;  // deg/s, convergence changes at most this fast

  // Blinks.
  double blink_rate = 17.0;              // per minute at rest
  double blink_duration = 0.19;          // s, one blink (closing a third, opening two thirds)
  double blink_shift_threshold = 25.0;   // deg, gaze shifts at least this large may blink
  double blink_shift_probability = 0.7;  // chance that such a shift blinks

  // Upper lids (0 open .. 1 closed): the lid follows the eye's pitch (Becker & Fuchs 1988), a
  // blink closes it the rest of the way.
  double lid_rest = 0.15;   // closure with the eye level (the lid just covers the iris' top)
  double lid_follow = 1.0;  // share of the eye's pitch the lid follows (over a 90-degree travel)

  // Fixational eye movements during fixations longer than 0.5 s (Martinez-Conde et al. 2004;
  // Engbert & Kliegl 2004).
  double microsaccades = 1.0;           // 1: microsaccades and drift on, 0: the eyes hold still
  double microsaccade_rate = 1.5;       // per second (1-2 per second)
  double microsaccade_amplitude = 0.4;  // deg, mean size (each under 1 degree)
  double drift_speed = 0.5;             // deg/s, slow drift between microsaccades

  // Gaze inferred from the captured motion (core/gaze/infer; Pejsa et al. 2016): the head's
  // direction on the torso, smoothed, is the signal whose angular velocity and acceleration mark
  // the actor's gaze shifts; a share of the torso's own heading and elevation counts into each
  // shift the head starts (extending it, or cancelling a head that holds its target while the
  // body turns). Defaults measured (README).
  double infer_snap = 10.0;                 // deg, a target snaps to an object this near the ray
  double infer_smoothing = 0.05;            // s, Gaussian sigma over the head signal
  double infer_onset_velocity = 20.0;       // deg/s, a shift starts above this speed ...
  double infer_onset_acceleration = 150.0;  // deg/s^2, ... reached with this acceleration
  double infer_settle_velocity = 8.0;       // deg/s, the head has settled below this
  double infer_min_amplitude = 5.0;         // deg, smaller head movements are no shift
  double infer_min_duration = 0.1;          // s, shorter head movements are no shift
  double infer_min_fixation = 0.2;          // s, a pause shorter than this joins two shifts
  double infer_torso_weight = 1.0;          // share of the torso's own rotation in a shift
  // 1: the head stays as captured and the eyes alone gaze (what --infer-gaze synthesises).
  double keep_head = 0.0;

  double seed = 1.0;  // random seed (integer) of blinks and idle saccades

  bool operator==(const NaturalParams&) const = default;
};

// One row of the parameter table.
struct NaturalParamInfo {
  const char* name;   // the member's name, e.g. "saccade_base"
  const char* flag;   // glance-cli flag without the dashes, e.g. "saccade-base"
  const char* label;  // short label for a slider
  const char* unit;   // "s", "deg", "deg/s", "" ...
  double min, max;    // the valid range (inclusive); validate_natural_params() enforces it
  double default_value;
  double NaturalParams::*member;  // the field this row describes
  bool integer;                   // only whole numbers (the seed, the on/off switches)
};

// Every parameter of NaturalParams, in struct order.
std::span<const NaturalParamInfo> natural_param_table();

// The row whose flag is `flag`, or nullptr.
const NaturalParamInfo* find_natural_param(const std::string& flag);

// The --help section of the natural model's flags: one line per row, "--flag DEFAULT  label
// (unit, min..max)", under a heading.
std::string natural_params_help();

// Empty when every field is finite, within its row's [min, max] and whole where the row says
// so; otherwise a message naming the first bad field as the CLI spells it
// (e.g. "--min-dwell must lie in [0, 5]").
std::string validate_natural_params(const NaturalParams& params);

}  // namespace glance
