// The natural model's parts against hand-computed values: the parameter table, the main
// sequence and saccade profile, the Andrist head goal and head profile, blinks, Eyes Alive
// idle statistics, occlusion geometry and the neck chain.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <iomanip>
#include <set>
#include <string>

#include "core/gaze/natural/blink.h"
#include "core/gaze/natural/head_motion.h"
#include "core/gaze/natural/idle_saccade.h"
#include "core/gaze/natural/natural_params.h"
#include "core/gaze/natural/neck_chain.h"
#include "core/gaze/natural/occlusion.h"
#include "core/gaze/natural/saccade.h"
#include "core/gaze/natural/turn_limiter.h"
#include "core/gaze/thesis_model.h"
#include "core/io/asf_reader.h"
#include "core/util/portable_math.h"
#include "tests/core/gaze/natural/natural_test_support.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

using test::kDeg;

TEST(NaturalParams, TheTableDescribesEveryFieldOnceWithItsDefault) {
  const auto table = natural_param_table();
  // NaturalParams is all doubles: one row per field.
  EXPECT_EQ(table.size(), sizeof(NaturalParams) / sizeof(double));
  const NaturalParams d;
  std::set<std::string> flags, names;
  std::set<std::ptrdiff_t> offsets;  // where each member lives in a NaturalParams
  for (const NaturalParamInfo& row : table) {
    EXPECT_TRUE(flags.insert(row.flag).second) << row.flag;
    EXPECT_TRUE(names.insert(row.name).second) << row.name;
    const std::ptrdiff_t at = &(d.*row.member) - &d.saccade_base;
    EXPECT_TRUE(offsets.empty() || at > *offsets.rbegin()) << row.name << ": struct order";
    EXPECT_TRUE(offsets.insert(at).second) << row.name;
    EXPECT_EQ(row.default_value, d.*row.member) << row.name;
    EXPECT_LE(row.min, row.default_value) << row.name;
    EXPECT_GE(row.max, row.default_value) << row.name;
    // The flag is the name in kebab case.
    std::string kebab = row.name;
    for (char& ch : kebab)
      if (ch == '_') ch = '-';
    EXPECT_EQ(kebab, row.flag);
    EXPECT_EQ(find_natural_param(row.flag), &row);
  }
  EXPECT_EQ(find_natural_param("no-such-flag"), nullptr);
  // Defaults from the research notes.
  EXPECT_EQ(d.saccade_base, 0.025);
  EXPECT_EQ(d.saccade_slope, 0.0024);
  EXPECT_EQ(d.saccade_vmax, 473.0);
  EXPECT_EQ(d.saccade_vconst, 7.8);
  EXPECT_EQ(d.omr_in, 55.0);
  EXPECT_EQ(d.omr_out, 45.0);
  EXPECT_EQ(d.omr_up, 40.0);
  EXPECT_EQ(d.omr_down, 45.0);
  EXPECT_EQ(d.torso_threshold, 30.0);
  EXPECT_EQ(d.pursuit_max_speed, 30.0);
  EXPECT_NEAR(d.head_v0, 0.4 * 70.0, 1e-12);
  EXPECT_NEAR(d.head_v_slope, 4.0 / 3.0 / 50.0 * 70.0, 1e-5);
  EXPECT_EQ(d.idle_delay, 0.75);
  EXPECT_EQ(d.blink_rate, 17.0);
  EXPECT_EQ(d.blink_duration, 0.19);
  EXPECT_EQ(validate_natural_params(d), "");
}

