// Malformed files give one message naming the file, the line and what was expected; never a
// crash, a hang or a silently wrong skeleton.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_reader.h"
#include "core/io/file_io.h"
#include "core/io/scene_reader.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

std::string shared_text(const std::string& name) {
  return *read_file(test::shared_path("mocap/" + name));
}

Expected<Skeleton> asf(const std::string& text) {
  auto d = parse_asf(text, "bad.asf");
  if (!d) return d.error();
  return build_skeleton(*d);
}

const Skeleton& walk() {
  static Skeleton s = *load_asf(test::shared_path("mocap/07-walk.asf"));
  return s;
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

// 1-based line of the first occurrence of `needle`.
int line_of(const std::string& text, const std::string& needle) {
  size_t p = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(p), '\n'));
}

void expect_error(const Expected<Skeleton>& r, int line, const std::string& part) {
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().file, "bad.asf");
  EXPECT_EQ(r.error().line, line) << r.error().str();
  EXPECT_NE(r.error().str().find(part), std::string::npos) << r.error().str();
}

void expect_error(const Expected<Motion>& r, int line, const std::string& part) {
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().file, "bad.amc");
  EXPECT_EQ(r.error().line, line) << r.error().str();
  EXPECT_NE(r.error().str().find(part), std::string::npos) << r.error().str();
}

TEST(BadAsf, EmptyAndBlankFiles) {
  expect_error(asf(""), 0, "empty file");
  expect_error(asf("\n\n   \n# only a comment\n"), 4, "empty file");
}

TEST(BadAsf, UnknownDofNamesTheLineAndTheChoices) {
  std::string t = shared_text("07-walk.asf");
  std::string bad = replace_once(t, "dof rx ry rz", "dof rx rw rz");
  expect_error(asf(bad), line_of(t, "dof rx ry rz"),
               "unknown dof 'rw' (expected rx ry rz tx ty tz l)");
  EXPECT_EQ(asf(bad).error().str().rfind("bad.asf:", 0), 0u);
}

TEST(BadAsf, UnknownBoneInHierarchy) {
  std::string t = shared_text("07-walk.asf");
  std::string bad = replace_once(t, "lhumerus lradius", "lhumerus lradiusX");
  expect_error(asf(bad), line_of(t, "lhumerus lradius"), "unknown bone 'lradiusX'");
}

TEST(BadAsf, DuplicateBoneName) {
  std::string t = shared_text("07-walk.asf");
  std::string bad = replace_once(t, "name rfemur", "name lfemur");
  expect_error(asf(bad), line_of(t, "name rfemur") - 2, "duplicate bone name 'lfemur'");
}

TEST(BadAsf, CycleInHierarchy) {
  std::string t = shared_text("07-walk.asf");
  // thorax's parent becomes its own descendant.
  std::string bad = replace_once(t, "upperback thorax", "lowerneck thorax");
  ASSERT_FALSE(asf(bad));
  EXPECT_NE(asf(bad).error().message.find("cycle"), std::string::npos) << asf(bad).error().str();
  EXPECT_GT(asf(bad).error().line, 0);
}

TEST(BadAsf, NonNumericNanAndInfValues) {
  std::string t = shared_text("07-walk.asf");
  int ln = line_of(t, "length 7.");
  size_t p = t.find("length 7.");
  std::string line = t.substr(p, t.find('\n', p) - p);
  for (const char* v : {"seven", "nan", "inf", "1e999", "0x10"}) {
    std::string bad = replace_once(t, line, std::string("length ") + v);
    expect_error(asf(bad), ln, "length");
  }
}

TEST(BadAsf, BoneIdOutOfIntRange) {
  std::string t = shared_text("07-walk.asf");
  int ln = line_of(t, "id 2 ");
  for (const char* v : {"1e79", "-3000000000", "1000000001"})
    expect_error(asf(replace_once(t, "id 2 ", std::string("id ") + v + " ")), ln, "bone id");
  EXPECT_TRUE(asf(replace_once(t, "id 2 ", "id 1000000000 ")));
}

TEST(BadAsf, TruncatedAtManyOffsets) {
  std::string t = shared_text("07-walk.asf");
  for (size_t cut = 0; cut + 1 < t.size(); cut += 13) {
    auto r = asf(t.substr(0, cut));
    ASSERT_FALSE(r) << "cut at " << cut << " still loads";
    EXPECT_EQ(r.error().file, "bad.asf");
    EXPECT_FALSE(r.error().message.empty());
  }
}

TEST(BadAsf, BinaryGarbage) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    std::string g(4096, '\0');
    for (char& c : g) c = static_cast<char>(rng());
    auto r = asf(g);
    ASSERT_FALSE(r);
    EXPECT_GT(r.error().line, 0) << r.error().str();
  }
}

