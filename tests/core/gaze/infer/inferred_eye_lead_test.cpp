// The eyes synthesised for inferred targets lead the captured head: each saccade starts
// --head-latency before the head's detected onset, measured from the eyes of the output.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/evaluate/augment.h"
#include "core/gaze/infer/scene_inference.h"
#include "core/scene/scene_loader.h"
#include "tests/core/gaze/gaze_test_support.h"
#include "tests/core/gaze/infer/infer_truth.h"
#include "tests/core/gaze/natural/natural_test_support.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

// The first frame from `from` on which both eyes have come more than 1 deg closer to `target`
// than on the frame before (a saccade; the eyes' fixation and pursuit move far slower), or -1.
int saccade_onset(const GazeTrack& track, int from, int to, const glm::dvec3& target) {
  for (int i = std::max(from, 0); i + 1 <= to; ++i) {
    const GazeFrame a = track.get(i), b = track.get(i + 1);
    bool closer = true;
    for (int e = 0; e < 2; ++e)
      closer = closer && test::gaze_error(a, e, target) - test::gaze_error(b, e, target) > 1.0;
    if (closer) return i + 1;
  }
  return -1;
}

void check_lead(double latency) {
  GazeParams p;
  p.model = GazeModel::natural;
  p.natural.keep_head = 1.0;
  p.natural.head_latency = latency;
  auto scene = load_scene(
      {test::shared_path("mocap/07-walk.asf"), test::shared_path("mocap/07_05-walk.amc"), ""},
      SceneLoadOptions{p});
  ASSERT_TRUE(scene) << scene.error().str();
  // Four plays of the walk, so that it holds several shifts.
  Motion& m = scene->characters[0].motion;
  m = test::ping_pong(scene->characters[0].skeleton, m, 4);
  sample_scene_environment(*scene);
  auto inferred = add_inferred_gaze(*scene);
  ASSERT_TRUE(inferred) << inferred.error().str();
  auto results = augment_scene(*scene);
  ASSERT_TRUE(results) << results.error().str();
  const GazeTrack& track = results->front().track;
  const int lead = static_cast<int>(std::lround(latency * scene->fps));
  int measured = 0;
  for (const InferredFixation& f : inferred->front().fixations) {
    if (f.shift.onset - lead < 1) continue;
    // Only saccades of some size: a target the eyes already nearly point at needs none.
    const GazeFrame before = track.get(f.shift.onset - lead - 1);
    if (test::gaze_error(before, 0, f.target.position) < 10.0) continue;
    const int onset =
        saccade_onset(track, f.shift.onset - lead - 30, f.shift.end, f.target.position);
    std::printf("latency %.2f s: head onset %d, eyes start %d\n", latency, f.shift.onset, onset);
    // Within a frame: the saccade's speed rises from zero, so its first frame may move less.
    EXPECT_NEAR(onset, f.shift.onset - lead, 1) << f.name;
    ++measured;
  }
  EXPECT_GE(measured, 3);
}

TEST(InferredEyeLead, TheSaccadeStartsTheHeadLatencyBeforeTheHeadsOnset) {
  check_lead(0.05);
  check_lead(0.15);
}

}  // namespace
}  // namespace glance
