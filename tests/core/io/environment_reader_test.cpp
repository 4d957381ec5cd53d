// .environment files: the thesis' line form, comments, sparse keys, and errors with file:line.

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <map>
#include <random>
#include <sstream>

#include <glm/geometric.hpp>

#include "core/io/environment_reader.h"
#include "core/io/environment_track.h"
#include "core/io/file_io.h"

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

namespace glance {
namespace {

// The key lines of an environment, read the plain way (whitespace, std::from_chars): per
// object name, its keys in the order of the lines.
std::map<std::string, std::vector<EnvironmentKey>> keys_read_plainly(const std::string& text) {
  std::map<std::string, std::vector<EnvironmentKey>> out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word[0] == '+' ? word.substr(1) : word);
    if (w.size() != 6) continue;
    EnvironmentKey k;
    double v[5];
    for (int i = 0; i < 5; ++i) {
      const std::string& t = i == 0 ? w[0] : w[static_cast<std::size_t>(i) + 1];
      std::from_chars(t.data(), t.data() + t.size(), v[i]);
    }
    k.frame = static_cast<int>(v[0]);
    k.position = {v[1], v[2], v[3]};
    k.radius = v[4];
    out[w[1]].push_back(k);
  }
  return out;
}

void expect_keys_read_plainly(const Environment& env, const std::string& text) {
  const auto plain = keys_read_plainly(text);
  ASSERT_EQ(env.objects.size(), plain.size());
  for (const EnvironmentObject& o : env.objects) {
    auto want = plain.at(o.name);
    std::stable_sort(
        want.begin(), want.end(),
        [](const EnvironmentKey& a, const EnvironmentKey& b) { return a.frame < b.frame; });
    ASSERT_EQ(o.keys.size(), want.size()) << o.name;
    for (std::size_t i = 0; i < want.size(); ++i) {
      const EnvironmentKey& a = o.keys[i];
      const EnvironmentKey& b = want[i];
      ASSERT_EQ(a.frame, b.frame) << o.name << " key " << i;
      const double got[] = {a.position.x, a.position.y, a.position.z, a.radius};
      const double exp[] = {b.position.x, b.position.y, b.position.z, b.radius};
      ASSERT_EQ(std::memcmp(got, exp, sizeof got), 0) << o.name << " frame " << a.frame;
    }
  }
}

// The usual key lines are read straight from the text, every other layout the general way:
// both give what a plain reading gives, on the benchmark's environment (16,305 key lines of
// five objects taking turns) and on the same lines laid out in every way the format allows.
TEST(EnvironmentReader, EveryLayoutOfKeyLinesReadsTheKeysOfAPlainReading) {
  const std::string original = *read_file(std::string(GLANCE_SOURCE_DIR) +
                                          "/tests/bench/data/five-moving-objects.environment");
  auto env = parse_environment(original, "five.environment");
  ASSERT_TRUE(env) << env.error().str();
  ASSERT_EQ(env->objects.size(), 5u);
  expect_keys_read_plainly(*env, original);

  std::mt19937 rng(11);
  std::string relaid;
  std::istringstream lines(original);
  int line_no = 0;
  for (std::string line; std::getline(lines, line);) {
    ++line_no;
    if (line.empty() || line[0] == '#' || rng() % 3 != 0) {
      relaid += line + "\n";
      continue;
    }
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    static const char* const gaps[] = {" ", "  ", "\t", " \t", "   "};
    std::string made = rng() % 5 == 0 ? " " : "";
    for (std::size_t i = 0; i < w.size(); ++i) {
      std::string t = w[i];
      if (i >= 2 && rng() % 4 == 0 && t[0] != '-') t = "+" + t;
      if (i >= 2 && rng() % 5 == 0) t += "000000000";  // long fractions
      if (i == 0 && rng() % 5 == 0) t = "00" + t;
      made += (i == 0 ? "" : gaps[rng() % 5]) + t;
    }
    switch (rng() % 6) {
      case 0:
        made += " # a comment";
        break;
      case 1:
        made += " \r";
        break;
      case 2:
        made += "\t";
        break;
      default:
        break;
    }
    relaid += made + "\n";
  }
  auto again = parse_environment(relaid, "relaid.environment");
  ASSERT_TRUE(again) << again.error().str();
  expect_keys_read_plainly(*again, relaid);
  // No line ending after the last line.
  relaid.pop_back();
  auto cut = parse_environment(relaid, "relaid.environment");
  ASSERT_TRUE(cut) << cut.error().str();
  expect_keys_read_plainly(*cut, relaid);
}

// A usual-looking key line that the general way refuses is refused, on its own line.
TEST(EnvironmentReader, ABadKeyLineAmongUsualOnesIsReportedOnItsLine) {
  std::string text = "# objects\n";
  for (int f = 1; f <= 40; ++f)
    for (const char* name : {"a", "b", "c"})
      text += std::to_string(f) + " " + name + " 1.5 -2.25 3 0.5\n";
  const int line = 1 + 3 * 20 + 2;  // frame 20, object b
  auto with = [&](const std::string& replacement) {
    std::string t = text;
    std::size_t at = 0;
    for (int i = 1; i < line; ++i) at = t.find('\n', at) + 1;
    t.replace(at, t.find('\n', at) - at, replacement);
    return parse_environment(t, "e");
  };
  struct Case {
    const char* line;
    const char* message;
  } cases[] = {{"20 b 1.5 -2.25 3 -0.5", "size must be >= 0"},
               {"20 b 1.5 -2.25 3", "expected 6 fields"},
               {"20 b 1.5 -2.25 3 0.5 7", "expected 6 fields"},
               {"20 b 1.5 x 3 0.5", "expected a finite number for y"},
               {"20 b 1.5 -2.25 3 1e999", "expected a finite number for size"},
               {"123456789012 b 1 2 3 0.5", "out of range"},
               {"2x b 1 2 3 0.5", "expected an integer frame number"},
               {"200000000 b 1 2 3 0.5", "out of range"},
               {"20 a 1.5 -2.25 3 0.5", "listed twice for frame 20"}};
  for (const Case& c : cases) {
    auto env = with(c.line);
    ASSERT_FALSE(env) << c.line;
    EXPECT_EQ(env.error().line, line) << c.line << ": " << env.error().str();
    EXPECT_NE(env.error().message.find(c.message), std::string::npos) << env.error().str();
  }
}

}  // namespace
}  // namespace glance