TEST(NaturalParams, ValidationNamesTheFirstBadFlag) {
  for (const NaturalParamInfo& row : natural_param_table()) {
    NaturalParams p;
    p.*row.member = row.max + 1.0;
    EXPECT_EQ(validate_natural_params(p).rfind(std::string("--") + row.flag + " must lie in", 0),
              0u)
        << row.flag;
    p.*row.member = row.min - 1.0;
    EXPECT_FALSE(validate_natural_params(p).empty()) << row.flag;
    p.*row.member = std::nan("");
    EXPECT_FALSE(validate_natural_params(p).empty()) << row.flag;
  }
  NaturalParams p;
  p.seed = 2.5;
  EXPECT_EQ(validate_natural_params(p), "--seed must lie in [0, 4294967295] and be a whole number");
  p = NaturalParams{};
  p.weight_lowerneck = p.weight_upperneck = p.weight_head = 0.0;
  EXPECT_NE(validate_natural_params(p).find("must not all be 0"), std::string::npos);
  GazeParams g;
  g.natural.min_dwell = -1.0;
  EXPECT_EQ(validate_params(g), "--min-dwell must lie in [0, 5]");
}

TEST(NaturalSaccade, MainSequenceAndProfile) {
  const NaturalParams p;
  EXPECT_NEAR(main_sequence_duration(p, 10.0), 0.049, 1e-12);
  EXPECT_NEAR(main_sequence_peak_velocity(p, 10.0), 473.0 * (1.0 - std::exp(-10.0 / 7.8)), 1e-9);
  EXPECT_NEAR(main_sequence_peak_velocity(p, 10.0), 341.76, 0.01);
  NaturalParams capped;
  capped.saccade_vmax = 900.0;
  EXPECT_EQ(main_sequence_peak_velocity(capped, 80.0), 600.0);  // eye_max_speed
  for (double a : {1.0, 5.0, 10.0, 20.0, 40.0, 80.0}) {
    SCOPED_TRACE(a);
    const SaccadePlan s = plan_saccade(p, a);
    EXPECT_GE(s.b, 1.5);
    EXPECT_LE(s.b, 3.0);
    EXPECT_GE(s.duration, main_sequence_duration(p, a) - 1e-12);
    // Numerical peak velocity of the profile: a * max ds/dtau / duration.
    double peak = 0.0, at = 0.0, prev = 0.0;
    const int n = 20000;
    for (int i = 1; i <= n; ++i) {
      const double s1 = saccade_progress(s, static_cast<double>(i) / n);
      ASSERT_GE(s1, prev - 1e-15);  // monotone
      const double v = (s1 - prev) * n * a / s.duration;
      if (v > peak) peak = v, at = (i - 0.5) / n;
      prev = s1;
    }
    EXPECT_NEAR(prev, 1.0, 1e-12);
    EXPECT_NEAR(peak, s.peak_velocity, 1e-3 * s.peak_velocity);
    EXPECT_LE(peak, main_sequence_peak_velocity(p, a) * (1 + 1e-3));
    EXPECT_NEAR(at, 1.0 / (1.0 + s.b), 1e-3);  // peak early: tau <= 0.4
    EXPECT_LE(at, 0.401);
    if (a >= 5.0 && a <= 15.0) {  // here the plan meets both D and Vp exactly
      EXPECT_NEAR(s.duration, main_sequence_duration(p, a), 1e-12);
      EXPECT_NEAR(peak, main_sequence_peak_velocity(p, a),
                  2e-3 * main_sequence_peak_velocity(p, a));
    }
  }
  EXPECT_EQ(plan_saccade(p, 0.0).duration, 0.0);
  EXPECT_EQ(saccade_progress(plan_saccade(p, 10.0), -1.0), 0.0);
  EXPECT_EQ(saccade_progress(plan_saccade(p, 10.0), 2.0), 1.0);
}

