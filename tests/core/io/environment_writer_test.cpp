// .environment text written back: the exact form of a hand-built environment, and every
// environment file of the project read, written and read again to the same bits.

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/environment_reader.h"
#include "core/io/environment_writer.h"
#include "core/io/file_io.h"

namespace glance {
namespace {

namespace fs = std::filesystem;

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool same_bits(const glm::dvec3& a, const glm::dvec3& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

// Whether `a` and `b` hold the same header, objects, keys and attachments, bit for bit (the
// file name and the objects' source lines aside).
::testing::AssertionResult same_content(const Environment& a, const Environment& b) {
  if (a.header != b.header)
    return ::testing::AssertionFailure() << "header '" << a.header << "' vs '" << b.header << "'";
  if (a.objects.size() != b.objects.size())
    return ::testing::AssertionFailure() << a.objects.size() << " vs " << b.objects.size();
  for (std::size_t o = 0; o < a.objects.size(); ++o) {
    const EnvironmentObject& x = a.objects[o];
    const EnvironmentObject& y = b.objects[o];
    if (x.name != y.name || x.keys.size() != y.keys.size() || x.attached() != y.attached())
      return ::testing::AssertionFailure() << "object " << o << " '" << x.name << "'";
    for (std::size_t k = 0; k < x.keys.size(); ++k)
      if (x.keys[k].frame != y.keys[k].frame ||
          !same_bits(x.keys[k].position, y.keys[k].position) ||
          !same_bits(x.keys[k].radius, y.keys[k].radius))
        return ::testing::AssertionFailure() << x.name << " key " << k;
    if (!x.attached()) continue;
    const EnvironmentAttachment& p = *x.attachment;
    const EnvironmentAttachment& q = *y.attachment;
    if (p.bone != q.bone || !same_bits(p.offset, q.offset) || !same_bits(p.radius, q.radius) ||
        p.ranged != q.ranged || p.first != q.first || p.last != q.last)
      return ::testing::AssertionFailure() << x.name << "'s attachment";
  }
  return ::testing::AssertionSuccess();
}

EnvironmentObject keyed(const std::string& name, std::vector<EnvironmentKey> keys) {
  EnvironmentObject o;
  o.name = name;
  o.keys = std::move(keys);
  return o;
}

EnvironmentObject attached(const std::string& name, const std::string& bone, glm::dvec3 offset,
                           double radius, bool ranged = false, int first = 0, int last = 0) {
  EnvironmentObject o;
  o.name = name;
  EnvironmentAttachment a;
  a.bone = bone;
  a.offset = offset;
  a.radius = radius;
  a.ranged = ranged;
  a.first = first;
  a.last = last;
  o.attachment = a;
  return o;
}

TEST(EnvironmentWriter, WritesAHandBuiltEnvironmentExactly) {
  Environment env;
  env.header = "# made by hand\n\n#  second\nnot yet a comment";
  env.objects.push_back(keyed("pot", {{1, {20.0, 2.5, 32.0}, 2.5}, {5, {20.0, 2.5, 32.0}, 2.5}}));
  env.objects.push_back(attached("ball", "rhand", {0.1, -14.0, 1e-20}, 1.2));
  env.objects.push_back(attached("cup", "alice/lhand", {1.0, -0.0, 1.0 / 3.0}, 0.5, true, 10, 20));
  // Shortest form: 1e+06 (5 characters) rather than 1000000.
  env.objects.push_back(keyed("bee", {{1, {-1.5, 0.0, 1e6}, 0.3}, {3, {2.0, 1e-7, 0.25}, 0.0}}));
  EXPECT_EQ(format_environment(env),
            "# made by hand\n"
            "\n"
            "#  second\n"
            "# not yet a comment\n"
            "1 pot 20 2.5 32 2.5\n"
            "attach ball rhand 0.1 -14 1e-20 1.2\n"
            "attach cup alice/lhand 1 -0 0.3333333333333333 0.5 10 20\n"
            "1 bee -1.5 0 1e+06 0.3\n"
            "3 bee 2 1e-07 0.25 0\n"
            "5 pot 20 2.5 32 2.5\n");
  EXPECT_EQ(format_environment(Environment{}), "");
}

// Reads `text`, writes it, reads it again: the same content, and the same text once written.
void expect_round_trip(const std::string& text, const std::string& name) {
  auto first = parse_environment(text, name);
  ASSERT_TRUE(first) << first.error().str();
  const std::string written = format_environment(*first);
  auto second = parse_environment(written, name);
  ASSERT_TRUE(second) << second.error().str() << "\n" << written;
  EXPECT_TRUE(same_content(*first, *second)) << name;
  EXPECT_EQ(format_environment(*second), written) << name;
}

TEST(EnvironmentWriter, EveryEnvironmentFileOfTheProjectReadsBackTheSame) {
  int files = 0, attached = 0;
  for (const char* folder : {"assets", "tests"})
    for (const auto& entry :
         fs::recursive_directory_iterator(fs::path(GLANCE_SOURCE_DIR) / folder)) {
      if (entry.path().extension() != ".environment") continue;
      auto text = read_file(entry.path().string());
      ASSERT_TRUE(text) << entry.path();
      SCOPED_TRACE(entry.path().string());
      expect_round_trip(*text, entry.path().string());
      auto env = parse_environment(*text, entry.path().string());
      ASSERT_TRUE(env);
      EXPECT_FALSE(env->header.empty());  // every file of the project starts with comments
      for (const EnvironmentObject& o : env->objects) attached += o.attached();
      ++files;
    }
  EXPECT_GE(files, 6);
  EXPECT_GE(attached, 1);  // the stick demo's ball
}

TEST(EnvironmentWriter, AttachLinesAndAwkwardNumbersReadBackBitForBit) {
  expect_round_trip(
      "# attach lines, ranged and not\n"
      "\n"
      "# and keys\n"
      "attach ball rhand 0.1 -14 1e-20 1.2\n"
      "attach cup alice/lhand 1.7976931348623157e308 -0 0.3333333333333333 0.5 10 20\n"
      "attach pin root 0 0 0 0 0 0\n"
      "3 key 0.30000000000000004 -0 2.2250738585072014e-308 1e300\n"
      "1 key 123456789.125 -9.999999999999999e-5 7 0\n"
      "2 other +5 6 7 8\n",
      "awkward.environment");
}

TEST(EnvironmentWriter, DirectivesFollowTheObjectsInTheirOrder) {
  const std::string text =
      "look 10 20 lamp\n"
      "1 lamp 0 60 400 3\n"
      "ignore 5 5 pot\n"
      "priority lamp 0.30000000000000004\n"
      "2 pot 1 2 3 0.5\n"
      "look 15 18 pot bob\n";
  const Environment env = parse_environment(text, "d.environment").value();
  ASSERT_EQ(env.directives.size(), 4u);
  EXPECT_EQ(env.directives[0].line, 1);
  EXPECT_EQ(env.directives[0].who, "");
  EXPECT_EQ(env.directives[1].kind, DirectiveKind::ignore);
  EXPECT_EQ(env.directives[2].factor, 0.30000000000000004);
  EXPECT_EQ(env.directives[3].who, "bob");  // only bob's gaze (a .scene's character)
  // Objects first, directives after them in file order: the later still wins on a frame.
  EXPECT_EQ(format_environment(env),
            "1 lamp 0 60 400 3\n"
            "2 pot 1 2 3 0.5\n"
            "look 10 20 lamp\n"
            "ignore 5 5 pot\n"
            "priority lamp 0.30000000000000004\n"
            "look 15 18 pot bob\n");
  expect_round_trip(text, "d.environment");
}

// The written form lists the attached objects first, then the keys frame by frame: a file
// already in that order keeps its objects' order (above), another one is reordered.
TEST(EnvironmentWriter, KeepsTheObjectOrderWhateverTheirKindsAndFirstFrames) {
  // Objects are numbered by their first line: each one's first line comes first, in order,
  // then the other keys frame by frame.
  auto env = parse_environment(
      "5 late 1 1 1 1\n1 early 2 2 2 2\nattach ball rhand 0 1 0 1\n6 late 1 1 1 1\n"
      "3 early 2 2 2 3\n",
      "e");
  ASSERT_TRUE(env) << env.error().str();
  const std::string written = format_environment(*env);
  EXPECT_EQ(written,
            "5 late 1 1 1 1\n"
            "1 early 2 2 2 2\n"
            "attach ball rhand 0 1 0 1\n"
            "3 early 2 2 2 3\n"
            "6 late 1 1 1 1\n");
  auto again = parse_environment(written, "e");
  ASSERT_TRUE(again);
  ASSERT_EQ(again->objects.size(), 3u);
  EXPECT_EQ(again->objects[0].name, "late");
  EXPECT_EQ(again->objects[1].name, "early");
  EXPECT_EQ(again->objects[2].name, "ball");
  EXPECT_TRUE(same_content(*env, *again));
}

}  // namespace
}  // namespace glance
