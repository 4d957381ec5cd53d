// The natural model's head layered on the captured performance, measured from what it writes
// (the AMC read back, the eye file): the captured head's own sway kept as --head-stabilize
// says, no jolt in the added rotation (shifts, a target vanishing mid-blink, an object's end),
// no frame naming a target that does not exist, and the timing of each shift (eyes first, head
// after its latency, head last).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/core/gaze/natural/natural_clip_support.h"
#include "tests/core/gaze/natural/natural_test_support.h"

namespace glance {
namespace {

using test::kDeg;

GazeParams natural() {
  GazeParams p;
  p.model = GazeModel::natural;
  return p;
}

// World yaw (degrees, about the world's +Y, unwrapped) of the head's forward axis per frame.
std::vector<double> world_head_yaw(const test::Loaded& c, const Motion& m) {
  const test::BonePath path = test::bone_path(c.s, m, c.h.bone);
  std::vector<double> yaw;
  double prev = 0.0;
  for (const glm::dmat3& r : path.rotation) {
    const glm::dvec3 f = r * c.h.forward;
    double y = std::atan2(f.x, f.z) / kDeg;
    if (!yaw.empty()) y += 360.0 * std::round((prev - y) / 360.0);
    yaw.push_back(y);
    prev = y;
  }
  return yaw;
}

// A clip with a yaw sway of the head bone (its ry, about its own up axis) of +-amp degrees at
// `hz`, added to the capture.
test::Loaded swayed_clip(const char* asf, const char* amc, const GazeParams& p, double amp,
                         double hz) {
  test::Loaded c = test::load_clip(asf, amc, p);
  const BoneChannels& bc = c.s.channels(c.h.bone);
  int ry = -1;
  for (int r = 0; r < bc.rot_count; ++r)
    if (c.s.channel_label(bc.rot_channel[r]).find("ry") != std::string::npos)
      ry = bc.rot_channel[r];
  EXPECT_GE(ry, 0);
  for (int f = 0; f < c.m.frame_count(); ++f)
    c.m.frame(f)[ry] += amp * std::sin(2.0 * M_PI * hz * f / p.fps);
  return c;
}

// One static object far ahead of the walk (past its end, along its direction), so that it stays
// in view all the way.
EnvironmentTrack target_ahead(const test::Loaded& c, double fps, glm::dvec3* where) {
  const test::BonePath path = test::bone_path(c.s, c.m, c.h.bone);
  glm::dvec3 dir = path.start.back() - path.start.front();
  dir.y = 0.0;
  dir = glm::normalize(dir);
  const glm::dvec3 target =
      path.start.back() + dir * (40.0 * c.h.length) + glm::dvec3(0.0, 2.0 * c.h.length, 0.0);
  *where = target;
  return test::build_track(c.m.frame_count(), 1, fps, [&](int, int, glm::dvec3& pos, double& r) {
    pos = target;
    r = c.h.length;
    return true;
  });
}

// A +-20 degree, 0.5 Hz yaw sway added to a clip's head; one static target ahead. The sway's
// peak-to-peak in the written head's world yaw is the difference between the runs with and
// without it: with s = 0 at least 90% of the 40 degrees, with the default s at least
// (1 - s) 90%; with s = 1 the head follows the target in the world, and only what the
// follow's lag (head_follow_time) leaves of the sway remains, well below the default's.
void check_sway_kept(const char* asf, const char* amc) {
  SCOPED_TRACE(amc);
  double kept_by[3] = {0.0, 0.0, 0.0};
  int run_index = 0;
  for (double s : {0.0, GazeParams{}.natural.head_stabilize, 1.0}) {
    SCOPED_TRACE(s);
    GazeParams p = natural();
    p.natural.head_stabilize = s;
    test::Loaded plain = test::load_clip(asf, amc, p);
    test::Loaded swayed = swayed_clip(asf, amc, p, 20.0, 0.5);
    glm::dvec3 target;
    const EnvironmentTrack env = target_ahead(plain, p.fps, &target);
    const test::Written w0 = test::run_written(plain, env, p);
    const test::Written w1 = test::run_written(swayed, env, p);
    const std::vector<double> y0 = world_head_yaw(plain, w0.motion);
    const std::vector<double> y1 = world_head_yaw(swayed, w1.motion);
    double lo = 1e9, hi = -1e9;
    for (size_t f = 60; f < y0.size(); ++f) {  // after the first shift's head move
      lo = std::min(lo, y1[f] - y0[f]);
      hi = std::max(hi, y1[f] - y0[f]);
    }
    const double kept = (hi - lo) / 40.0;
    std::printf("%s, head-stabilize %.2f: %.1f%% of the sway kept\n", amc, s, 100.0 * kept);
    if (s < 1.0) {
      EXPECT_GE(kept, (1.0 - s) * 0.9);
    }
    kept_by[run_index++] = kept;

    // The gaze stays on the target (within 1 degree) on 95% of the fixated frames that are not
    // in a blink, a saccade or held at the edge of the eyes' range.
    Motion m = swayed.m;
    const auto r = test::run_natural(swayed.s, m, env, p);
    int fixated = 0, on = 0;
    for (size_t f = 0; f < r.size(); ++f) {
      if (r[f].g.target != 0 || r[f].g.blink > 0.0 || r[f].saccade || r[f].clamped) continue;
      ++fixated;
      on += test::gaze_error(r[f].g, 0, target) < 1.0 && test::gaze_error(r[f].g, 1, target) < 1.0;
    }
    EXPECT_GT(fixated, static_cast<int>(r.size()) / 2);
    EXPECT_GE(on, 0.95 * fixated) << on << " of " << fixated;
  }
  EXPECT_LT(kept_by[2], kept_by[1] - 0.2);
}

// Three subjects, walking and moving about (clips long enough for the sway's whole cycle after
// the first shift; one of them with CRLF line endings).
TEST(NaturalLayered, TheCapturedHeadSwayIsKeptAsHeadStabilizeSays) {
  check_sway_kept("07-walk.asf", "07_05-walk.amc");
  check_sway_kept("08.asf", "08_04.amc");
  check_sway_kept("12-crlf.asf", "02_01-crlf.amc");
}

// Two objects beside the clip's head path, side_deg left and right of its first heading (kept at
// frame 0's offsets, so they travel with the character) whose sizes swap at 0.5 Hz, so that
// attention takes turns; object 1 exists only on frames [n/4, 3n/4] (its end is an object ending
// mid-clip); object 0 vanishes from frame `vanish` on (never, when negative).
EnvironmentTrack turns(const test::Loaded& c, double fps, int vanish, double side_deg) {
  const test::BonePath path = test::bone_path(c.s, c.m, c.h.bone);
  const glm::dmat3 r0 = path.rotation[0];
  const int n = c.m.frame_count();
  return test::build_track(n, 2, fps, [&](int f, int o, glm::dvec3& pos, double& r) {
    const double side = o == 0 ? side_deg : -side_deg;
    pos = path.start[f] + 30.0 * c.h.length *
                              (std::cos(side * kDeg) * (r0 * c.h.forward) +
                               std::sin(side * kDeg) * (r0 * c.h.left));
    const double w = std::sin(2.0 * M_PI * 0.5 * f / fps);
    r = c.h.length * (o == 0 ? 1.0 + 0.8 * w : 1.0 - 0.8 * w);
    if (o == 1) return f >= n / 4 && f <= 3 * n / 4;
    return vanish < 0 || f < vanish;
  });
}

// The first frame from n/3 on where object 0 is attended and a blink is under way (closing).
int blink_on_object_0(const std::vector<test::Recorded>& r) {
  const int n = static_cast<int>(r.size());
  for (int f = n / 3; f + 1 < n; ++f)
    if (r[f].g.target == 0 && r[f].g.blink > 0.2 && r[f].g.blink > r[f - 1].g.blink) return f;
  return -1;
}

// `side`: the objects' angle left and right of the clip's first heading, degrees.
void check_no_jolts(double side) {
  SCOPED_TRACE(side);
  // A walk, two dances (one re-written by the CMU mocapPlayer's tool, its bones in another
  // order), a fast spinning martial-arts clip whose torso turns with the head and whose
  // capture has one-frame glitches in the neck and thorax, two more subjects (one with CRLF
  // lines), and a non-CMU skeleton (Neck and Head without limits or torso joints, a capture
  // that moves in steps), whose pitch once ran onto its limit there.
  const char* clips[][2] = {{"07-walk.asf", "07_05-walk.amc"},
                            {"131-dance.asf", "131_04-dance.amc"},
                            {"131-dance.asf", "Dance_LinearEuler_15.amc"},
                            {"135-martialArts.asf", "135_06-martialArts.amc"},
                            {"08.asf", "08_04.amc"},
                            {"12-crlf.asf", "02_01-crlf.amc"},
                            {"nonCMU-tabs.asf", "nonCMU-tabs.amc"}};
  for (const auto& clip : clips) {
    SCOPED_TRACE(clip[1]);
    const GazeParams p = natural();
    const test::Loaded c = test::load_clip(clip[0], clip[1], p);
    // Find a blink on object 0 in a run where it never vanishes; the run is causal, so making
    // it vanish on that frame changes nothing before it.
    Motion m0 = c.m;
    const auto before = test::run_natural(c.s, m0, turns(c, p.fps, -1, side), p);
    const int vanish = blink_on_object_0(before);
    ASSERT_GT(vanish, 0);
    const EnvironmentTrack env = turns(c, p.fps, vanish, side);
    const test::Written w = test::run_written(c, env, p);
    ASSERT_EQ(static_cast<int>(w.rows.size()), c.m.frame_count());

    // The blink goes on, but the vanished object is no longer named on its frame.
    EXPECT_GT(w.rows[vanish].blink(), 0.0);
    EXPECT_NE(w.rows[vanish].target(), "o0");
    // No frame names an object absent on it; attention did take turns.
    int switches = 0;
    for (int f = 0; f < c.m.frame_count(); ++f) {
      const std::string& t = w.rows[f].target();
      if (t != "-") {
        const int o = t == "o0" ? 0 : 1;
        ASSERT_TRUE(env.frame(f).present[o]) << f << " names " << t;
      }
      switches += f > 0 && t != w.rows[f - 1].target();
    }
    EXPECT_GE(switches, c.m.frame_count() >= 4 * p.fps ? 4 : 3);  // 3 on a clip under 4 s
    // The gaze leaves the vanished object within one saccade (0.15 s): 5 degrees or more away.
    const glm::dvec3 gone = env.frame(vanish - 1).position[0];
    double away = 0.0;
    for (int e = 0; e < 2; ++e)
      away = std::min(away == 0.0 ? 1e9 : away,
                      test::angle_between(w.rows[vanish + static_cast<int>(0.15 * p.fps)].dir(e),
                                          gone - w.rows[vanish].centre(e)) /
                          kDeg);
    EXPECT_GT(away, 5.0);

    // The rotation added to the head and to the torso's bones accelerates at most 4000 deg/s^2,
    // on every frame; so does the neck joints' where the head stays clear of its ASF limits
    // (the walk, subjects 08 and 02, the non-CMU clip). (Where the head is held at its limits
    // -- the dances, the martial arts -- the joints below it turn about its captured axes of the
    // frame, so that the capture's neck jitter does not reach the head through its held-back
    // share, and that jitter swings what they add: their figures are printed, see README.)
    const std::string name = clip[1];
    const bool clear = name != "131_04-dance.amc" && name != "Dance_LinearEuler_15.amc" &&
                       name != "135_06-martialArts.amc";
    for (const char* bone :
         {"upperback", "thorax", "lowerneck", "upperneck", "head", "Neck", "Head"}) {
      if (c.s.find(bone) < 0) continue;  // the non-CMU skeleton's names
      int at = 0;
      const double peak =
          test::peak_added_acceleration(c.s, c.m, w.motion, c.s.find(bone), p.fps, &at);
      std::printf(
          "%s, objects at +-%.0f deg, %s: peak added acceleration %.0f deg/s^2 (frame %d)\n",
          clip[1], side, bone, peak, at);
      const bool neck = std::string(bone) == "lowerneck" || std::string(bone) == "upperneck" ||
                        std::string(bone) == "Neck";
      if (clear || !neck) {
        EXPECT_LE(peak, 4000.0) << bone << " at frame " << at;
      }
    }
  }
}

// Objects 25 degrees aside, and 70 degrees aside, where the torso joins each shift and the
// whole turn lands on its limit while its pitch still moves.
TEST(NaturalLayered, NoJoltsVanishedTargetsLeftAtOnceAndNeverNamed) {
  check_no_jolts(25.0);
  check_no_jolts(70.0);
}

// The capture's neck jitters from frame to frame, and CMU captures have one-frame glitches
// (a joint off by a degree for a frame). Under a held 50 degree turn neither may jolt the
// neck joints: they turn about the head's axes as seen from each of them, followed over time.
// About the head's captured axes of each frame, the walk's own jitter jolted them by
// 6,800-8,200 deg/s^2 and each glitch by more. The head is still the captured head times its
// offset.
TEST(NaturalLayered, TheCapturedNecksJitterAndGlitchesDoNotJoltTheNeckJoints) {
  const GazeParams p = natural();
  test::Loaded c = test::load_clip("07-walk.asf", "07_05-walk.amc", p);
  const test::BonePath path = test::bone_path(c.s, c.m, c.h.bone);
  const glm::dmat3 r0 = path.rotation[0];
  const EnvironmentTrack env =
      test::build_track(c.m.frame_count(), 1, p.fps, [&](int f, int, glm::dvec3& pos, double& r) {
        pos = path.start[f] + 30.0 * c.h.length *
                                  (std::cos(50 * kDeg) * (r0 * c.h.forward) +
                                   std::sin(50 * kDeg) * (r0 * c.h.left));
        r = c.h.length;
        return true;
      });
  const test::Written plain = test::run_written(c, env, p);
  // The glitches: each neck joint's first two angles 1 degree off for one frame, once the head
  // holds its turn.
  const Motion captured = c.m;
  const int n = c.m.frame_count();
  const int glitch[] = {n / 3, n / 2, 2 * n / 3};
  for (const char* bone : {"lowerneck", "upperneck"}) {
    const BoneChannels& bc = c.s.channels(c.s.find(bone));
    for (int f : glitch)
      for (int r = 0; r < 2; ++r) c.m.frame(f)[bc.rot_channel[r]] += 1.0 * kDeg / c.m.angle_scale();
  }
  const test::Written glitched = test::run_written(c, env, p);
  for (const char* bone : {"lowerneck", "upperneck", "head"}) {
    const int b = c.s.find(bone);
    int at = 0;
    const double jitter = test::peak_added_acceleration(c.s, captured, plain.motion, b, p.fps, &at);
    std::printf("%s: peak added acceleration %.0f deg/s^2 (frame %d)", bone, jitter, at);
    EXPECT_LE(jitter, 4000.0) << bone << " at frame " << at;
    for (int f : glitch) {
      const double peak =
          test::peak_added_acceleration(c.s, c.m, glitched.motion, b, p.fps, &at, f - 3, f + 3);
      std::printf(", %.0f at the glitch of frame %d", peak, f);
      EXPECT_LE(peak, 4000.0) << bone << " at frame " << at;
    }
    std::printf("\n");
  }
  // The head held its turn through them: its added rotation is as without them (within the
  // little the glitched head moves the target in its view).
  const int hb = c.h.bone;
  const test::BonePath a0 = test::bone_path(c.s, captured, hb);
  const test::BonePath w0 = test::bone_path(c.s, plain.motion, hb);
  const test::BonePath a1 = test::bone_path(c.s, c.m, hb);
  const test::BonePath w1 = test::bone_path(c.s, glitched.motion, hb);
  for (int f : glitch) {
    const glm::dmat3 d0 = glm::transpose(a0.rotation[f]) * w0.rotation[f];
    const glm::dmat3 d1 = glm::transpose(a1.rotation[f]) * w1.rotation[f];
    EXPECT_GT(glm::length(test::rotation_vector(d0)) / kDeg, 20.0) << f;  // a turn is held
    EXPECT_LT(glm::length(test::rotation_vector(glm::transpose(d0) * d1)) / kDeg, 0.5) << f;
  }
}

// The largest frame-to-frame change (degrees) of what the written AMC adds to a channel of
// `bone` (written value less captured), over the clip.
double largest_added_step(const test::Loaded& c, const Motion& written, const char* bone) {
  const BoneChannels& bc = c.s.channels(c.s.find(bone));
  double most = 0.0;
  for (int f = 1; f < c.m.frame_count(); ++f)
    for (int r = 0; r < bc.rot_count; ++r) {
      const int ch = bc.rot_channel[r];
      const double now = written.frame(f)[ch] - c.m.frame(f)[ch];
      const double before = written.frame(f - 1)[ch] - c.m.frame(f - 1)[ch];
      most = std::max(most, std::abs(now - before));
    }
  return most;
}

TEST(NaturalTorso, AWholeShareStaysWithinTheTorsosReach) {
  // The torso taking all of every turn beyond 20 degrees: its part is bent onto what its joints
  // can take (torso_reach), so no torso joint is asked for a turn past its ASF range, where
  // its Euler solve would swing the other two angles by tens of degrees in one frame (a turn
  // of 117 degrees asked of the dance's thorax and upperback once flipped the thorax's rz by
  // 50 degrees from one frame to the next). Each added channel moves less than 5 degrees a
  // frame (the head's 250 deg/s is 2.1 a frame; the martial arts' one-frame glitches in the
  // neck, carried by the neck joints' world turn, reach 3.1), and the torso's turn stays
  // within its reach.
  GazeParams p = natural();
  p.natural.torso_share = 1.0;
  p.natural.torso_threshold = 20.0;
  const char* clips[][2] = {{"131-dance.asf", "131_04-dance.amc"},
                            {"135-martialArts.asf", "135_06-martialArts.amc"}};
  for (const auto& clip : clips) {
    SCOPED_TRACE(clip[1]);
    const test::Loaded c = test::load_clip(clip[0], clip[1], p);
    const EnvironmentTrack env = turns(c, p.fps, -1, 30.0);
    const test::Written w = test::run_written(c, env, p);
    Motion m = c.m;
    const auto r = test::run_natural(c.s, m, env, p);
    double torso = 0.0;
    for (const auto& x : r) torso = std::max(torso, std::abs(x.torso_yaw) / kDeg);
    std::printf("%s, torso share 1: torso turn up to %.1f deg", clip[1], torso);
    EXPECT_GT(torso, 40.0);         // the torso did take large turns
    EXPECT_LE(torso, 60.0 + 1e-9);  // CMU's torso reach (30 / 0.5 each way)
    for (const char* bone : {"upperback", "thorax", "lowerneck", "upperneck", "head"}) {
      const double step = largest_added_step(c, w.motion, bone);
      std::printf(", %s %.2f", bone, step);
      EXPECT_LT(step, 5.0) << bone;
    }
    std::printf(" deg a frame at most\n");
  }
}

void shift_timing(const char* asf, const char* amc) {
  SCOPED_TRACE(amc);
  const GazeParams p = natural();
  const test::Loaded c = test::load_clip(asf, amc, p);
  const EnvironmentTrack env = turns(c, p.fps, -1, 25.0);
  const test::Written w = test::run_written(c, env, p);
  const test::BonePath a = test::bone_path(c.s, c.m, c.h.bone);
  const test::BonePath r = test::bone_path(c.s, w.motion, c.h.bone);
  const int n = c.m.frame_count();
  // The added turn as (yaw, pitch) of D f in the head's frame, degrees.
  std::vector<glm::dvec2> added(n);
  for (int f = 0; f < n; ++f) {
    const glm::dvec3 d = glm::transpose(a.rotation[f]) * r.rotation[f] * c.h.forward;
    added[f] = {std::atan2(glm::dot(d, c.h.left), glm::dot(d, c.h.forward)) / kDeg,
                std::asin(glm::dot(d, c.h.up)) / kDeg};
  }
  auto eye_speed = [&](int f) {
    return std::hypot(w.rows[f].yaw(0) - w.rows[f - 1].yaw(0),
                      w.rows[f].pitch(0) - w.rows[f - 1].pitch(0)) *
           p.fps;
  };
  int checked = 0;
  for (int f0 = 1; f0 < n; ++f0) {
    const std::string& to = w.rows[f0].target();
    if (to == w.rows[f0 - 1].target() || to == "-" || w.rows[f0 - 1].target() == "-") continue;
    const int o = to == "o0" ? 0 : 1;
    int f1 = f0;  // the last frame before the next switch
    while (f1 + 1 < n && w.rows[f1 + 1].target() == to) ++f1;
    if (f1 - f0 < p.fps) continue;  // too short to see the head arrive
    SCOPED_TRACE(f0);
    // The eyes move on the switch frame itself and land (within 1 degree) a saccade later.
    EXPECT_GT(eye_speed(f0), 20.0);
    int land = -1;
    for (int f = f0; f <= f1 && land < 0; ++f)
      if (test::angle_between(w.rows[f].dir(0), env.frame(f).position[o] - w.rows[f].centre(0)) <
          1.0 * kDeg)
        land = f;
    ASSERT_GE(land, 0);
    // The head's move: its direction from the switch to the end of this fixation.
    const glm::dvec2 move = added[f1] - added[f0];
    if (glm::length(move) < 10.0) continue;
    const glm::dvec2 u = move / glm::length(move);
    int start = -1, arrive = -1;
    for (int f = f0; f <= f1; ++f) {
      const double along = glm::dot(added[f] - added[f0], u);
      if (start < 0 && along > 1.0) start = f;
      if (arrive < 0 && along > 0.9 * glm::length(move)) arrive = f;
    }
    ASSERT_GE(start, 0);
    ASSERT_GE(arrive, 0);
    EXPECT_GE(start - f0, std::lround(p.natural.head_latency * p.fps) - 1);  // frames
    EXPECT_GT(start, f0);                                                    // the eyes first
    EXPECT_GT(arrive, land);                                                 // the head last
    ++checked;
  }
  std::printf("%s: %d shifts timed\n", amc, checked);
  EXPECT_GE(checked, 2);
}

// On clips whose captured head stays fairly still between shifts: on the spinning dance and
// martial arts the rotation the AMC adds keeps moving, as the model cancels a quarter of the
// captured head's own fast motion, so a shift's own onset cannot be read from it, and the body's
// spin can bring the new object near where the eyes already look (no saccade then).
TEST(NaturalLayered, ShiftTimingFromTheWrittenMotionAndEyeFile) {
  // For each switch between the two objects: the eyes start on the switch frame and land first;
  // the rotation the AMC adds to the head starts toward the new object only after the head
  // latency and arrives after the eyes.
  shift_timing("07-walk.asf", "07_05-walk.amc");
  shift_timing("08.asf", "08_04.amc");
}

}  // namespace
}  // namespace glance