TEST(NaturalSaccade, TheProfileExponentHasTheBitsOfTheWholeBisection) {
  // The 40 halvings of [1.5, 3], each comparing the peak ratio at its midpoint: profile_exponent()
  // compares only the midpoints near the root and must land on the same double, for every need
  // in the range (a dense sweep, its ends, and needs placed on the peak ratios of doubles).
  auto ratio = [](double b) { return (b + 2.0) * pmath::pow(b / (b + 1.0), b); };
  auto bisect = [&](double need) {
    double lo = 1.5, hi = 3.0;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (ratio(mid) < need ? lo : hi) = mid;
    }
    return lo;
  };
  const double r_lo = ratio(1.5), r_hi = ratio(3.0);
  int compared = 0;
  auto check = [&](double need) {
    if (!(need > r_lo && need < r_hi)) return;
    const double want = bisect(need), got = profile_exponent(need, 1.5, 3.0);
    ++compared;
    ASSERT_EQ(std::memcmp(&want, &got, sizeof want), 0) << std::setprecision(17) << need;
  };
  for (int i = 1; i < 200000; ++i) check(r_lo + (r_hi - r_lo) * i / 200000.0);
  // Needs equal to (or a rounding away from) the peak ratio of a bisection midpoint itself.
  for (int i = 1; i < 2000; ++i) {
    const double r = ratio(1.5 + 1.5 * i / 2048.0);
    check(r);
    check(std::nextafter(r, 0.0));
    check(std::nextafter(r, 10.0));
  }
  check(std::nextafter(r_lo, 10.0));
  check(std::nextafter(r_hi, 0.0));
  EXPECT_GT(compared, 200000);
}

TEST(NaturalHead, AndristGoalAndProfile) {
  const double omr = 45 * kDeg;
  // 30 degrees: inside the OMR, minimum 0, alpha 0.5 -> 15.
  EXPECT_NEAR(head_goal(30 * kDeg, 0.0, omr, 0.5) / kDeg, 15.0, 1e-12);
  // 80 degrees: minimum 35, then half of the remaining 45 -> 57.5.
  EXPECT_NEAR(head_goal(80 * kDeg, 0.0, omr, 0.5) / kDeg, 57.5, 1e-12);
  EXPECT_NEAR(head_goal(80 * kDeg, 0.0, omr, 0.0) / kDeg, 35.0, 1e-12);
  EXPECT_NEAR(head_goal(80 * kDeg, 0.0, omr, 1.0) / kDeg, 80.0, 1e-12);
  // From a head already at 50: the target at 80 is inside its range; min = 50.
  EXPECT_NEAR(head_goal(80 * kDeg, 50 * kDeg, omr, 0.5) / kDeg, 65.0, 1e-12);
  EXPECT_NEAR(head_goal(-80 * kDeg, 0.0, omr, 0.5) / kDeg, -57.5, 1e-12);
  // In two dimensions: a target at (80, 0) gives the same; one at (40, 30) lies outside the
  // ellipse (40/45)^2 + (30/40)^2 = 1.35 although each angle is inside its range, so the eyes'
  // share is scaled onto it by 1/sqrt(1.35) and the head takes the rest.
  double gy, gp;
  head_goal_2d(80 * kDeg, 0.0, 0.0, 0.0, omr, 40 * kDeg, 45 * kDeg, 0.5, gy, gp);
  EXPECT_NEAR(gy / kDeg, 57.5, 1e-12);
  EXPECT_NEAR(gp / kDeg, 0.0, 1e-12);
  head_goal_2d(40 * kDeg, 30 * kDeg, 0.0, 0.0, omr, 40 * kDeg, 45 * kDeg, 0.0, gy, gp);
  const double outside = std::pow(40.0 / 45.0, 2) + std::pow(30.0 / 40.0, 2);
  EXPECT_NEAR(gy / kDeg, 40.0 * (1.0 - 1.0 / std::sqrt(outside)), 1e-9);
  EXPECT_NEAR(gp / kDeg, 30.0 * (1.0 - 1.0 / std::sqrt(outside)), 1e-9);
  head_goal_2d(20 * kDeg, -30 * kDeg, 0.0, 0.0, omr, 40 * kDeg, 45 * kDeg, 0.0, gy, gp);
  EXPECT_EQ(gy, 0.0);  // inside: (20/45)^2 + (30/45)^2 < 1 (the downward semi-axis)
  EXPECT_EQ(gp, 0.0);

  const NaturalParams p;
  EXPECT_NEAR(head_peak_velocity(p, 50.0), (4.0 / 3.0 + 0.4) * 70.0, 1e-3);
  const HeadPlan h = plan_head(p, 1.0, 0.0, 0.0, 40 * kDeg, 30 * kDeg);  // amplitude 50
  EXPECT_NEAR(h.start, 1.05, 1e-12);
  EXPECT_NEAR(h.duration, 1.875 * 50.0 / head_peak_velocity(p, 50.0), 1e-12);
  double y, q, peak = 0.0, py = 0.0, pq = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    const double t = 1.0 + i * 0.001;
    head_plan_at(h, t, y, q);
    if (i > 0) peak = std::max(peak, std::hypot(y - py, q - pq) / 0.001 / kDeg);
    py = y, pq = q;
    if (t <= 1.05) {
      ASSERT_EQ(y, 0.0);
    }
  }
  EXPECT_EQ(y, 40 * kDeg);  // exactly at the goal
  EXPECT_EQ(q, 30 * kDeg);
  EXPECT_NEAR(peak, head_peak_velocity(p, 50.0), 0.01 * head_peak_velocity(p, 50.0));
}

