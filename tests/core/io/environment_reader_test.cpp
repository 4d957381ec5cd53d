// .environment files: the thesis' line form, comments, sparse keys, and errors with file:line.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <glm/geometric.hpp>

#include "core/io/environment_reader.h"
#include "core/io/environment_track.h"

namespace glance {
namespace {

TEST(EnvironmentReader, ReadsObjectsKeysAndComments) {
  const char* text =
      "# the ball and a bee\n"
      "1 ball 0 1.5 -2 0.25   # trailing comment\n"
      "\n"
      "\t3\tbee\t1e1\t-0.5\t+7\t0\r\n"
      "5 ball 10 1.5 -2 0.75\n"
      "   # indented comment only\n"
      "2 bee 11 -0.5 7 0\n";
  auto env = parse_environment(text, "scene.environment");
  ASSERT_TRUE(env) << env.error().str();
  EXPECT_EQ(env->file, "scene.environment");
  ASSERT_EQ(env->objects.size(), 2u);
  const EnvironmentObject& ball = env->objects[0];
  EXPECT_EQ(ball.name, "ball");
  ASSERT_EQ(ball.keys.size(), 2u);
  EXPECT_EQ(ball.keys[0].frame, 1);
  EXPECT_DOUBLE_EQ(ball.keys[0].position.x, 0.0);
  EXPECT_DOUBLE_EQ(ball.keys[0].position.y, 1.5);
  EXPECT_DOUBLE_EQ(ball.keys[0].position.z, -2.0);
  EXPECT_DOUBLE_EQ(ball.keys[0].radius, 0.25);
  EXPECT_EQ(ball.keys[1].frame, 5);
  EXPECT_DOUBLE_EQ(ball.keys[1].radius, 0.75);
  const EnvironmentObject& bee = env->objects[1];
  EXPECT_EQ(bee.name, "bee");
  ASSERT_EQ(bee.keys.size(), 2u);
  // Keys are sorted by frame though the file lists frame 3 first.
  EXPECT_EQ(bee.keys[0].frame, 2);
  EXPECT_DOUBLE_EQ(bee.keys[0].position.x, 11.0);
  EXPECT_EQ(bee.keys[1].frame, 3);
  EXPECT_DOUBLE_EQ(bee.keys[1].position.x, 10.0);
  EXPECT_DOUBLE_EQ(bee.keys[1].position.z, 7.0);
}

TEST(EnvironmentReader, EmptyFileHasNoObjects) {
  auto env = parse_environment("# nothing here\n\n", "e.environment");
  ASSERT_TRUE(env);
  EXPECT_TRUE(env->objects.empty());
}

struct BadCase {
  const char* text;
  int line;
  const char* fragment;
};

TEST(EnvironmentReader, BadLinesNameFileLineAndProblem) {
  const BadCase cases[] = {
      {"1 ball 0 0 0\n", 1, "expected 6 fields"},
      {"# ok\n1 ball 0 0 0 1 9\n", 2, "got 7"},
      {"1 ball 0 0 0 1\n1.5 ball 0 0 0 1\n", 2, "integer frame"},
      {"x ball 0 0 0 1\n", 1, "integer frame"},
      {"-3 ball 0 0 0 1\n", 1, "out of range"},
      {"1 ball 0 zero 0 1\n", 1, "for y"},
      {"1 ball 0 0 nan 1\n", 1, "for z"},
      {"1 ball 0 0 0 inf\n", 1, "for size"},
      {"1 ball 0 0 0 -1\n", 1, "size must be >= 0"},
      {"1 ball 0 0 0 1\n2 bee 0 0 0 1\n\n1 ball 3 0 0 1\n", 4, "listed twice for frame 1"},
  };
  for (const BadCase& c : cases) {
    auto env = parse_environment(c.text, "bad.environment");
    ASSERT_FALSE(env) << c.text;
    EXPECT_EQ(env.error().file, "bad.environment");
    EXPECT_EQ(env.error().line, c.line) << c.text;
    EXPECT_NE(env.error().message.find(c.fragment), std::string::npos)
        << c.text << " -> " << env.error().message;
    EXPECT_EQ(env.error().str().rfind("bad.environment:" + std::to_string(c.line) + ": ", 0), 0u)
        << env.error().str();
  }
}

TEST(EnvironmentReader, MissingFileIsAnError) {
  auto env = load_environment("/nonexistent/dir/scene.environment");
  ASSERT_FALSE(env);
  EXPECT_NE(env.error().str().find("/nonexistent/dir/scene.environment"), std::string::npos);
}

TEST(EnvironmentTrack, InterpolatesSparseKeysAndLimitsPresence) {
  // ball keyed at frames 2 and 6 only: x goes 0 -> 8, radius 1 -> 3.
  auto env = parse_environment("2 ball 0 1 2 1\n6 ball 8 1 2 3\n", "e");
  ASSERT_TRUE(env);
  const std::vector<int> numbers = {1, 2, 3, 4, 5, 6, 7};
  EnvironmentTrack t = sample_environment(*env, numbers, 120.0);
  ASSERT_EQ(t.object_count, 1);
  ASSERT_EQ(t.frame_count, 7);
  EXPECT_EQ(t.names[0], "ball");
  const int present[] = {0, 1, 1, 1, 1, 1, 0};
  for (int f = 0; f < 7; ++f) EXPECT_EQ(t.frame(f).present[0], present[f]) << f;
  // frame 4 is halfway: x = 4, radius 2; frame 3: x = 2, radius 1.5.
  EXPECT_DOUBLE_EQ(t.frame(3).position[0].x, 4.0);
  EXPECT_DOUBLE_EQ(t.frame(3).radius[0], 2.0);
  EXPECT_DOUBLE_EQ(t.frame(2).position[0].x, 2.0);
  EXPECT_DOUBLE_EQ(t.frame(2).position[0].y, 1.0);
  EXPECT_DOUBLE_EQ(t.frame(2).radius[0], 1.5);
  // 2 units per frame at 120 fps = 240 units/s, inside (central) and at the ends (one-sided).
  for (int f = 1; f <= 5; ++f) {
    EXPECT_DOUBLE_EQ(t.frame(f).velocity[0].x, 240.0) << f;
    EXPECT_DOUBLE_EQ(t.frame(f).velocity[0].y, 0.0);
  }
  EXPECT_DOUBLE_EQ(t.frame(0).velocity[0].x, 0.0);
}

TEST(EnvironmentTrack, VelocityIsCentralInsideOneSidedAtEnds) {
  // x = 0, 1, 4, 9 at frames 10..13 (accelerating), 30 fps.
  auto env = parse_environment("10 b 0 0 0 1\n11 b 1 0 0 1\n12 b 4 0 0 1\n13 b 9 0 0 1\n", "e");
  ASSERT_TRUE(env);
  EnvironmentTrack t = sample_environment(*env, {10, 11, 12, 13}, 30.0);
  EXPECT_DOUBLE_EQ(t.frame(0).velocity[0].x, (1.0 - 0.0) * 30.0);        // forward difference
  EXPECT_DOUBLE_EQ(t.frame(1).velocity[0].x, (4.0 - 0.0) / 2.0 * 30.0);  // central
  EXPECT_DOUBLE_EQ(t.frame(2).velocity[0].x, (9.0 - 1.0) / 2.0 * 30.0);
  EXPECT_DOUBLE_EQ(t.frame(3).velocity[0].x, (9.0 - 4.0) * 30.0);  // backward difference
}

TEST(EnvironmentTrack, HonoursGapsInFrameNumbersAndSingleFrameObjects) {
  auto env = parse_environment("0 b 0 0 0 1\n10 b 10 0 0 1\n5 once 1 2 3 4\n", "e");
  ASSERT_TRUE(env);
  // Clip frames numbered 0, 5, 10: steps of 5 frames = 5 units, at 100 fps -> 100 units/s.
  EnvironmentTrack t = sample_environment(*env, {0, 5, 10}, 100.0);
  for (int f = 0; f < 3; ++f) EXPECT_DOUBLE_EQ(t.frame(f).velocity[0].x, 100.0) << f;
  EXPECT_EQ(t.frame(0).present[1], 0);
  EXPECT_EQ(t.frame(1).present[1], 1);
  EXPECT_EQ(t.frame(2).present[1], 0);
  EXPECT_DOUBLE_EQ(t.frame(1).radius[1], 4.0);
  EXPECT_DOUBLE_EQ(glm::length(t.frame(1).velocity[1]), 0.0);
}

TEST(EnvironmentTrack, EmptyTrackHasFramesButNoObjects) {
  EnvironmentTrack t = empty_environment_track(12);
  EXPECT_EQ(t.frame_count, 12);
  EXPECT_EQ(t.object_count, 0);
  EXPECT_EQ(t.frame(11).count, 0);
}

}  // namespace
}  // namespace glance

namespace glance {
namespace {

// Garbage never crashes the reader: each input parses or fails with a line inside the text.
TEST(EnvironmentReader, RandomTextParsesOrFailsCleanly) {
  std::mt19937 rng(5);
  const std::string alphabet = "0123456789 .-+eE#\t\r\nabx";
  int failures = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text;
    const int n = static_cast<int>(rng() % 120);
    for (int i = 0; i < n; ++i) text.push_back(alphabet[rng() % alphabet.size()]);
    if (trial % 3 == 0) text = std::to_string(rng() % 9) + " b 1 2 3 " + text;
    auto env = parse_environment(text, "r");
    if (env) continue;
    ++failures;
    const int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    EXPECT_GE(env.error().line, 1);
    EXPECT_LE(env.error().line, lines);
    EXPECT_FALSE(env.error().message.empty());
  }
  EXPECT_GT(failures, 100);
}

}  // namespace
}  // namespace glance
