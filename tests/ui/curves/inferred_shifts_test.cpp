// The curves panel where the gaze was inferred from the motion, on a real clip: the track's
// bands are exactly the shifts the inference's detector finds (each named after the target it
// leads to), its speed lane is the detector's signal with the onset threshold, a hover in a
// band reads the shift's onset, end and amplitude, and none of it shows without inferred
// targets.

#include <gtest/gtest.h>

#include <algorithm>

#include <glm/trigonometric.hpp>

#include "core/gaze/infer/inferred_gaze.h"
#include "core/gaze/infer/scene_inference.h"
#include "tests/ui/curves/martial_arts_scene.h"
#include "ui/curves/curve_layout.h"
#include "ui/curves/curve_panel_draw.h"
#include "ui/curves/curve_track.h"

namespace glance::curves {
namespace {

class InferredCurves : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(test_clips::martial_arts_for_inference());
    plain_ = new CurveTrack;
    ASSERT_TRUE(compute_curve_track(*scene_, 0, *plain_).ok());
    auto inferred = add_inferred_gaze(*scene_);
    ASSERT_TRUE(inferred) << inferred.error().str();
    inferred_ = new InferredGaze(std::move(inferred->front()));
    track_ = new CurveTrack;
    ASSERT_TRUE(compute_curve_track(*scene_, 0, *track_).ok());
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete plain_;
    delete inferred_;
    delete track_;
  }
  static Scene* scene_;
  static CurveTrack* plain_;       // before the inference
  static InferredGaze* inferred_;  // what add_inferred_gaze() found
  static CurveTrack* track_;       // after it
};

Scene* InferredCurves::scene_ = nullptr;
CurveTrack* InferredCurves::plain_ = nullptr;
InferredGaze* InferredCurves::inferred_ = nullptr;
CurveTrack* InferredCurves::track_ = nullptr;

TEST_F(InferredCurves, BandsAreTheDetectorsShiftsWithTheirTargets) {
  const CurveTrack& t = *track_;
  ASSERT_TRUE(t.inferred);
  // The detector run here on the clip's own signal.
  std::vector<GazeShift> shifts;
  detect_shifts(inferred_->signal, scene_->characters[0].params.natural, shifts);
  ASSERT_GE(shifts.size(), 10u) << "the martial arts clip turns its head often";
  ASSERT_EQ(t.shifts.size(), shifts.size());
  for (std::size_t k = 0; k < shifts.size(); ++k) {
    EXPECT_EQ(t.shifts[k].frames, (FrameSpan{shifts[k].onset, shifts[k].end})) << k;
    EXPECT_EQ(t.shifts[k].peak, shifts[k].peak) << k;
    EXPECT_DOUBLE_EQ(t.shifts[k].amplitude, glm::degrees(shifts[k].amplitude)) << k;
  }
  // Each fixation's shift names its target (gaze1, gaze2, ... in time order).
  ASSERT_FALSE(inferred_->fixations.empty());
  for (const InferredFixation& f : inferred_->fixations) {
    const auto band = std::find_if(t.shifts.begin(), t.shifts.end(), [&](const ShiftBand& b) {
      return b.frames.first == f.shift.onset;
    });
    ASSERT_NE(band, t.shifts.end()) << f.name;
    EXPECT_EQ(band->target, f.name);
  }
  // The speed lane's signal is the detector's, in degrees per second, with its threshold.
  ASSERT_EQ(t.shift_speed.size(), static_cast<std::size_t>(t.frame_count));
  for (int f = 0; f < t.frame_count; f += 7)
    EXPECT_DOUBLE_EQ(t.shift_speed[f], glm::degrees(inferred_->signal.speed[f])) << f;
  EXPECT_EQ(t.onset_velocity, NaturalParams{}.infer_onset_velocity);
  // Every shift starts where the speed rises through the threshold.
  for (const ShiftBand& b : t.shifts) {
    const auto peak = std::max_element(t.shift_speed.begin() + b.frames.first,
                                       t.shift_speed.begin() + b.frames.last + 1);
    EXPECT_GE(*peak, t.onset_velocity);
  }
}