TEST(NaturalBlink, RestRateDurationAndGazeEvokedBlinks) {
  NaturalParams p;
  Random rng(3);
  BlinkGenerator b;
  b.reset(p, rng);
  const double dt = 1.0 / 120.0;
  int blinks = 0, closed_frames = 0;
  bool was = false;
  for (int f = 0; f < 120 * 600; ++f) {  // ten minutes
    const double lid = b.step(p, rng, dt);
    ASSERT_GE(lid, 0.0);
    ASSERT_LE(lid, 1.0);
    blinks += b.blinking() && !was;
    closed_frames += b.blinking();
    was = b.blinking();
  }
  // 17 per minute (Poisson over 10 min: 170 +- 13), 0.19 s each (23 frames of 1/120 s).
  EXPECT_NEAR(blinks, 170, 40);
  EXPECT_NEAR(static_cast<double>(closed_frames) / blinks, 0.19 * 120, 1.0);
  EXPECT_EQ(BlinkGenerator::lid(0.0), 0.0);
  EXPECT_NEAR(BlinkGenerator::lid(1.0 / 3.0), 1.0, 1e-12);
  EXPECT_NEAR(BlinkGenerator::lid(2.0 / 3.0), 0.5, 1e-12);
  // Gaze-evoked: with probability 1 a 30-degree shift blinks at once; a 20-degree one never.
  p.blink_rate = 0.0;
  p.blink_shift_probability = 1.0;
  b.reset(p, rng);
  b.gaze_shift(p, rng, 20.0);
  b.step(p, rng, dt);
  EXPECT_FALSE(b.blinking());
  b.gaze_shift(p, rng, 30.0);
  b.step(p, rng, dt);
  EXPECT_TRUE(b.blinking());
}

TEST(NaturalIdle, EyesAliveMagnitudeAndDirectionStatistics) {
  // A = -6.9 ln(P / 15.7): P = 15.7 / e gives 6.9, P = 15 gives 0.3147.
  EXPECT_NEAR(idle_saccade_magnitude(15.7 / std::exp(1.0)), 6.9, 1e-12);
  EXPECT_NEAR(idle_saccade_magnitude(15.0), -6.9 * std::log(15.0 / 15.7), 1e-12);
  EXPECT_EQ(idle_saccade_direction(0.0), 0.0);
  EXPECT_EQ(idle_saccade_direction(0.154), 0.0);
  EXPECT_EQ(idle_saccade_direction(0.156), 45.0);
  EXPECT_EQ(idle_saccade_direction(0.999), 315.0);
  const NaturalParams p;
  Random rng(11);
  int bins[8] = {};
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    double y, q;
    draw_idle_offset(p, rng, y, q);
    const double a = std::hypot(y, q) / kDeg;
    ASSERT_LE(a, p.idle_max_amplitude + 1e-9);
    const int bin = static_cast<int>(std::lround(std::atan2(q, y) / kDeg / 45.0) + 8) % 8;
    ++bins[bin];
  }
  const double expect[8] = {15.5, 6.5, 17.7, 7.4, 16.8, 7.9, 20.4, 7.8};
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(100.0 * bins[i] / n, expect[i], 0.3) << i * 45;
  const double interval = draw_idle_interval(p, rng);
  EXPECT_GE(interval, 0.5 * p.idle_interval);
  EXPECT_LT(interval, 1.5 * p.idle_interval);
}

