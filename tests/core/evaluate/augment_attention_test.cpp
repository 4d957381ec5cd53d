// Attention on real clips: on every frame the fixated object is the one eq. 2.1 picks among the
// objects in the field of view, recomputed here with atan2 from the captured pose; with one
// term alone the biggest / nearest / fastest object in view wins; objects enter and leave.

#include <gtest/gtest.h>

#include <string>

#include "core/evaluate/augment.h"
#include "core/gaze/head_frame.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_reader.h"
#include "core/io/environment_track.h"
#include "tests/core/evaluate/augment_test_support.h"
#include "tests/core/gaze/gaze_test_support.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

struct Term {
  const char* name;
  double k1, k2, k3;
};

class AttentionOnClip : public ::testing::TestWithParam<const char*> {};

TEST_P(AttentionOnClip, FixationIsTheHeaviestObjectInView) {
  const std::string clip = GetParam();
  const std::string asf = clip == "nonCMU-tabs.amc" ? "nonCMU-tabs.asf" : "07-walk.asf";
  auto s = load_asf(test::shared_path("mocap/" + asf));
  ASSERT_TRUE(s);
  auto m = load_amc(test::shared_path("mocap/" + clip), *s);
  ASSERT_TRUE(m);
  auto head = build_head_frame(*s, GazeParams{});
  ASSERT_TRUE(head);
  const HeadFrame& h = *head;
  auto env = parse_environment(test::orbit_environment(*s, *m, h), "orbit.environment");
  ASSERT_TRUE(env);
  const EnvironmentTrack objects = sample_environment(*env, m->frame_numbers, 120.0);
  const double L = h.length;

  const Term terms[] = {{"all", 1, 1, 1}, {"size", 1, 0, 0}, {"near", 0, 1, 0}, {"fast", 0, 0, 1}};
  for (const Term& term : terms) {
    GazeParams p;
    p.k1 = term.k1, p.k2 = term.k2, p.k3 = term.k3;
    Motion out = *m;
    auto track = augment_motion(*s, objects, p, out);
    ASSERT_TRUE(track);
    int enter = 0, leave = 0, fixated = 0;
    bool was_in = false;
    for (int f = 0; f < m->frame_count(); ++f) {
      const test::BonePose pose = test::bone_pose(*s, h.bone, m->frame(f), m->angle_scale());
      const glm::dvec3 mid = pose.start + pose.rotation * h.eye_mid_offset;
      const EnvironmentFrame o = objects.frame(f);
      int want = -1;
      double best = -1.0;
      bool in[3] = {false, false, false};
      double dist[3], speed[3];
      for (int i = 0; i < o.count; ++i) {
        if (!o.present[i]) continue;
        const glm::dvec3 local = glm::transpose(pose.rotation) * (o.position[i] - mid);
        const double l = glm::dot(local, h.left), u = glm::dot(local, h.up);
        const double fw = glm::dot(local, h.forward);
        const double az = std::atan2(l, fw) / test::kDeg;
        const double el = std::atan2(u, std::hypot(l, fw)) / test::kDeg;
        in[i] = std::abs(az) <= 100.0 && std::abs(el) <= 60.0;
        dist[i] = glm::length(local);
        speed[i] = glm::length(o.velocity[i]);
        if (!in[i]) continue;
        const double w = p.k1 * o.radius[i] / (o.radius[i] + L) +
                         p.k2 * 10 * L / (dist[i] + 10 * L) + p.k3 * speed[i] / (speed[i] + 10 * L);
        if (w > best) best = w, want = i;
      }
      ASSERT_EQ(track->target[f], want) << term.name << " frame " << f;
      ASSERT_EQ(track->state[f] == GazeState::fixated, want >= 0);
      const bool orbit_in = in[0];
      enter += orbit_in && !was_in;
      leave += !orbit_in && was_in && f > 0;
      was_in = orbit_in;
      if (want < 0) continue;
      ++fixated;
      for (int i = 0; i < o.count; ++i) {
        if (!in[i] || i == want) continue;
        if (term.k1 == 0 && term.k2 == 0) {
          EXPECT_GE(speed[want], speed[i]);
        }
        if (term.k1 == 0 && term.k3 == 0) {
          EXPECT_LE(dist[want], dist[i]);
        }
        if (term.k2 == 0 && term.k3 == 0) {
          EXPECT_GE(o.radius[want], o.radius[i]);
        }
      }
    }
    EXPECT_GT(fixated, 0) << term.name;
    EXPECT_GE(enter, 1) << term.name;  // the orbiting object came into view ...
    EXPECT_GE(leave, 1) << term.name;  // ... and went out of it
  }
}

INSTANTIATE_TEST_SUITE_P(SharedClips, AttentionOnClip,
                         ::testing::Values("07_05-walk.amc", "nonCMU-tabs.amc"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace glance
