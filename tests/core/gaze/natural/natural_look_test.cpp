// The natural model under `look` directives and with the head kept as captured (the eyes alone
// gaze, as for inferred gaze): a look is taken at once even when its object is out of view, and
// an eyes-only saccade runs from where the eyes are to the edge of their range, landing there.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/gaze/natural/saccade.h"
#include "tests/core/gaze/natural/natural_test_support.h"

namespace glance {
namespace {

using test::around;
using test::head_axes;
using test::HeadAxes;
using test::kDeg;

constexpr double kFps = 120.0;

// Still demo skeleton; object `looked(f)` is under a `look` on frame f (-1: none).
template <class Looked>
std::vector<GazeFrame> run_looks(const GazeParams& p, const EnvironmentTrack& env, int frames,
                                 Looked looked) {
  const Skeleton s = test::demo_skeleton();
  Motion m = test::synthetic_motion(s, frames);
  auto head = build_head_frame(s, p);
  EXPECT_TRUE(head) << head.error().str();
  NaturalSolver solver(s, *head, p, m.angle_scale());
  solver.reset();
  std::vector<GazeFrame> out(frames);
  for (int f = 0; f < frames; ++f) {
    EnvironmentFrame objects = env.frame(f);
    objects.look = looked(f);
    solver.step(m.frame(f), objects, out[f]);
  }
  return out;
}

// Two objects present on every frame, 40 head lengths away at the given yaws (deg, left +).
EnvironmentTrack two_objects(const HeadAxes& a, int frames, double yaw0, double yaw1) {
  return test::build_track(frames, 2, kFps, [&](int, int o, glm::dvec3& pos, double& r) {
    pos = around(a, o == 0 ? yaw0 : yaw1, 0.0, 40.0);
    r = a.length;
    return true;
  });
}

double yaw_deg(const GazeFrame& g, int e) { return g.eye_yaw[e] / kDeg; }

TEST(NaturalLook, ALookOutOfViewIsTakenAtOnceAndTheEyesLeadTowardIt) {
  // Object 0 ahead, object 1 140 deg to the left (beyond the field of view); a look at 1 from
  // frame 120. It is the target on that very frame, the eyes turn toward it first, and the
  // head and torso bring it onto the eyes (within reach up to 150 deg).
  GazeParams p = test::still_natural(kFps);
  const int frames = 480;
  const Skeleton s = test::demo_skeleton();
  const HeadAxes a = head_axes(s, test::synthetic_motion(s, 1), p);
  const EnvironmentTrack env = two_objects(a, frames, 10.0, 140.0);
  const auto g = run_looks(p, env, frames, [](int f) { return f >= 120 ? 1 : -1; });
  EXPECT_EQ(g[119].target, 0);
  for (int f = 120; f < frames; ++f) ASSERT_EQ(g[f].target, 1) << f;
  // 0.15 s into the saccade both eyes have turned at least 25 deg left (toward the object).
  EXPECT_GT(yaw_deg(g[138], 0), 25.0);
  EXPECT_GT(yaw_deg(g[138], 1), 25.0);
  EXPECT_LT(test::gaze_error(g[frames - 1], 0, env.position[2 * (frames - 1) + 1]), 2.0);
  EXPECT_LT(test::gaze_error(g[frames - 1], 1, env.position[2 * (frames - 1) + 1]), 2.0);
}

GazeParams eyes_only() {
  GazeParams p = test::still_natural(kFps);
  p.natural.keep_head = 1.0;
  return p;
}

TEST(NaturalEyesOnly, ASaccadeStartsWhereTheEyesAreAndHasTheirMovementsDuration) {
  // Object 0 80 deg left (past both eyes' range: they wait at its edges) looked at for 1 s,
  // then object 1 20 deg right. The saccade starts on its first frame from the eyes' edges
  // (not from the gaze 80 deg out, which would hold them still for a while) and lasts the
  // main-sequence duration of the eyes' own travel.
  const GazeParams p = eyes_only();
  const int frames = 240;
  const Skeleton s = test::demo_skeleton();
  const HeadAxes a = head_axes(s, test::synthetic_motion(s, 1), p);
  const EnvironmentTrack env = two_objects(a, frames, 80.0, -20.0);
  const auto g = run_looks(p, env, frames, [](int f) { return f < 120 ? 0 : 1; });
  // Left eye (0) turned outward to omr_out, right eye (1) inward to omr_in.
  EXPECT_NEAR(yaw_deg(g[119], 0), p.natural.omr_out, 0.5);
  EXPECT_NEAR(yaw_deg(g[119], 1), p.natural.omr_in, 0.5);
  for (int f = 120; f <= 122; ++f)
    for (int e = 0; e < 2; ++e) EXPECT_LT(yaw_deg(g[f], e), yaw_deg(g[f - 1], e) - 0.1) << f;
  // The longer travel: the right eye's, from omr_in to 20 deg right.
  const double travel = p.natural.omr_in + 20.0;
  const int limit =
      120 + static_cast<int>(std::ceil(main_sequence_duration(p.natural, travel) * kFps)) + 2;
  int reached = -1;
  for (int f = 120; f < frames && reached < 0; ++f)
    if (test::gaze_error(g[f], 0, env.position[2 * f + 1]) < 1.0 &&
        test::gaze_error(g[f], 1, env.position[2 * f + 1]) < 1.0)
      reached = f;
  EXPECT_GE(reached, 120);
  EXPECT_LE(reached, limit);
}

TEST(NaturalEyesOnly, ASaccadeBeyondTheRangeLandsSoftlyOnEachEyesEdge) {
  // Object 0 ahead, then (a look from frame 60) object 1 100 deg left: each eye ends on its own
  // edge (left outward at omr_out, right inward at omr_in) at the end of its profile, slowly,
  // not stopped by the range at full speed part-way.
  const GazeParams p = eyes_only();
  const int frames = 180;
  const Skeleton s = test::demo_skeleton();
  const HeadAxes a = head_axes(s, test::synthetic_motion(s, 1), p);
  const EnvironmentTrack env = two_objects(a, frames, 0.0, 100.0);
  const auto g = run_looks(p, env, frames, [](int f) { return f < 60 ? 0 : 1; });
  const double edge[2] = {p.natural.omr_out, p.natural.omr_in};
  for (int e = 0; e < 2; ++e) {
    SCOPED_TRACE(e);
    EXPECT_NEAR(yaw_deg(g[frames - 1], e), edge[e], 0.05);
    double peak = 0.0;
    int landed = -1;
    for (int f = 61; f < frames && landed < 0; ++f) {
      peak = std::max(peak, std::abs(yaw_deg(g[f], e) - yaw_deg(g[f - 1], e)));
      if (std::abs(yaw_deg(g[f], e) - edge[e]) < 0.05) landed = f;
    }
    ASSERT_GT(landed, 61);
    const double last = std::abs(yaw_deg(g[landed], e) - yaw_deg(g[landed - 1], e));
    EXPECT_GT(peak, 2.0);          // deg per frame: a saccade
    EXPECT_LT(last, 0.25 * peak);  // and it lands
  }
}

}  // namespace
}  // namespace glance