TEST(NaturalOcclusion, SpheresOnTheLineOfSight) {
  const glm::dvec3 pos[4] = {{0, 0, 10}, {0, 0.9, 5}, {0, 1.1, 5}, {0, 0, -3}};
  const double radius[4] = {0.5, 1.0, 1.0, 5.0};
  const glm::dvec3 vel[4] = {};
  std::uint8_t present[4] = {1, 1, 0, 1};
  EnvironmentFrame f{4, pos, radius, vel, present};
  const glm::dvec3 eye(0.0);
  // Object 1's sphere (radius 1) passes 0.9 from the line of sight to object 0: hidden.
  EXPECT_TRUE(is_occluded(eye, f, 0));
  present[1] = 0;
  EXPECT_FALSE(is_occluded(eye, f, 0));  // object 2 misses it by 0.1 and is absent anyway
  present[2] = 1;
  EXPECT_FALSE(is_occluded(eye, f, 0));  // 1.1 > radius 1
  // Object 3 contains the eye: it hides nothing; and nothing lies between the eye and 1.
  EXPECT_FALSE(is_occluded(eye, f, 1));
}

TEST(NaturalNeck, ChainFoundByNameWithFallbacksAndTheTurnLandsExactly) {
  const NaturalParams p;
  {  // CMU names: lowerneck, upperneck, head with shares 0.2, 0.5, 1.
    const Skeleton s = test::demo_skeleton();
    auto h = build_head_frame(s, GazeParams{});
    const NeckChain c = find_neck_chain(s, *h, p, M_PI / 180.0);
    ASSERT_EQ(c.count, 3);
    EXPECT_EQ(s.name(c.bone[0]), "lowerneck");
    EXPECT_EQ(s.name(c.bone[1]), "upperneck");
    EXPECT_EQ(s.name(c.bone[2]), "head");
    EXPECT_NEAR(c.share[0], 0.2, 1e-12);
    EXPECT_NEAR(c.share[1], 0.5, 1e-12);
    EXPECT_EQ(c.share[2], 1.0);
    // ASF limits of the demo's upperneck: ry (-35, 35) degrees.
    EXPECT_NEAR(c.lo[1][1], -35.0, 1e-12);
    EXPECT_NEAR(c.hi[1][1], 35.0, 1e-12);

    // The whole turn lands on the head exactly: R' = A Q (an independent axis-angle check).
    Motion m = test::synthetic_motion(s, 1, [&](int, std::vector<double>& ch) {
      for (size_t i = 0; i < ch.size(); ++i) ch[i] = 3.0 * std::sin(1.7 * i);
    });
    Pose pose;
    pose.resize(s.bone_count());
    compute_pose(s, m.frame(0), m.angle_scale(), pose);
    const glm::dmat3 a = pose.rotation[h->bone];
    const double yaw = 30 * kDeg, pitch = 10 * kDeg;
    std::vector<double> ch(m.frame(0), m.frame(0) + m.channel_count);
    EXPECT_FALSE(apply_neck_turn(s, *h, c, yaw, pitch, true, m.angle_scale(), ch.data(), pose));
    const glm::dmat3 q = test::axis_angle(h->up, yaw) * test::axis_angle(h->left, -pitch);
    const auto check = test::bone_pose(s, h->bone, ch.data(), m.angle_scale());
    EXPECT_LT(test::rotation_distance(check.rotation, a * q), 1e-9);
    // Each neck joint took part, and only neck-chain channels changed.
    for (int cidx = 0; cidx < m.channel_count; ++cidx) {
      const int b = s.channel_bone(cidx);
      const bool neck = b == c.bone[0] || b == c.bone[1] || b == c.bone[2];
      if (!neck) {
        EXPECT_EQ(ch[cidx], m.frame(0)[cidx]) << s.channel_label(cidx);
      }
    }
    for (int j = 0; j < 3; ++j) {
      const BoneChannels& bc = s.channels(c.bone[j]);
      double moved = 0.0;
      for (int r = 0; r < bc.rot_count; ++r)
        moved += std::abs(ch[bc.rot_channel[r]] - m.frame(0)[bc.rot_channel[r]]);
      EXPECT_GT(moved, 1.0) << j;
    }
    // A turn beyond the joints' limits is clamped and reported.
    std::vector<double> ch2(m.frame(0), m.frame(0) + m.channel_count);
    compute_pose(s, m.frame(0), m.angle_scale(), pose);
    EXPECT_TRUE(
        apply_neck_turn(s, *h, c, 150 * kDeg, 0.0, true, m.angle_scale(), ch2.data(), pose));
    for (int j = 0; j < 3; ++j) {
      const BoneChannels& bc = s.channels(c.bone[j]);
      for (int r = 0; r < bc.rot_count; ++r) {
        EXPECT_GE(ch2[bc.rot_channel[r]], std::min(c.lo[j][r], m.frame(0)[bc.rot_channel[r]]));
        EXPECT_LE(ch2[bc.rot_channel[r]], std::max(c.hi[j][r], m.frame(0)[bc.rot_channel[r]]));
      }
    }
  }
  {  // The gaze tests' figure: one "neck" (with a rotated axis frame) above the head.
    const Skeleton s = test::make_skeleton(test::test_asf());
    auto h = build_head_frame(s, GazeParams{});
    const NeckChain c = find_neck_chain(s, *h, p, M_PI / 180.0);
    ASSERT_EQ(c.count, 2);
    EXPECT_EQ(s.name(c.bone[0]), "neck");
    EXPECT_NEAR(c.share[0], 0.2, 1e-12);  // the lower weight; the upper's goes to the head
    Motion m = test::synthetic_motion(s, 1);
    Pose pose;
    pose.resize(s.bone_count());
    compute_pose(s, m.frame(0), m.angle_scale(), pose);
    const glm::dmat3 a = pose.rotation[h->bone];
    std::vector<double> ch(m.frame(0), m.frame(0) + m.channel_count);
    apply_neck_turn(s, *h, c, -40 * kDeg, -15 * kDeg, true, m.angle_scale(), ch.data(), pose);
    const glm::dmat3 q = test::axis_angle(h->up, -40 * kDeg) * test::axis_angle(h->left, 15 * kDeg);
    EXPECT_LT(test::rotation_distance(
                  test::bone_pose(s, h->bone, ch.data(), m.angle_scale()).rotation, a * q),
              1e-9);
  }
  {  // No neck bone: the head alone takes the whole turn.
    std::string asf = test::test_asf();
    for (size_t at; (at = asf.find("neck")) != std::string::npos;) asf.replace(at, 4, "chest");
    const Skeleton s = test::make_skeleton(asf);
    auto h = build_head_frame(s, GazeParams{});
    ASSERT_TRUE(h);
    const NeckChain c = find_neck_chain(s, *h, p, M_PI / 180.0);
    ASSERT_EQ(c.count, 1);
    EXPECT_EQ(c.bone[0], h->bone);
    EXPECT_EQ(c.share[0], 1.0);
  }
}

