// .scene files: the line forms, paths relative to the scene file, placement, every malformed
// line as an exact file:line message, and loading that fails whole.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>

#include "core/io/amc_reader.h"
#include "core/io/file_io.h"
#include "core/scene/scene_loader.h"

namespace glance {
namespace {

namespace fs = std::filesystem;

const std::string kDemoDir = std::string(GLANCE_SOURCE_DIR) + "/assets/demo";

// The message parse_scene() gives for `text` in file "dir/t.scene" ("" when it parses).
std::string parse_error(const std::string& text) {
  auto d = parse_scene(text, "dir/t.scene");
  return d ? std::string() : d.error().str();
}

TEST(SceneReader, ReadsCharactersEnvironmentCommentsAndResolvesPaths) {
  const char* text =
      "# two characters\n"
      "\n"
      "character ana body.asf walk.amc -50 0 0 8   # trailing comment\r\n"
      "\tcharacter\tbo.b-2\t../shared/b.asf\t/abs/b.amc\t1e1\t+2.5\t-3\t-90\n"
      "   # indented comment only\n"
      "environment env/room.environment\n";
  auto d = parse_scene(text, "dir/t.scene");
  ASSERT_TRUE(d) << d.error().str();
  EXPECT_EQ(d->file, "dir/t.scene");
  ASSERT_EQ(d->characters.size(), 2u);
  const SceneCharacterLine& a = d->characters[0];
  EXPECT_EQ(a.name, "ana");
  EXPECT_EQ(a.asf_path, "dir/body.asf");
  EXPECT_EQ(a.amc_path, "dir/walk.amc");
  EXPECT_EQ(a.line, 3);
  EXPECT_EQ(a.placement.offset, glm::dvec3(-50.0, 0.0, 0.0));
  EXPECT_EQ(a.placement.heading_deg, 8.0);
  const SceneCharacterLine& b = d->characters[1];
  EXPECT_EQ(b.name, "bo.b-2");
  EXPECT_EQ(b.asf_path, "shared/b.asf");  // dir/../shared/b.asf, normalised
  EXPECT_EQ(b.amc_path, "/abs/b.amc");    // absolute paths stay
  EXPECT_EQ(b.line, 4);
  EXPECT_EQ(b.placement.offset, glm::dvec3(10.0, 2.5, -3.0));
  EXPECT_EQ(b.placement.heading_deg, -90.0);
  EXPECT_EQ(d->environment_path, "dir/env/room.environment");
  EXPECT_EQ(d->environment_line, 6);
}

TEST(SceneReader, SceneInTheCurrentFolderAndNoEnvironment) {
  auto d = parse_scene("character a a.asf a.amc 0 0 0 0\n", "t.scene");
  ASSERT_TRUE(d) << d.error().str();
  EXPECT_EQ(d->characters[0].asf_path, "a.asf");
  EXPECT_EQ(d->environment_path, "");
  EXPECT_EQ(d->environment_line, 0);
}

TEST(SceneReader, EveryMalformedLineNamesFileLineAndWhatWasExpected) {
  const std::string ok = "character ana a.asf a.amc 0 0 0 0\n";
  EXPECT_EQ(parse_error(ok + "\nactor bob a.asf a.amc 0 0 0 0\n"),
            "dir/t.scene:3: unknown keyword 'actor' (expected 'character' or 'environment')");
  EXPECT_EQ(parse_error("Character ana a.asf a.amc 0 0 0 0\n"),
            "dir/t.scene:1: unknown keyword 'Character' (expected 'character' or 'environment')");
  EXPECT_EQ(parse_error(ok + "character bob a.asf a.amc 0 0 0\n"),
            "dir/t.scene:2: character: expected 7 fields (<name> <asf> <amc> <x> <y> <z> "
            "<heading_deg>), got 6");
  EXPECT_EQ(parse_error("character bob a.asf a.amc 0 0 0 0 9\n"),
            "dir/t.scene:1: character: expected 7 fields (<name> <asf> <amc> <x> <y> <z> "
            "<heading_deg>), got 8");
  EXPECT_EQ(parse_error("character\n"),
            "dir/t.scene:1: character: expected 7 fields (<name> <asf> <amc> <x> <y> <z> "
            "<heading_deg>), got 0");
  EXPECT_EQ(parse_error(ok + "character bob a.asf a.amc 0 0 0 ninety\n"),
            "dir/t.scene:2: character 'bob': expected a finite number for heading_deg, got "
            "'ninety'");
  EXPECT_EQ(parse_error("character bob a.asf a.amc 1,5 0 0 0\n"),
            "dir/t.scene:1: character 'bob': expected a finite number for x, got '1,5'");
  EXPECT_EQ(parse_error("character bob a.asf a.amc 0 nan 0 0\n"),
            "dir/t.scene:1: character 'bob': expected a finite number for y, got 'nan'");
  EXPECT_EQ(parse_error("character bob a.asf a.amc 0 0 1e999 0\n"),
            "dir/t.scene:1: character 'bob': expected a finite number for z, got '1e999'");
  EXPECT_EQ(parse_error(ok + "# comment\ncharacter ana b.asf b.amc 1 1 1 1\n"),
            "dir/t.scene:3: character 'ana' is already defined on line 1");
  EXPECT_EQ(parse_error("character a/b a.asf a.amc 0 0 0 0\n"),
            "dir/t.scene:1: character name 'a/b' may hold only letters, digits, '_', '-' and "
            "'.', and may not start with '.'");
  EXPECT_EQ(parse_error("character .. a.asf a.amc 0 0 0 0\n"),
            "dir/t.scene:1: character name '..' may hold only letters, digits, '_', '-' and "
            "'.', and may not start with '.'");
  EXPECT_EQ(parse_error(ok + "environment\n"),
            "dir/t.scene:2: environment: expected 1 field (<path>), got 0");
  EXPECT_EQ(parse_error(ok + "environment a.environment b.environment\n"),
            "dir/t.scene:2: environment: expected 1 field (<path>), got 2");
  EXPECT_EQ(parse_error("environment a.environment\n" + ok + "environment b.environment\n"),
            "dir/t.scene:3: a second environment line (the first is on line 1)");
  EXPECT_EQ(parse_error("# nothing\n\nenvironment a.environment\n"),
            "dir/t.scene: no character lines (expected 'character <name> <asf> <amc> <x> <y> "
            "<z> <heading_deg>')");
  EXPECT_EQ(parse_error(""),
            "dir/t.scene: no character lines (expected 'character <name> <asf> <amc> <x> <y> "
            "<z> <heading_deg>')");
}

TEST(SceneReader, GarbageNeverCrashesAndErrorsNameALine) {
  // Random lines built from the format's own words and bytes: each either parses or fails
  // with a line inside the text.
  std::mt19937 rng(5);
  const char* words[] = {"character", "environment", "a",  "b.asf", "c.amc", "1", "-2.5", "1e400",
                         "nan",       "#",           "\t", "x",     "..",    "",  "\r",   "\xff"};
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text;
    const int lines = 1 + static_cast<int>(rng() % 4);
    for (int l = 0; l < lines; ++l) {
      const int n = static_cast<int>(rng() % 10);
      for (int w = 0; w < n; ++w) text += std::string(words[rng() % 16]) + " ";
      text += "\n";
    }
    auto d = parse_scene(text, "g.scene");
    if (d) {
      EXPECT_FALSE(d->characters.empty());
      continue;
    }
    EXPECT_EQ(d.error().file, "g.scene");
    EXPECT_GE(d.error().line, 0);
    EXPECT_LE(d.error().line, lines);
    EXPECT_FALSE(d.error().message.empty());
  }
}

TEST(SceneLoader, DemoRollingSpheresLoadsFiveCharacters) {
  auto s = load_scene_file(kDemoDir + "/rolling-spheres.scene");
  ASSERT_TRUE(s) << s.error().str();
  ASSERT_EQ(s->characters.size(), 5u);
  const char* names[] = {"ana", "ben", "cleo", "dev", "eli"};
  for (int i = 0; i < 5; ++i) {
    const SceneCharacter& c = s->characters[i];
    EXPECT_EQ(c.name, names[i]);
    EXPECT_EQ(s->find(names[i]), i);
    EXPECT_EQ(c.line, 4 + i);
    EXPECT_EQ(c.skeleton.bone_count(), 31);  // root + 30 bones (assets/demo/README.md)
    EXPECT_EQ(c.skeleton.channel_count(), 62);
    EXPECT_EQ(c.motion.frame_count(), 720);
    EXPECT_EQ(c.motion.channel_count, 62);
    EXPECT_EQ(c.asf_path, kDemoDir + "/glance-demo.asf");
  }
  EXPECT_EQ(s->characters[1].amc_path, kDemoDir + "/idle-shift.amc");
  // dev: 25 0 -3 12
  EXPECT_EQ(s->characters[3].placement.offset, glm::dvec3(25.0, 0.0, -3.0));
  EXPECT_EQ(s->characters[3].placement.heading_deg, 12.0);
  EXPECT_EQ(s->find("nobody"), -1);
  EXPECT_EQ(s->frame_count(), 720);
  EXPECT_EQ(s->environment_path, kDemoDir + "/rolling-spheres.environment");
  ASSERT_EQ(s->environment.objects.size(), 4u);
  EXPECT_EQ(s->environment.objects[0].name, "sphere1");
  // Characters sharing a clip got equal copies of it.
  EXPECT_EQ(s->characters[0].motion.values, s->characters[2].motion.values);
  EXPECT_NE(s->characters[0].motion.values, s->characters[1].motion.values);
}

TEST(SceneLoader, DemoStreetLoadsSixteenCharacters) {
  auto s = load_scene_file(kDemoDir + "/street.scene");
  ASSERT_TRUE(s) << s.error().str();
  ASSERT_EQ(s->characters.size(), 16u);
  EXPECT_EQ(s->characters[0].name, "ne1");
  EXPECT_EQ(s->characters[15].name, "se4");
  EXPECT_EQ(s->characters[15].amc_path, kDemoDir + "/walk-in-place.amc");
  EXPECT_EQ(s->characters[4].placement.offset, glm::dvec3(-68.0, 0.0, 70.0));  // nw1
  EXPECT_EQ(s->characters[4].placement.heading_deg, 135.83);
  EXPECT_EQ(s->frame_count(), 720);
  ASSERT_EQ(s->environment.objects.size(), 1u);
  EXPECT_EQ(s->environment.objects[0].name, "car");
}

class SceneLoaderFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("glance_scene_loader_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(kDemoDir + "/glance-demo.asf", dir_ / "body.asf");
    fs::copy_file(kDemoDir + "/still.amc", dir_ / "still.amc");
    fs::copy_file(kDemoDir + "/bee.environment", dir_ / "bee.environment");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // Writes `text` as t.scene and loads it; returns the error message ("" when it loads).
  std::string load_error(const std::string& text) {
    EXPECT_TRUE(write_file_atomic(path("t.scene"), text));
    auto s = load_scene_file(path("t.scene"));
    return s ? std::string() : s.error().str();
  }

  fs::path dir_;
};

TEST_F(SceneLoaderFiles, LoadsWhenEveryFileIsThere) {
  EXPECT_EQ(load_error("character a body.asf still.amc 0 0 0 0\nenvironment bee.environment\n"),
            "");
}

TEST_F(SceneLoaderFiles, MissingFilesNameTheSceneLineThatNamesThem) {
  const std::string scene = path("t.scene");
  EXPECT_EQ(load_error("character a body.asf still.amc 0 0 0 0\n"
                       "character b nobody.asf still.amc 0 0 0 0\n"),
            scene + ":2: character 'b': ASF file '" + path("nobody.asf") + "' not found");
  EXPECT_EQ(load_error("# c\ncharacter a body.asf gone.amc 0 0 0 0\n"),
            scene + ":2: character 'a': AMC file '" + path("gone.amc") + "' not found");
  EXPECT_EQ(load_error("character a body.asf . 0 0 0 0\n"),
            scene + ":1: character 'a': AMC file '" + dir_.string() + "/' is not a regular file");
  EXPECT_EQ(load_error("character a body.asf still.amc 0 0 0 0\n\nenvironment no.environment\n"),
            scene + ":3: environment file '" + path("no.environment") + "' not found");
  auto s = load_scene_file(path("absent.scene"));
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, path("absent.scene"));
}

