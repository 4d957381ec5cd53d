// Seeking a stateful model: the evaluator keeps the natural solver's state every
// kCheckpointFrames frames it passes, and a seek anywhere (back, or forward over frames passed
// before) steps from the nearest copy. Whatever the order of the seeks, every frame must be
// bit for bit what a run from frame 0 in order gives (the viewer shows what augment exports).

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/evaluate/gaze_evaluator.h"
#include "core/scene/scene_loader.h"

namespace glance {
namespace {

// What one evaluated frame shows: the gaze result and the channels, as raw bytes.
struct Shown {
  GazeFrame gaze;
  std::vector<double> channels;
};

Shown shown(const GazeEvaluator& g, int channels, int c = 0) {
  return {g.gaze(c), std::vector<double>(g.channels(c), g.channels(c) + channels)};
}

void expect_same_bits(const Shown& got, const Shown& want, int frame) {
  const GazeFrame &a = got.gaze, &b = want.gaze;
  EXPECT_EQ(a.state, b.state) << "frame " << frame;
  EXPECT_EQ(a.target, b.target) << "frame " << frame;
  EXPECT_EQ(std::memcmp(&a.fix, &b.fix, sizeof a.fix), 0) << "frame " << frame;
  EXPECT_EQ(std::memcmp(&a.head_yaw, &b.head_yaw, sizeof(double)), 0) << "frame " << frame;
  EXPECT_EQ(std::memcmp(a.eye_yaw, b.eye_yaw, sizeof a.eye_yaw), 0) << "frame " << frame;
  EXPECT_EQ(std::memcmp(a.eye_pitch, b.eye_pitch, sizeof a.eye_pitch), 0) << "frame " << frame;
  EXPECT_EQ(std::memcmp(&a.blink, &b.blink, sizeof(double)), 0) << "frame " << frame;
  ASSERT_EQ(got.channels.size(), want.channels.size());
  EXPECT_EQ(
      std::memcmp(got.channels.data(), want.channels.data(), got.channels.size() * sizeof(double)),
      0)
      << "frame " << frame;
}

TEST(SeekCheckpoints, NaturalModelSeeksGiveTheFramesOfARunFromFrameZero) {
  // CMU 07_05 (517 frames) with the pinned test's objects: the post, the flying ball, the lamp
  // of frames 200-350; the natural model shifts between them, blinks and saccades.
  const std::string mocap = std::string(GLANCE_SHARED_DIR) + "/mocap/";
  GazeParams params;
  params.model = GazeModel::natural;
  auto scene = load_scene(
      SceneFiles{mocap + "07-walk.asf", mocap + "07_05-walk.amc",
                 std::string(GLANCE_SOURCE_DIR) + "/tests/pinned/walk-objects.environment"},
      SceneLoadOptions{params});
  ASSERT_TRUE(scene) << scene.error().str();
  const int frames = scene->frame_count();
  ASSERT_EQ(frames, 517);
  const int channels = scene->characters[0].motion.channel_count;

  auto in_order = GazeEvaluator::create(*scene);
  ASSERT_TRUE(in_order) << in_order.error().str();
  in_order->keep_checkpoints(true);
  std::vector<Shown> want;
  int fixated = 0, blinking = 0;
  for (int f = 0; f < frames; ++f) {
    in_order->evaluate(f);
    want.push_back(shown(*in_order, channels));
    fixated += want.back().gaze.state == GazeState::fixated;
    blinking += want.back().gaze.blink > 0.0;
  }
  // The state matters here: the model fixates, and blinks (its random state carries over).
  ASSERT_GT(fixated, frames / 4);
  ASSERT_GT(blinking, 0);
  // Frames 0, 256 and 512 were passed: three checkpoints.
  EXPECT_EQ(in_order->checkpoint_count(),
            (frames + GazeEvaluator::kCheckpointFrames - 1) / GazeEvaluator::kCheckpointFrames);

  auto seeking = GazeEvaluator::create(*scene);
  ASSERT_TRUE(seeking);
  seeking->keep_checkpoints(true);
  // A jump to the end first (every frame stepped once, checkpoints kept on the way), then
  // seeks back and forth across checkpoints, onto them, just before and after them, and
  // frames in order after a seek.
  const std::vector<int> order = {516, 3,   300, 255, 256, 257, 511, 512, 0, 513,
                                  514, 100, 101, 102, 400, 399, 398, 516, 1, 260};
  for (int f : order) {
    seeking->evaluate(f);
    expect_same_bits(shown(*seeking, channels), want[static_cast<std::size_t>(f)], f);
  }
  EXPECT_EQ(seeking->checkpoint_count(), 3);
  // reset() (the objects moved) forgets them: they were states of the old objects.
  seeking->reset();
  EXPECT_EQ(seeking->checkpoint_count(), 0);
  seeking->evaluate(400);
  expect_same_bits(shown(*seeking, channels), want[400], 400);
  EXPECT_EQ(seeking->checkpoint_count(), 2);  // frames 0 and 256 passed again
}

TEST(SeekCheckpoints, ACrowdSeeksEachCharacterOnItsOwnCoreToTheFramesOfARunFromFrameZero) {
  // The street scene's sixteen characters (natural model, looking at each other and the car):
  // a long seek steps each character through the frames on its own, side by side with the
  // others, and keeps its part of every checkpoint on the way.
  GazeParams params;
  params.model = GazeModel::natural;
  auto scene = load_scene(
      SceneFiles{"", "", "", std::string(GLANCE_SOURCE_DIR) + "/assets/demo/street.scene"},
      SceneLoadOptions{params});
  ASSERT_TRUE(scene) << scene.error().str();
  const int frames = scene->frame_count();
  ASSERT_EQ(frames, 720);
  const int count = static_cast<int>(scene->characters.size());
  ASSERT_EQ(count, 16);
  auto in_order = GazeEvaluator::create(*scene);
  ASSERT_TRUE(in_order) << in_order.error().str();
  std::vector<std::vector<Shown>> want(static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    in_order->evaluate(f);
    for (int c = 0; c < count; ++c)
      want[f].push_back(shown(*in_order, scene->characters[c].motion.channel_count, c));
  }
  auto seeking = GazeEvaluator::create(*scene);
  ASSERT_TRUE(seeking);
  seeking->keep_checkpoints(true);
  // Far forward (0, 256 and 512 kept on the way), back onto and around checkpoints, short
  // seeks (stepped frame by frame) and long ones from a checkpoint.
  const std::vector<int> order = {700, 10, 300, 255, 256, 600, 0, 719, 40, 512, 513, 530, 2};
  for (int f : order) {
    seeking->evaluate(f);
    for (int c = 0; c < count; ++c) {
      SCOPED_TRACE(scene->characters[c].name);
      expect_same_bits(shown(*seeking, scene->characters[c].motion.channel_count, c), want[f][c],
                       f);
    }
    if (f == 700) {
      EXPECT_EQ(seeking->checkpoint_count(), 3);
    }
  }
  EXPECT_EQ(seeking->checkpoint_count(), 3);
  // After reset() (the car moved), a seek keeps the checkpoints again: 0 and 256.
  seeking->reset();
  seeking->evaluate(400);
  EXPECT_EQ(seeking->checkpoint_count(), 2);
  for (int c = 0; c < count; ++c)
    expect_same_bits(shown(*seeking, scene->characters[c].motion.channel_count, c), want[400][c],
                     400);
}

}  // namespace
}  // namespace glance