TEST(NaturalTorso, TheTorsoReachComesFromItsJointsLimitsAndShares) {
  // CMU's upperback and thorax: ry (-30, 30) about the head's up axis, rx (-20, 45) about its
  // left axis, half the torso's turn each: a yaw of 60 degrees either way (30 / 0.5); a pitch up
  // (a turn about left by -pitch, rx falling) of 40 (20 / 0.5), down of 90 (45 / 0.5).
  const Skeleton s = *load_asf(test::shared_path("mocap/135-martialArts.asf"));
  auto h = build_head_frame(s, GazeParams{});
  ASSERT_TRUE(h);
  NaturalParams p;
  const double scale = M_PI / 180.0;
  const NeckChain c = find_neck_chain(s, *h, p, scale);
  ASSERT_EQ(c.torso_count, 2);
  TorsoReach r = torso_reach(s, *h, c, true, scale);
  EXPECT_NEAR(r.yaw[0] / kDeg, 60.0, 1e-9);
  EXPECT_NEAR(r.yaw[1] / kDeg, 60.0, 1e-9);
  EXPECT_NEAR(r.pitch[0] / kDeg, 40.0, 1e-9);
  EXPECT_NEAR(r.pitch[1] / kDeg, 90.0, 1e-9);
  // Without the limits, kTorsoJointMax per joint: 80 / 0.5.
  r = torso_reach(s, *h, c, false, scale);
  EXPECT_NEAR(r.yaw[0] / kDeg, 160.0, 1e-9);
  EXPECT_NEAR(r.pitch[1] / kDeg, 160.0, 1e-9);
  // All of it on the upperback: its own limits, once.
  p.weight_upperback = 1.0;
  p.weight_thorax = 0.0;
  r = torso_reach(s, *h, find_neck_chain(s, *h, p, scale), true, scale);
  EXPECT_NEAR(r.yaw[0] / kDeg, 30.0, 1e-9);
  EXPECT_NEAR(r.pitch[0] / kDeg, 20.0, 1e-9);
  EXPECT_NEAR(r.pitch[1] / kDeg, 45.0, 1e-9);
}

