// Outputs made while the gaze runs (glance-cli's augment): every format's bytes equal those
// written after the run, the streamed ones are made a stretch of frames at a time, each only
// once its frames are gazed, and a GazeProgress waiter wakes when the frames it waits for are
// published.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/evaluate/augment.h"
#include "core/evaluate/gaze_progress.h"
#include "core/io/amc_writer.h"
#include "core/io/eye_csv_writer.h"
#include "core/output/output_files.h"
#include "core/output/output_formats.h"
#include "tests/core/support/martial_arts_scene.h"
#include "tests/core/support/temp_files.h"

namespace glance {
namespace {

Scene martial_arts(GazeModel model) { return test::martial_arts_with_five_objects(model); }

// Every format a clip can have, into `dir`.
std::vector<OutputFile> every_output(const std::filesystem::path& dir) {
  std::vector<OutputFile> outputs;
  for (const char* name : {"amc", "eyes", "bvh", "gltf", "asf"}) {
    const OutputFormat* f = find_output_format(name);
    outputs.push_back({(dir / (std::string("clip") + f->suffix)).string(), f, 0});
  }
  return outputs;
}

class OutputsDuringGaze : public ::testing::TestWithParam<GazeModel> {};

TEST_P(OutputsDuringGaze, EveryFileHasTheBytesOfOneWrittenAfterTheRun) {
  // Every format (the AMC then carries the eye bones' lines), and the AMC and eye file alone.
  for (std::size_t formats : {std::size_t{5}, std::size_t{2}}) {
    // Folders of their own per model: ctest runs the models side by side.
    const std::string tag = std::to_string(static_cast<int>(GetParam()));
    const auto after_dir = test::fresh_dir("outputs_after_gaze" + tag);
    const auto during_dir = test::fresh_dir("outputs_during_gaze" + tag);
    std::vector<OutputFile> after = every_output(after_dir), during = every_output(during_dir);
    after.resize(formats);
    during.resize(formats);
    {
      Scene scene = martial_arts(GetParam());
      auto gaze = augment_scene_in_place(scene);
      ASSERT_TRUE(gaze) << gaze.error().str();
      auto written = write_outputs(scene, *gaze, after);
      ASSERT_TRUE(written) << written.error().str();
    }
    Scene scene = martial_arts(GetParam());
    auto run = SceneGazeRun::create(scene);
    ASSERT_TRUE(run) << run.error().str();
    GazeProgress progress(run->frame_counts());
    Expected<void> written;
    std::thread writer(
        [&] { written = write_outputs(scene, run->results(), during, 0.0, {}, &progress); });
    // The writers get a head start: any file made before its frames are gazed would differ.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    run->run(&progress);
    writer.join();
    ASSERT_TRUE(written) << written.error().str();
    for (std::size_t i = 0; i < formats; ++i) {
      const std::string want = test::slurp(after[i].path), got = test::slurp(during[i].path);
      EXPECT_GT(want.size(), 1000u) << after[i].path;
      EXPECT_TRUE(got == want) << during[i].path << " (of " << formats << " formats)";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, OutputsDuringGaze,
                         ::testing::Values(GazeModel::thesis, GazeModel::natural));

TEST(OutputsDuringGaze, StreamedContentsAskForEachStretchOfFramesBeforeMakingIt) {
  Scene scene = martial_arts(GazeModel::thesis);
  auto gaze = augment_scene_in_place(scene);
  ASSERT_TRUE(gaze) << gaze.error().str();
  const Motion& motion = scene.characters[0].motion;
  const int n = motion.frame_count();  // 3261
  std::vector<int> wanted;
  std::vector<int> expected;
  for (int f = 256; f < n; f += 256) expected.push_back(f);
  expected.push_back(n);
  // The AMC: each stretch of 256 frames is asked for before its lines are made.
  std::size_t made = 0;
  FileContent amc = amc_file_content(motion, scene.characters[0].skeleton, {}, 0,
                                     [&](int frames) { wanted.push_back(frames); });
  amc.consume([&](std::string_view p) { made += p.size(); });
  EXPECT_EQ(wanted, expected);
  EXPECT_EQ(made, format_amc(motion, scene.characters[0].skeleton).size());
  // The eye file, the same.
  wanted.clear();
  std::string eyes;
  FileContent csv = eye_csv_content((*gaze)[0].track, motion.frame_numbers, (*gaze)[0].target_names,
                                    false, [&](int frames) { wanted.push_back(frames); });
  csv.consume([&](std::string_view p) { eyes.append(p); });
  EXPECT_EQ(wanted, expected);
  EXPECT_EQ(eyes, format_eye_csv((*gaze)[0].track, motion.frame_numbers, (*gaze)[0].target_names));
}

TEST(GazeProgress, AWaiterWakesOnceItsFramesArePublished) {
  GazeProgress progress({100, 50});
  std::atomic<int> stage{0};
  std::thread waiter([&] {
    progress.wait_for(0, 60);
    stage = 1;
    progress.wait_for(1, 1000);  // more than the clip has: its whole clip
    stage = 2;
    progress.wait_all();
    stage = 3;
  });
  auto settle = [] { std::this_thread::sleep_for(std::chrono::milliseconds(30)); };
  settle();
  EXPECT_EQ(stage.load(), 0);
  progress.publish(0, 59);
  settle();
  EXPECT_EQ(stage.load(), 0);  // one frame short
  progress.publish(0, 64);
  settle();
  EXPECT_EQ(stage.load(), 1);
  progress.publish(1, 50);
  settle();
  EXPECT_EQ(stage.load(), 2);  // character 0 is not done yet
  progress.publish(0, 100);
  waiter.join();
  EXPECT_EQ(stage.load(), 3);
}

}  // namespace
}  // namespace glance