TEST_F(InferredCurves, NothingShowsWithoutInferredTargets) {
  EXPECT_FALSE(plain_->inferred);
  EXPECT_TRUE(plain_->shifts.empty());
  EXPECT_TRUE(plain_->shift_speed.empty());
  CurveLayout layout;
  layout_curves(*plain_, {-0.5, plain_->frame_count - 0.5}, 1600, 600, layout);
  EXPECT_EQ(layout.lane_of(LaneKind::head_speed), -1);
  // With them, a speed lane between the blink and the target rows.
  layout_curves(*track_, {-0.5, track_->frame_count - 0.5}, 1600, 600, layout);
  const int l = layout.lane_of(LaneKind::head_speed);
  ASSERT_GT(l, layout.lane_of(LaneKind::blink));
  EXPECT_EQ(layout.lanes[static_cast<std::size_t>(l) + 1].kind, LaneKind::target);
  EXPECT_GT(layout.lanes[static_cast<std::size_t>(l)].hi, track_->onset_velocity);
  // Renaming the targets (no longer gaze1, gaze2, ...) takes the bands away.
  Scene renamed = *scene_;
  for (EnvironmentObject& o : renamed.environment.objects) o.name = "seen-" + o.name;
  sample_scene_environment(renamed);
  CurveTrack t;
  ASSERT_TRUE(compute_curve_track(renamed, 0, t).ok());
  EXPECT_FALSE(t.inferred);
  EXPECT_TRUE(t.shifts.empty());
}

TEST_F(InferredCurves, HoverInABandReadsTheShift) {
  const CurveTrack& t = *track_;
  CurveLayout layout;
  layout_curves(t, {-0.5, t.frame_count - 0.5}, 1600, 600, layout);
  const ShiftBand& b = t.shifts[t.shifts.size() / 2];
  const int k = static_cast<int>(t.shifts.size() / 2);
  const int mid = (b.frames.first + b.frames.last) / 2;
  EXPECT_EQ(shift_at(t, mid), k);
  EXPECT_EQ(shift_at(t, b.frames.first), k);
  EXPECT_EQ(shift_at(t, b.frames.last), k);
  EXPECT_NE(shift_at(t, b.frames.last + 1), k);
  const Lane& lane = layout.lanes[static_cast<std::size_t>(layout.lane_of(LaneKind::head_speed))];
  const float x = layout.x_of_frame(mid), y = 0.5f * (lane.top + lane.bottom);
  const std::vector<std::string> lines = hover_lines(t, layout, x, y);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NE(lines[1].find("head speed on torso"), std::string::npos) << lines[1];
  const int f = layout.frame_index_at(x, t.frame_count);
  ASSERT_EQ(shift_at(t, f), k);
  const std::string want = "shift " + std::to_string(k + 1) +
                           (b.target.empty() ? "" : " to " + b.target) + ": onset " +
                           std::to_string(t.frame_numbers[b.frames.first]) + " (" +
                           format_seconds(b.frames.first / t.fps) + "), end " +
                           std::to_string(t.frame_numbers[b.frames.last]) + " (" +
                           format_seconds(b.frames.last / t.fps) + ")";
  EXPECT_EQ(lines[2].substr(0, want.size()), want) << lines[2];
  char amplitude[32];
  std::snprintf(amplitude, sizeof amplitude, ", %.1f\xc2\xb0", b.amplitude);
  EXPECT_EQ(lines[2].substr(want.size()), amplitude);
  // Between two shifts, no shift line.
  for (std::size_t j = 0; j + 1 < t.shifts.size(); ++j) {
    const int gap = t.shifts[j].frames.last + 1;
    if (gap >= t.shifts[j + 1].frames.first) continue;
    EXPECT_EQ(shift_at(t, gap), -1);
    EXPECT_EQ(hover_lines(t, layout, layout.x_of_frame(gap), y).size(), 2u);
    break;
  }
}

}  // namespace
}  // namespace glance::curves