// The largest angular acceleration (rad/s^2) of a turn's path, from its positions frame by
// frame (the second difference of yaw and pitch).
struct PeakTurnAcceleration {
  double y[3] = {0, 0, 0}, p[3] = {0, 0, 0};
  double peak = 0.0;
  int frames = 0;
  void add(const TurnLimiter& t, double dt) {
    y[0] = y[1], y[1] = y[2], y[2] = t.yaw();
    p[0] = p[1], p[1] = p[2], p[2] = t.pitch();
    if (++frames >= 3)
      peak = std::max(peak, std::hypot(y[2] - 2 * y[1] + y[0], p[2] - 2 * p[1] + p[0]) / (dt * dt));
  }
};

// The head's last stage on its own: a yaw goal sweeping onto the whole-turn limit (where the
// model clamps its goal) while the pitch goal keeps moving. The yaw lands on the limit without
// crossing it, so the limit's clamp never stops the turn dead, and the turn's acceleration
// stays within the bound on every frame (the pitch's change does not take the acceleration the
// yaw's braking needs).
TEST(NaturalHead, TheTurnLimiterBrakesOntoItsLimitWhileTheOtherAxisMoves) {
  const double dt = 1.0 / 120.0, speed = 300.0 * kDeg, accel = 2500.0 * kDeg;
  const double ly = 120.0 * kDeg, lp = 50.0 * kDeg;
  for (double pitch_speed : {-60.0, 60.0, -150.0}) {
    SCOPED_TRACE(pitch_speed);
    TurnLimiter turn;
    turn.reset();
    PeakTurnAcceleration acc;
    double highest = 0.0;
    for (int f = 0; f < 240; ++f) {
      const double t = f * dt;
      const double gy = std::min(240.0 * kDeg * t, ly);
      const double gp = std::clamp(6.0 * kDeg + pitch_speed * kDeg * t, -lp, lp);
      turn.step(gy, gp, dt, speed, accel, ly, lp);
      highest = std::max(highest, turn.yaw());
      turn.clamp(ly, lp);
      acc.add(turn, dt);
    }
    EXPECT_LE(highest, ly + 1e-9);
    EXPECT_NEAR(turn.yaw(), ly, 1e-9);
    EXPECT_LE(acc.peak, accel * 1.001) << acc.peak / kDeg << " deg/s^2";
  }
}