TEST(BadAsf, HundredMegabyteLine) {
  std::string t = shared_text("07-walk.asf");
  std::string bad = replace_once(t, ":name VICON", ":name VICON\n" + std::string(100u << 20, 'x'));
  auto r = asf(bad);
  expect_error(r, line_of(t, ":name VICON") + 1, "unexpected 'xxxx");
  EXPECT_LT(r.error().str().size(), 300u);
}

class BadAmc : public ::testing::Test {
 protected:
  std::string text = shared_text("07_05-walk.amc");
  Expected<Motion> parse(std::string t) { return parse_amc(std::move(t), walk(), "bad.amc"); }
};

TEST_F(BadAmc, EmptyAndHeaderOnly) {
  expect_error(parse(""), 0, "empty file");
  expect_error(parse(":FULLY-SPECIFIED\n:DEGREES\n"), 2, "no frames");
}

TEST_F(BadAmc, UnknownBone) {
  std::string bad = replace_once(text, "\nlfemur ", "\nlfemurX ");
  expect_error(parse(bad), line_of(text, "\nlfemur ") + 1,
               "unknown bone 'lfemurX' (not in the skeleton)");
}

TEST_F(BadAmc, WrongNumberOfValues) {
  size_t p = text.find("\nlfemur ");
  size_t e = text.find('\n', p + 1);
  std::string bad = text.substr(0, e) + " 1.5" + text.substr(e);
  expect_error(parse(bad), line_of(text, "\nlfemur ") + 1,
               "bone 'lfemur' has 4 value(s), expected 3 (dof rx ry rz)");
  std::string fewer = text.substr(0, text.rfind(' ', e)) + text.substr(e);
  expect_error(parse(fewer), line_of(text, "\nlfemur ") + 1, "has 2 value(s), expected 3");
}

TEST_F(BadAmc, NonNumericNanAndInf) {
  size_t p = text.find("\nltibia ");
  size_t e = text.find('\n', p + 1);
  int ln = line_of(text, "\nltibia ") + 1;
  for (const char* v : {"abc", "nan", "NaN", "inf", "-inf", "1e400", "--1"}) {
    std::string bad = text.substr(0, p) + "\nltibia " + v + text.substr(e);
    expect_error(parse(bad), ln,
                 std::string("bad value '") + v + "' for ltibia.rx (expected a finite number)");
  }
}

TEST_F(BadAmc, SkeletonThatDoesNotMatch) {
  auto other = load_asf(test::shared_path("mocap/nonCMU-tabs.asf"));
  ASSERT_TRUE(other);
  auto r = parse_amc(text, *other, "bad.amc");
  ASSERT_FALSE(r);
  // Both have a root; the first CMU name the other skeleton lacks is on line 6.
  EXPECT_EQ(r.error().str(), "bad.amc:6: unknown bone 'lowerback' (not in the skeleton)");
}

TEST_F(BadAmc, BoneBeforeFirstFrameAndDuplicates) {
  expect_error(parse(":DEGREES\nlfemur 1 2 3\n"), 2, "before the first frame number");
  std::string dup = replace_once(text, "\nlfemur ", "\nltibia 1\nlfemur ");
  expect_error(parse(dup), line_of(text, "\nltibia ") + 2, "'ltibia' listed twice in frame 1");
}

TEST_F(BadAmc, MissingBoneKeepsNeutralValueAndSaysSo) {
  size_t p = text.find("\nlfemur ");
  size_t e = text.find('\n', p + 1);
  auto r = parse(text.substr(0, p) + text.substr(e));
  ASSERT_TRUE(r) << r.error().str();
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("bone 'lfemur' missing from 1 frame(s) (first: frame 1)"),
            std::string::npos);
  int c = walk().channels(walk().find("lfemur")).first;
  EXPECT_EQ(r->frame(0)[c], 0.0);
  EXPECT_NE(r->frame(1)[c], 0.0);
}

TEST_F(BadAmc, TruncatedAtManyOffsets) {
  auto full = parse(text);
  ASSERT_TRUE(full);
  const int cc = full->channel_count;
  for (size_t cut = 1; cut < text.size(); cut += 997) {
    auto r = parse(text.substr(0, cut));
    if (!r) {
      EXPECT_EQ(r.error().file, "bad.amc");
      EXPECT_GT(r.error().line, 0) << r.error().str();
      continue;
    }
    // What loaded is the start of the clip; a cut frame is reported, never silent.
    ASSERT_LE(r->frame_count(), full->frame_count());
    int complete = r->warnings.empty() ? r->frame_count() : r->frame_count() - 1;
    EXPECT_TRUE(r->warnings.empty() || text[cut - 1] == '\n') << "cut at " << cut;
    for (int f = 0; f < complete - 1; ++f)
      for (int c = 0; c < cc; ++c) ASSERT_EQ(r->frame(f)[c], full->frame(f)[c]) << "cut " << cut;
  }
}

