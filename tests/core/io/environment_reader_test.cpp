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

// Each case fails on its line, with its fragment in the message, as "bad.environment:line: ...".
template <std::size_t N>
void expect_bad(const BadCase (&cases)[N]) {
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
      // Past the binary check's first 4 KiB, but written back they could fall inside them.
      {"1 ball 0 0 0 1\n2 b\x0fll 0 0 0 1\n", 2, "object name 'b\x0fll' holds a control byte"},
  };
  expect_bad(cases);
}

TEST(EnvironmentReader, ReadsAttachLinesWithAndWithoutRange) {
  const char* text =
      "# carried things\n"
      "attach ball rhand 0 -14 0.5 1.2\n"
      "1 lamp -26 34 42 3\n"
      "\tattach  cup  alice/lhand  +1e-1  2  -3.25  0   40 60 # a comment\r\n"
      "9 lamp -26 34 42 3\n";
  auto env = parse_environment(text, "carry.environment");
  ASSERT_TRUE(env) << env.error().str();
  ASSERT_EQ(env->objects.size(), 3u);
  const EnvironmentObject& ball = env->objects[0];
  EXPECT_EQ(ball.name, "ball");
  EXPECT_EQ(ball.line, 2);
  ASSERT_TRUE(ball.attached());
  EXPECT_TRUE(ball.keys.empty());
  EXPECT_EQ(ball.attachment->bone, "rhand");
  EXPECT_EQ(ball.attachment->offset, glm::dvec3(0.0, -14.0, 0.5));
  EXPECT_EQ(ball.attachment->radius, 1.2);
  EXPECT_FALSE(ball.attachment->ranged);
  const EnvironmentObject& lamp = env->objects[1];
  EXPECT_FALSE(lamp.attached());
  EXPECT_EQ(lamp.line, 3);
  EXPECT_EQ(lamp.keys.size(), 2u);
  const EnvironmentObject& cup = env->objects[2];
  EXPECT_EQ(cup.line, 4);
  ASSERT_TRUE(cup.attached());
  EXPECT_EQ(cup.attachment->bone, "alice/lhand");
  EXPECT_EQ(cup.attachment->offset, glm::dvec3(0.1, 2.0, -3.25));
  EXPECT_EQ(cup.attachment->radius, 0.0);
  EXPECT_TRUE(cup.attachment->ranged);
  EXPECT_EQ(cup.attachment->first, 40);
  EXPECT_EQ(cup.attachment->last, 60);
}

TEST(EnvironmentReader, KeepsTheLeadingCommentBlockAsHeader) {
  // Blank lines before the first comment and after the last are not kept; those between
  // comments are, as written; CR is dropped; comments after the first data line are not.
  const char* text =
      "\n"
      "# Objects of the test\r\n"
      "  # indented, trailing space \n"
      "\n"
      " \t\n"
      "#no space\n"
      "\n"
      "1 ball 0 0 0 1\n"
      "# after the data\n"
      "2 ball 0 0 0 1\n";
  auto env = parse_environment(text, "h.environment");
  ASSERT_TRUE(env) << env.error().str();
  EXPECT_EQ(env->header,
            "# Objects of the test\n  # indented, trailing space \n\n \t\n#no space\n");
  ASSERT_EQ(env->objects.size(), 1u);
  EXPECT_EQ(env->objects[0].line, 8);
  auto bare = parse_environment("1 ball 0 0 0 1\n# late\n", "b.environment");
  ASSERT_TRUE(bare);
  EXPECT_EQ(bare->header, "");
  auto only = parse_environment("# a\n\n# b", "o.environment");
  ASSERT_TRUE(only);
  EXPECT_EQ(only->header, "# a\n\n# b\n");
  EXPECT_TRUE(only->objects.empty());
  // Every CR that ends a line goes: written back, a kept one would end the line instead.
  auto crs = parse_environment("# a\r\r\n\r\r\n# b\r\r\r\n1 ball 0 0 0 1\n", "c.environment");
  ASSERT_TRUE(crs);
  EXPECT_EQ(crs->header, "# a\n\n# b\n");
}