// A pitch heading fast for a goal near its limit when a new goal sends the yaw back the other
// way at full speed (a shift while the head still turns, as on the non-CMU clip): the pitch,
// left with only its share of the acceleration while both slow down, overshot its goal, ran
// onto the limit and was stopped dead there by the clamp (10,000-14,000 deg/s^2). Its speed
// toward the limit is now more than it can brake from when that happens, so its braking comes
// first: it never reaches the limit, and the turn's acceleration stays within the bound.
TEST(NaturalHead, TheTurnLimiterBrakesForItsLimitWhenANewGoalTurnsTheOtherAxis) {
  const double dt = 1.0 / 120.0, speed = 300.0 * kDeg, accel = 2500.0 * kDeg;
  const double ly = 120.0 * kDeg, lp = 40.0 * kDeg;
  // The yaw's goal reverses at frame `back`, from before the pitch brakes for its goal to
  // after it has landed (the old limiter overshot onto the limit for frames 20-28).
  for (double goal_pitch : {-36.0, -38.0, 36.0})
    for (int back = 6; back <= 40; back += 2) {
      SCOPED_TRACE(goal_pitch);
      SCOPED_TRACE(back);
      TurnLimiter turn;
      turn.reset();
      PeakTurnAcceleration acc;
      double farthest = 0.0;
      for (int f = 0; f < 240; ++f) {
        // Yaw and pitch to (40, goal) at once; then the yaw back to -40.
        const double gy = (f < back ? 40.0 : -40.0) * kDeg;
        turn.step(gy, goal_pitch * kDeg, dt, speed, accel, ly, lp);
        turn.clamp(ly, lp);
        farthest = std::max(farthest, std::abs(turn.pitch()));
        acc.add(turn, dt);
      }
      EXPECT_LT(farthest, lp) << farthest / kDeg << " deg";
      EXPECT_NEAR(turn.pitch(), goal_pitch * kDeg, 1e-9);
      EXPECT_LE(acc.peak, accel * 1.001) << acc.peak / kDeg << " deg/s^2";
    }
}

// Yaw and pitch both heading for their limits (a goal in the corner, as a stabilised head
// following its captured motion gets), the yaw's goal then drawn back while the pitch's stays
// on its limit: each needs its planned braking at once, and they shared the acceleration in
// proportion to what they wanted, the yaw's reversal most of it, so the pitch ran onto its
// limit's clamp (6,700-7,800 deg/s^2 on the non-CMU clip). What each needs to brake before its
// limit now comes first; planned at 0.7 of the acceleration, both needs fit the bound.
TEST(NaturalHead, TheTurnLimiterBrakesForBothLimitsAtOnce) {
  const double dt = 1.0 / 120.0, speed = 250.0 * kDeg, accel = 2500.0 * kDeg;
  const double ly = 75.0 * kDeg, lp = 40.0 * kDeg;
  for (int back = 10; back <= 40; back += 2) {
    SCOPED_TRACE(back);
    TurnLimiter turn;
    turn.reset();
    PeakTurnAcceleration acc;
    for (int f = 0; f < 240; ++f) {
      const double gy = (f < back ? 75.0 : 75.0 - 2.5 * (f - back)) * kDeg;
      turn.step(std::max(gy, 20.0 * kDeg), -lp, dt, speed, accel, ly, lp);
      turn.clamp(ly, lp);
      acc.add(turn, dt);
    }
    EXPECT_NEAR(turn.pitch(), -lp, 1e-9);
    EXPECT_LE(acc.peak, accel * 1.001) << acc.peak / kDeg << " deg/s^2";
  }
}

}  // namespace
}  // namespace glance