TEST_F(SceneLoaderFiles, BadFilesCarryTheirOwnErrorAfterTheSceneLine) {
  const std::string scene = path("t.scene");
  ASSERT_TRUE(write_file_atomic(path("bad.environment"), "1 ball 0 0 0 1\n2 ball zero 0 0 1\n"));
  EXPECT_EQ(load_error("character a body.asf still.amc 0 0 0 0\nenvironment bad.environment\n"),
            scene + ":2: environment: " + path("bad.environment") +
                ":2: expected a finite number for x, got 'zero'");
  // An AMC whose first bone line has a word that is not a number.
  std::string amc = read_file(path("still.amc")).value();
  const size_t root = amc.find("\nroot ");
  ASSERT_NE(root, std::string::npos);
  amc.replace(root + 6, 1, "x");
  ASSERT_TRUE(write_file_atomic(path("bad.amc"), amc));
  const std::string e = load_error(
      "character a body.asf still.amc 0 0 0 0\n"
      "character b body.asf bad.amc 0 0 0 0\n");
  EXPECT_EQ(e.rfind(scene + ":2: character 'b': " + path("bad.amc") + ":", 0), 0u) << e;
  ASSERT_TRUE(write_file_atomic(path("bad.asf"), "this is not an ASF file\n"));
  const std::string f = load_error("character a bad.asf still.amc 0 0 0 0\n");
  EXPECT_EQ(f.rfind(scene + ":1: character 'a': " + path("bad.asf") + ":", 0), 0u) << f;
}

