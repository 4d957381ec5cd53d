// A folder of clips: which AMC files are clips, the skeleton rules in their order, the
// environment beside a clip or in the environment folder, and the folder left out.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/file_io.h"
#include "core/scene/clip_folder.h"
#include "tests/core/support/temp_files.h"

namespace glance {
namespace {

namespace fs = std::filesystem;

TEST(CmuSkeletonNames, SubjectWithWhatFirstThenTheSubject) {
  using V = std::vector<std::string>;
  EXPECT_EQ(cmu_skeleton_names("135_06-martialArts"), (V{"135-martialArts.asf", "135.asf"}));
  EXPECT_EQ(cmu_skeleton_names("08_04"), (V{"08.asf"}));
  EXPECT_EQ(cmu_skeleton_names("02_01-crlf"), (V{"02-crlf.asf", "02.asf"}));
  EXPECT_EQ(cmu_skeleton_names("07_05-"), (V{"07.asf"}));
  EXPECT_EQ(cmu_skeleton_names("Dance_LinearEuler_15"), (V{"Dance.asf"}));
  for (const char* none : {"walk", "_01", "08_", "08_-walk", "nonCMU-tabs", ""})
    EXPECT_TRUE(cmu_skeleton_names(none).empty()) << none;
}

class ClipFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::fresh_dir(std::string("clip_folder_") +
                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string p(const std::string& rel) const { return (root_ / rel).string(); }
  void touch(const std::string& rel, const std::string& text = "x\n") {
    fs::create_directories(fs::path(p(rel)).parent_path());
    ASSERT_TRUE(write_file_atomic(p(rel), text));
  }
  const FolderClip& find(const std::vector<FolderClip>& clips, const std::string& rel) {
    for (const FolderClip& c : clips)
      if (c.amc == p("clips/" + rel)) return c;
    ADD_FAILURE() << rel << " not found";
    static const FolderClip none;
    return none;
  }
  fs::path root_;
};

TEST_F(ClipFolder, EachRuleInItsOrder) {
  // 1 beats 2 beats 3.
  touch("clips/a/135_06-martialArts.amc", "0123456789");
  touch("clips/a/135_06-martialArts.asf");
  touch("clips/a/135-martialArts.asf");
  touch("clips/a/135.asf");
  // 2: <subject>-<what> before <subject>.
  touch("clips/b/135_07-martialArts.amc");
  touch("clips/b/135-martialArts.asf");
  touch("clips/b/135.asf");
  // 2: <subject>.asf, beside other skeletons.
  touch("clips/c/08_04.amc");
  touch("clips/c/08.asf");
  touch("clips/c/other.asf");
  // 3: the folder's only skeleton.
  touch("clips/d/walk.amc");
  touch("clips/d/body.asf");
  // None: two to choose from, or none at all.
  touch("clips/e/walk.amc");
  touch("clips/e/one.asf");
  touch("clips/e/two.asf");
  touch("clips/f/02_01-crlf.amc");
  touch("clips/f/notes.txt");
  auto clips = find_folder_clips(p("clips"));
  ASSERT_TRUE(clips) << clips.error().str();
  ASSERT_EQ(clips->size(), 6u);
  EXPECT_EQ(find(*clips, "a/135_06-martialArts.amc").asf, p("clips/a/135_06-martialArts.asf"));
  EXPECT_EQ(find(*clips, "a/135_06-martialArts.amc").bytes, 10u);
  EXPECT_EQ(find(*clips, "b/135_07-martialArts.amc").asf, p("clips/b/135-martialArts.asf"));
  EXPECT_EQ(find(*clips, "c/08_04.amc").asf, p("clips/c/08.asf"));
  EXPECT_EQ(find(*clips, "d/walk.amc").asf, p("clips/d/body.asf"));
  const FolderClip& two = find(*clips, "e/walk.amc");
  EXPECT_EQ(two.asf, "");
  EXPECT_EQ(two.problem,
            "no skeleton: no walk.asf beside it, and its folder has 2 .asf files (which one is "
            "unclear)");
  const FolderClip& none = find(*clips, "f/02_01-crlf.amc");
  EXPECT_EQ(none.asf, "");
  EXPECT_EQ(none.problem,
            "no skeleton: no 02_01-crlf.asf, 02-crlf.asf or 02.asf beside it, and its folder has "
            "no .asf file");
  for (const FolderClip& c : *clips)
    if (c.asf.empty())
      EXPECT_FALSE(c.problem.empty()) << c.amc;
    else
      EXPECT_TRUE(c.problem.empty()) << c.amc;
}

TEST_F(ClipFolder, ClipsSortedWithTheirFoldersBelowTheRootAndTheSkippedFolderLeftOut) {
  touch("clips/z.amc");
  touch("clips/z.asf");
  touch("clips/a/b/y.amc");
  touch("clips/a/x.amc");
  touch("clips/a/x.AMC");                             // not *.amc
  touch("clips/a/x.amc.txt");                         // nor this
  touch("clips/out/z.amc");                           // an earlier run's output
  fs::create_directories(p("clips/a/x-folder.amc"));  // a folder, not a file
  for (const std::string& dir : {p("clips"), p("clips") + "/"}) {
    auto clips = find_folder_clips(dir, ClipFolderOptions{"", p("clips/out")});
    ASSERT_TRUE(clips) << clips.error().str();
    std::vector<std::string> got;
    for (const FolderClip& c : *clips)
      got.push_back(c.relative_folder + "|" + c.base + "|" + fs::path(c.amc).filename().string());
    // By path: "a/b/y.amc" before "a/x.amc".
    EXPECT_EQ(got, (std::vector<std::string>{"a/b|y|y.amc", "a|x|x.amc", "|z|z.amc"})) << dir;
  }
  auto all = find_folder_clips(p("clips"));
  ASSERT_TRUE(all);
  EXPECT_EQ(all->size(), 4u);
  EXPECT_FALSE(find_folder_clips(p("absent")));
  EXPECT_EQ(find_folder_clips(p("clips/z.amc")).error().str(), p("clips/z.amc") + ": not a folder");
}

TEST_F(ClipFolder, TheEnvironmentBesideTheClipWinsOverTheEnvironmentFolder) {
  touch("clips/walk.amc");
  touch("clips/walk.asf");
  touch("clips/walk.environment");
  touch("clips/sub/run.amc");
  touch("clips/sub/run.asf");
  touch("clips/sub/jump.amc");
  touch("clips/sub/jump.asf");
  touch("clips/sub/still.amc");
  touch("clips/sub/still.asf");
  touch("envs/walk.environment");     // loses to the one beside the clip
  touch("envs/sub/run.environment");  // the same relative folder first...
  touch("envs/run.environment");      // ...then the top of E
  touch("envs/jump.environment");
  auto clips = find_folder_clips(p("clips"), ClipFolderOptions{p("envs"), ""});
  ASSERT_TRUE(clips) << clips.error().str();
  EXPECT_EQ(find(*clips, "walk.amc").environment, p("clips/walk.environment"));
  EXPECT_EQ(find(*clips, "sub/run.amc").environment, p("envs/sub/run.environment"));
  EXPECT_EQ(find(*clips, "sub/jump.amc").environment, p("envs/jump.environment"));
  EXPECT_EQ(find(*clips, "sub/still.amc").environment, "");
  auto without = find_folder_clips(p("clips"));
  ASSERT_TRUE(without);
  EXPECT_EQ(find(*without, "walk.amc").environment, p("clips/walk.environment"));
  EXPECT_EQ(find(*without, "sub/run.amc").environment, "");
}

}  // namespace
}  // namespace glance