TEST_F(BadAmc, BinaryGarbage) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    std::string g(4096, '\0');
    for (char& c : g) c = static_cast<char>(rng() % 255 + 1);  // no NUL: must fail on content
    auto r = parse(g);
    ASSERT_FALSE(r);
    EXPECT_GT(r.error().line, 0);
  }
  expect_error(parse(std::string("1\nroot 0 0 0 0 0 0\n\0\0\0", 21)), 3, "binary data");
}

TEST_F(BadAmc, HundredMegabyteLine) {
  std::string line = "lfemur";
  line.reserve((100u << 20) + 10);
  while (line.size() < (100u << 20)) line += " 1.5";
  std::string bad = replace_once(text, "\nlfemur ", "\n" + line + "\nlfemur ");
  auto r = parse(std::move(bad));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("bone 'lfemur' has 26214"), std::string::npos)
      << r.error().str().substr(0, 200);
  EXPECT_LT(r.error().str().size(), 300u);
  std::string name(100u << 20, 'q');
  auto r2 = parse(replace_once(text, "\nlfemur ", "\n" + name + " "));
  ASSERT_FALSE(r2);
  EXPECT_LT(r2.error().str().size(), 300u);
}

TEST(BadFiles, MissingFilesAndFolders) {
  auto a = load_asf("/nonexistent/walk.asf");
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().str(), "/nonexistent/walk.asf: cannot open: No such file or directory");
  auto b = load_asf("/tmp");
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().str().find("is a directory"), std::string::npos);
  auto m = load_amc("/nonexistent/walk.amc", walk());
  ASSERT_FALSE(m);
  EXPECT_NE(m.error().str().find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace glance

namespace glance {
namespace {

// A PNG's first bytes and more control bytes: binary without a single NUL.
std::string png_like() {
  std::string s = "\x89PNG\r\n\x1a\n";
  for (int i = 0; i < 64; ++i) s += static_cast<char>("\x01\x02\x1b\x7f\x10\x05\x89\xff"[i % 8]);
  return s + "\nIHDR more\n";
}

TEST(BinaryInput, EveryReaderSaysBinaryDataNamingTheLine) {
  const std::string bin = png_like();
  auto a = parse_asf(bin, "x.asf");
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().str(), "x.asf:2: binary data (expected ASF text)");
  auto m = parse_amc(bin, walk(), "x.amc");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().str(), "x.amc:2: binary data (expected AMC text)");
  auto e = parse_environment(bin, "x.environment");
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().str(), "x.environment:2: binary data (expected environment text)");
  auto s = parse_scene(bin, "x.scene");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().str(), "x.scene:2: binary data (expected scene text)");
  // A NUL anywhere, on its line.
  auto z = parse_environment(std::string("1 a 0 0 0 1\n2 a 0\0 0 0 1\n", 24), "z.environment");
  ASSERT_FALSE(z);
  EXPECT_EQ(z.error().str(), "z.environment:2: binary data (expected environment text)");
  // Text with a Latin-1 or UTF-8 comment and a stray tab or form feed is still text.
  auto latin = parse_environment("# caf\xe9 \xe2\x80\x94 \f\n1 a 0 0 0 1\t\n", "l.environment");
  EXPECT_TRUE(latin) << latin.error().str();
}

TEST(BinaryInput, MessagesNeverCarryRawBytes) {
  // Garbage that is mostly text reaches the parser; its message quotes the bytes escaped.
  auto a = parse_asf(":version 1.10\n:na\x01me x\n", "odd.asf");
  ASSERT_FALSE(a);
  const std::string msg = a.error().str();
  EXPECT_NE(msg.find("\\x01"), std::string::npos) << msg;
  for (unsigned char c : msg) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << msg;
  EXPECT_EQ(escape_unprintable("a\x89PNG\r\n\x1a"), "a\\x89PNG\\x0d\\x0a\\x1a");
  EXPECT_EQ(escape_unprintable("caf\xc3\xa9 \xe2\x80\x94 ok"), "caf\xc3\xa9 \xe2\x80\x94 ok");
  EXPECT_EQ(escape_unprintable("bad \xc3( \xe2\x80 \xf8"), "bad \\xc3( \\xe2\\x80 \\xf8");
  EXPECT_EQ(escape_unprintable("a\\b\tc\x7f"), "a\\b\\x09c\\x7f");
}

}  // namespace
}  // namespace glance