TEST(EnvironmentReader, BadAttachLinesNameFileLineAndProblem) {
  const BadCase cases[] = {
      {"attach ball rhand 0 0 0\n", 1,
       "expected 7 fields 'attach <name> <bone> <dx> <dy> <dz> "
       "<size>' or 9 fields 'attach <name> <bone> <dx> <dy> <dz> "
       "<size> <first> <last>', got 6"},
      {"# c\nattach ball rhand 0 0 0 1 5\n", 2, "got 8"},
      {"attach ball rhand 0 0 0 1 5 6 7\n", 1, "got 10"},
      {"attach ball rhand nan 0 0 1\n", 1, "expected a finite number for dx, got 'nan'"},
      {"attach ball rhand 0 inf 0 1\n", 1, "expected a finite number for dy, got 'inf'"},
      {"attach ball rhand 0 0 1e999 1\n", 1, "expected a finite number for dz, got '1e999'"},
      {"attach ball rhand 0 0 0 x\n", 1, "expected a finite number for size"},
      {"attach ball rhand 0 0 0 -0.5\n", 1, "size must be >= 0, got '-0.5'"},
      {"attach ball rhand 0 0 0 1 a 9\n", 1, "expected an integer frame number, got 'a'"},
      {"attach ball rhand 0 0 0 1 3 -9\n", 1, "out of range"},
      {"attach ball rhand 0 0 0 1 50 10\n", 1, "first frame 50 is after last frame 10"},
      {"attach ball rh\x7f 0 0 0 1\n", 1, "bone 'rh\x7f' holds a control byte"},
      {"attach ball rhand 0 0 0 1\n\nattach ball lhand 0 0 0 1\n", 3,
       "object 'ball' attached twice (also on line 1)"},
      {"1 ball 0 0 0 1\n2 ball 0 0 0 1\nattach ball rhand 0 0 0 1\n", 3,
       "object 'ball' is keyed (line 1), so it cannot also be attached"},
      {"1 pot 0 0 0 1\nattach ball rhand 0 0 0 1\n5 pot 0 0 0 1\n7 ball 0 0 0 1\n", 4,
       "object 'ball' is attached (line 2), so it cannot also have keys"},
      // The next key line's object is guessed from the last one: the guess is checked too.
      {"attach ball rhand 0 0 0 1\n1 pot 0 0 0 1\n1 ball 0 0 0 1\n", 3,
       "object 'ball' is attached (line 1)"},
  };
  expect_bad(cases);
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

TEST(EnvironmentTrack, HonoursGapsInFrameNumbersAndObjectsListedOnce) {
  auto env = parse_environment("0 b 0 0 0 1\n10 b 10 0 0 1\n5 once 1 2 3 4\n", "e");
  ASSERT_TRUE(env);
  // Clip frames numbered 0, 5, 10: steps of 5 frames = 5 units, at 100 fps -> 100 units/s.
  EnvironmentTrack t = sample_environment(*env, {0, 5, 10}, 100.0);
  for (int f = 0; f < 3; ++f) EXPECT_DOUBLE_EQ(t.frame(f).velocity[0].x, 100.0) << f;
  // Listed once: static, on every frame (before and after its line too), at rest.
  for (int f = 0; f < 3; ++f) {
    EXPECT_EQ(t.frame(f).present[1], 1) << f;
    EXPECT_EQ(t.frame(f).position[1], glm::dvec3(1.0, 2.0, 3.0)) << f;
    EXPECT_DOUBLE_EQ(t.frame(f).radius[1], 4.0);
    EXPECT_DOUBLE_EQ(glm::length(t.frame(f).velocity[1]), 0.0);
  }
  // Listed twice: only from the first to the last of its frames.
  auto twice = parse_environment("5 b 1 2 3 4\n6 b 1 2 3 4\n", "e");
  ASSERT_TRUE(twice);
  EnvironmentTrack u = sample_environment(*twice, {4, 5, 6, 7}, 100.0);
  EXPECT_EQ(u.frame(0).present[0], 0);
  EXPECT_EQ(u.frame(1).present[0], 1);
  EXPECT_EQ(u.frame(2).present[0], 1);
  EXPECT_EQ(u.frame(3).present[0], 0);
}

TEST(EnvironmentTrack, AttachedObjectsGetTheirRowButStayAbsent) {
  auto env = parse_environment("1 b 0 0 0 1\n3 b 2 0 0 1\nattach c rhand 1 2 3 4\n", "e");
  ASSERT_TRUE(env);
  EnvironmentTrack t = sample_environment(*env, {1, 2, 3}, 120.0);
  ASSERT_EQ(t.object_count, 2);
  EXPECT_EQ(t.names, (std::vector<std::string>{"b", "c"}));
  for (int f = 0; f < 3; ++f) {
    EXPECT_EQ(t.frame(f).present[0], 1);
    EXPECT_EQ(t.frame(f).present[1], 0) << f;
    EXPECT_EQ(t.frame(f).position[1], glm::dvec3(0.0));
    EXPECT_EQ(t.frame(f).velocity[1], glm::dvec3(0.0));
  }
}

// Resampling one object in place gives the bits of a whole fresh sampling, whatever the row
// held before; an object that became attached is cleared.
TEST(EnvironmentTrack, OneObjectResampledInPlaceEqualsAFreshTrack) {
  auto env = parse_environment(
      "0 a 0 0 0 1\n10 a 10 3 -1 2\n4 b 1 1 1 1\n6 b 2 5 0.3 1.5\n9 b 7 0 0 1\n", "e");
  ASSERT_TRUE(env);
  const std::vector<int> numbers = {0, 2, 4, 5, 6, 8, 9, 10, 13};
  const EnvironmentTrack fresh = sample_environment(*env, numbers, 30.0);
  EnvironmentTrack t = fresh;
  for (auto& p : t.position) p = glm::dvec3(7.0);
  for (auto& v : t.velocity) v = glm::dvec3(-7.0);
  for (auto& r : t.radius) r = 9.0;
  for (auto& q : t.present) q = 1;
  for (int o = 0; o < 2; ++o) sample_environment_object(*env, o, numbers, 30.0, t);
  EXPECT_TRUE(t.position == fresh.position);
  EXPECT_TRUE(t.velocity == fresh.velocity);
  EXPECT_TRUE(t.radius == fresh.radius);
  EXPECT_TRUE(t.present == fresh.present);
  // fill_object_velocity alone rebuilds the velocities from positions and presence.
  for (auto& v : t.velocity) v = glm::dvec3(-7.0);
  for (int o = 0; o < 2; ++o) fill_object_velocity(t, o, numbers, 30.0);
  EXPECT_TRUE(t.velocity == fresh.velocity);
  Environment carried = *env;
  carried.objects[1].keys.clear();
  carried.objects[1].attachment = EnvironmentAttachment{};
  sample_environment_object(carried, 1, numbers, 30.0, t);
  for (int f = 0; f < t.frame_count; ++f) {
    EXPECT_EQ(t.frame(f).present[1], 0) << f;
    EXPECT_EQ(t.frame(f).position[1], glm::dvec3(0.0));
    EXPECT_EQ(t.frame(f).radius[1], 0.0);
    EXPECT_EQ(t.frame(f).present[0], fresh.frame(f).present[0]);
  }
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
    if (trial % 3 == 1) text = "attach b x 1 2 " + text;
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

namespace glance {
namespace {

TEST(EnvironmentReader, AControlByteInTheHeaderIsKeptAsAQuestionMark) {
  auto env = parse_environment("# made by\x05 hand\x7f\t ok\n1 a 0 0 0 1\n", "e");
  ASSERT_TRUE(env) << env.error().str();
  EXPECT_EQ(env->header, "# made by? hand?\t ok\n");
}

}  // namespace
}  // namespace glance