TEST_F(SceneLoaderFiles, CharacterNamedLikeAnObjectIsRefused) {
  EXPECT_EQ(load_error("character a body.asf still.amc 0 0 0 0\n"
                       "character bee body.asf still.amc 5 0 0 0\n"
                       "environment bee.environment\n"),
            path("t.scene") + ":2: character 'bee' has the name of an object of " +
                path("bee.environment") + " (character targets are named after characters)");
}

TEST_F(SceneLoaderFiles, TheFirstBrokenLineIsReportedThoughTheClipsAreReadAtOnce) {
  // The distinct clips are read side by side after the skeletons; what is reported is still
  // what a reader going down the lines meets first.
  const std::string scene = path("t.scene");
  std::string amc = read_file(path("still.amc")).value();
  const size_t root = amc.find("\nroot ");
  ASSERT_NE(root, std::string::npos);
  std::string bad_value = amc, bad_bone = amc;
  bad_value.replace(root + 6, 1, "x");
  bad_bone.replace(root + 1, 4, "toor");
  ASSERT_TRUE(write_file_atomic(path("bad1.amc"), bad_value));
  ASSERT_TRUE(write_file_atomic(path("bad2.amc"), bad_bone));
  ASSERT_TRUE(write_file_atomic(path("bad.environment"), "1 ball 0 0 0 1\n2 ball zero 0 0 1\n"));
  fs::copy_file(kDemoDir + "/walk-in-place.amc", dir_ / "walk.amc");
  for (int run = 0; run < 10; ++run) {
    SCOPED_TRACE(run);
    const std::string a = "character a body.asf still.amc 0 0 0 0\n";
    const std::string line2 = scene + ":2: character 'b': " + path("bad1.amc") + ":";
    // Two broken clips: the earlier line's.
    std::string e = load_error(a + "character b body.asf bad1.amc 0 0 0 0\n" +
                               "character c body.asf bad2.amc 0 0 0 0\n");
    EXPECT_EQ(e.rfind(line2, 0), 0u) << e;
    e = load_error(a + "character c body.asf bad2.amc 0 0 0 0\n" +
                   "character b body.asf bad1.amc 0 0 0 0\n");
    EXPECT_EQ(e.rfind(scene + ":2: character 'c': " + path("bad2.amc") + ":", 0), 0u) << e;
    // A broken clip before a missing skeleton or clip: the clip's.
    e = load_error(a + "character b body.asf bad1.amc 0 0 0 0\n" +
                   "character c nobody.asf still.amc 0 0 0 0\n");
    EXPECT_EQ(e.rfind(line2, 0), 0u) << e;
    e = load_error(a + "character b body.asf bad1.amc 0 0 0 0\n" +
                   "character c body.asf gone.amc 0 0 0 0\n");
    EXPECT_EQ(e.rfind(line2, 0), 0u) << e;
    // A missing clip before a broken one: the missing one.
    EXPECT_EQ(load_error(a + "character c body.asf gone.amc 0 0 0 0\n" +
                         "character b body.asf bad1.amc 0 0 0 0\n"),
              scene + ":2: character 'c': AMC file '" + path("gone.amc") + "' not found");
    // A broken clip and a broken environment: the clip's.
    e = load_error(a + "character b body.asf bad1.amc 0 0 0 0\nenvironment bad.environment\n");
    EXPECT_EQ(e.rfind(line2, 0), 0u) << e;
  }
  // Characters that share a clip get it each, read once; another clip stays its own.
  ASSERT_TRUE(write_file_atomic(path("t.scene"),
                                "character a body.asf walk.amc 0 0 0 0\n"
                                "character b body.asf still.amc 0 0 0 0\n"
                                "character c body.asf walk.amc 9 0 0 0\n"
                                "environment bee.environment\n"));
  auto s = load_scene_file(path("t.scene"));
  ASSERT_TRUE(s) << s.error().str();
  ASSERT_EQ(s->characters.size(), 3u);
  auto alone = load_amc(path("walk.amc"), s->characters[0].skeleton);
  ASSERT_TRUE(alone) << alone.error().str();
  EXPECT_EQ(s->characters[0].motion.values, alone->values);
  EXPECT_EQ(s->characters[2].motion.values, alone->values);
  EXPECT_NE(s->characters[1].motion.values, alone->values);
  EXPECT_EQ(s->characters[2].motion.frame_numbers, alone->frame_numbers);
  EXPECT_EQ(s->environment.objects.size(), 1u);
}

}  // namespace
}  // namespace glance
