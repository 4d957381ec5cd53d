// Atomic writes, from one buffer or from many pieces, and the AMC writer's piecewise form.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/io/amc_reader.h"
#include "core/io/amc_writer.h"
#include "core/io/asf_reader.h"
#include "core/io/file_io.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("glance_file_io_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

TEST(WriteFileAtomic, ManyPiecesMoreThanOneWritevBatch) {
  fs::path d = temp_dir();
  std::vector<std::string> owned;
  std::string expect;
  for (int i = 0; i < 5000; ++i) {
    owned.push_back(i % 7 == 0 ? std::string() : std::to_string(i) + (i % 3 ? "," : "\n"));
    expect += owned.back();
  }
  std::vector<std::string_view> pieces(owned.begin(), owned.end());
  const std::string path = (d / "pieces.txt").string();
  ASSERT_TRUE(write_file_atomic(path, pieces));
  EXPECT_EQ(*read_file(path), expect);
  // Replacing leaves no temporary file behind.
  ASSERT_TRUE(write_file_atomic(path, std::string("second")));
  EXPECT_EQ(*read_file(path), "second");
  int files = 0;
  for (const auto& e : fs::directory_iterator(d)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
  auto bad = write_file_atomic((d / "missing" / "x.txt").string(), std::string("x"));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("folder does not exist"), std::string::npos);
  fs::remove_all(d);
}

TEST(WriteAmcFile, SameBytesAsFormatAmcWithChangesAndAddedLines) {
  auto s = load_asf(test::shared_path("mocap/nonCMU-tabs.asf"));
  ASSERT_TRUE(s);
  auto m = load_amc(test::shared_path("mocap/nonCMU-tabs.amc"), *s);
  ASSERT_TRUE(m);
  const int head = s->find("Head");
  for (int f = 0; f < m->frame_count(); f += 3) m->frame(f)[s->channels(head).first + 1] += 2.5;
  fs::path d = temp_dir();
  const std::string path = (d / "out.amc").string();
  ASSERT_TRUE(write_amc_file(path, *m, *s));
  EXPECT_EQ(*read_file(path), format_amc(*m, *s));
  fs::remove_all(d);
}

TEST(SameFile, OneFileByAnyPathAndTwoPathsWhenOnlyOneExists) {
  const fs::path d = temp_dir() / "same_file";
  fs::remove_all(d);
  fs::create_directories(d / "sub");
  const std::string a = (d / "a.amc").string();
  ASSERT_TRUE(write_file_atomic(a, "x\n"));
  fs::create_hard_link(a, d / "hard.amc");
  fs::create_symlink(a, d / "soft.amc");
  EXPECT_TRUE(same_file(a, a));
  EXPECT_TRUE(same_file(a, (d / "sub/../a.amc").string()));
  EXPECT_TRUE(same_file(a, (d / "hard.amc").string()));
  EXPECT_TRUE(same_file((d / "soft.amc").string(), a));
  // One there, one not: two files, whichever order.
  EXPECT_FALSE(same_file(a, (d / "new.amc").string()));
  EXPECT_FALSE(same_file((d / "new.amc").string(), a));
  // Neither there: the same path, however written, or not.
  EXPECT_TRUE(same_file((d / "new.amc").string(), (d / "sub/../new.amc").string()));
  EXPECT_FALSE(same_file((d / "new.amc").string(), (d / "other.amc").string()));
  fs::remove_all(d);
}

}  // namespace
}  // namespace glance

namespace glance {
namespace {

TEST(WriteFileAtomic, LeavesNoTemporaryAndSweepsThoseOfKilledRuns) {
  const fs::path dir = fs::temp_directory_path() / ("glance_sweep_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A temporary of a run that was killed (a pid that cannot be running), one of a process
  // that is running (this test's parent), and a file that only looks alike.
  const fs::path dead = dir / ".o.amc.glance-tmp.2147483646.123";
  const fs::path alive = dir / (".o.amc.glance-tmp." + std::to_string(getppid()) + ".7");
  const fs::path other = dir / "notes.glance-tmp.1.txt";
  for (const fs::path& p : {dead, alive, other}) std::ofstream(p) << "x";
  ASSERT_TRUE(write_file_atomic((dir / "o.amc").string(), "new\n"));
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(other));
  // What is left is exactly the target and the two untouched files: nothing of this run.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 3);
  std::ifstream in(dir / "o.amc");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "new\n");
  fs::remove_all(dir);
}

// A rename that fails (here: the target became a folder while its file was written) is
// reported; the other file, renamed beside it, is new, and no temporary is left.
TEST(WriteFileAtomic, AFailedRenameIsReportedAndTheOthersAreReplaced) {
  const fs::path dir = fs::temp_directory_path() / ("glance_rename_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path a = dir / "a.amc", b = dir / "b-eyes.csv";
  std::ofstream(a) << "old a\n";
  std::ofstream(b) << "old b\n";
  FileWrite files[2];
  files[0] = {a.string(), FileContent::of_text("new a\n")};
  files[1] = {b.string(), FileContent::of_text("new b\n")};
  files[1].content.more = [&](FileContent&) {
    fs::remove(b);
    fs::create_directories(b / "inside");
    return false;
  };
  auto written = write_files_atomic(files);
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().file, b.string());
  EXPECT_NE(written.error().message.find("cannot replace file"), std::string::npos)
      << written.error().str();
  std::ifstream in(a);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "new a\n");
  EXPECT_TRUE(fs::is_directory(b / "inside"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_TRUE(e.path() == a || e.path() == b) << e.path();
    ++entries;
  }
  EXPECT_EQ(entries, 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace glance
