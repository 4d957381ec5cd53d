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

// A content made in stretches with a size hint: the file reserved for the hint holds exactly
// what was written, whether the hint was too large (the rest cut back) or too small, and a
// whole content of reserved size replaces an older, longer file exactly.
TEST(WriteFileAtomic, ReservedBlocksHoldExactlyTheContent) {
  fs::path d = temp_dir();
  const std::string path = (d / "stretches.txt").string();
  auto stretched = [](std::size_t hint, std::string& expect) {
    FileContent c;
    c.storage = std::make_unique<std::string>();
    auto stretch = [](int k) {
      std::string s;
      for (int i = 0; i < 40000; ++i) s += static_cast<char>('a' + (i * 7 + k) % 26);
      return s;
    };
    *c.storage = stretch(0);
    c.pieces.assign(1, *c.storage);
    expect = *c.storage + stretch(1) + stretch(2);
    c.size_hint = hint;
    c.more = [stretch, next = 1](FileContent& c) mutable {
      if (next > 2) return false;
      *c.storage = stretch(next++);
      c.pieces.assign(1, *c.storage);
      return true;
    };
    return c;
  };
  for (std::size_t hint : {std::size_t{1} << 20, std::size_t{70000}, std::size_t{120000}}) {
    std::string expect;
    FileWrite w{path, stretched(hint, expect)};
    ASSERT_TRUE(write_files_atomic(std::span<FileWrite>(&w, 1)));
    const auto got = read_file(path);
    ASSERT_TRUE(got);
    EXPECT_EQ(got->size(), expect.size()) << "hint " << hint;
    EXPECT_TRUE(*got == expect) << "hint " << hint;
  }
  const std::string whole(100000, 'z');
  ASSERT_TRUE(write_file_atomic(path, whole));
  EXPECT_TRUE(*read_file(path) == whole);
  fs::remove_all(d);
}

// The hint of a content made in stretches: the first stretch's bytes scaled to all frames,
// and an eighth more.
TEST(WholeSizeHint, TheFirstStretchScaledToAllFramesAndAnEighthMore) {
  const std::string a(600, 'a'), b(400, 'b');
  const std::string_view first[] = {a, b};
  EXPECT_EQ(whole_size_hint(first, 10, 80), 9000u);  // 1000 * 8 * 9 / 8
  EXPECT_EQ(whole_size_hint(first, 0, 80), 0u);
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

}  // namespace
}  // namespace glance
