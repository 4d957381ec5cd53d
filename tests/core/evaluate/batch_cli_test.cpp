// glance-cli augment --batch end to end, on real clips of ../shared/mocap copied into a
// temporary tree of folders: every output has the bytes of a single run on the same files, a
// broken AMC and a clip without a skeleton are reported in one line each while every other clip
// is written (exit 2), the --out-* flags choose the formats, --dry-run writes nothing, an input
// is never overwritten, misuse is refused, and the progress bar shows on a terminal only.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "core/gaze/head_frame.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/file_io.h"
#include "tests/core/evaluate/augment_test_support.h"
#include "tests/core/support/cli_fixture.h"
#include "tests/core/support/shared_data.h"
#include "tests/core/support/text.h"

namespace glance {
namespace {

namespace fs = std::filesystem;

// One clip of the test tree and the files a single run gets for it.
struct TreeClip {
  std::string amc, asf, env;  // below the tree's root; env may be empty
};

class BatchCli : public test::CliFixture {
 protected:
  // Copies ../shared/mocap/<from> to <tree>/<to>.
  void put(const std::string& from, const std::string& to) {
    fs::create_directories(fs::path(path("tree/" + to)).parent_path());
    fs::copy_file(test::shared_path("mocap/" + from), path("tree/" + to));
  }

  // The tree of the main test:
  //   07_05-walk.amc, 07-walk.asf          rule 2, <subject>-<what>.asf; environment from E
  //   nonCMU-tabs.amc, nonCMU-tabs.asf     rule 1, the same base name
  //   cmu/08_04.amc, cmu/08.asf            rule 2, the CMU pair <subject>_<take>
  //   cmu/long/135_06-martialArts.amc, its .asf and .environment beside it (E has another)
  //   cmu/long/run/09_06-run.amc, skeleton.asf   rule 3, the folder's only .asf
  //   broken/131_04-dance.amc (cut short), 131-dance.asf
  //   lost/02_01-crlf.amc                  no skeleton anywhere
  std::vector<TreeClip> make_tree() {
    put("07_05-walk.amc", "07_05-walk.amc");
    put("07-walk.asf", "07-walk.asf");
    put("nonCMU-tabs.amc", "nonCMU-tabs.amc");
    put("nonCMU-tabs.asf", "nonCMU-tabs.asf");
    put("08_04.amc", "cmu/08_04.amc");
    put("08.asf", "cmu/08.asf");
    put("135_06-martialArts.amc", "cmu/long/135_06-martialArts.amc");
    put("135-martialArts.asf", "cmu/long/135-martialArts.asf");
    put("09_06-run.amc", "cmu/long/run/09_06-run.amc");
    put("09-run.asf", "cmu/long/run/skeleton.asf");
    put("131-dance.asf", "broken/131-dance.asf");
    put("02_01-crlf.amc", "lost/02_01-crlf.amc");
    // The dance cut after a whole line, then a bone line with one value of three.
    std::string dance = read_file(test::shared_path("mocap/131_04-dance.amc")).value();
    dance.resize(dance.rfind('\n', 50000) + 1);
    broken_line_ = static_cast<int>(std::count(dance.begin(), dance.end(), '\n')) + 1;
    EXPECT_TRUE(write_file_atomic(path("tree/broken/131_04-dance.amc"), dance + "lfemur 1\n"));

    fs::copy_file(
        std::string(GLANCE_SOURCE_DIR) + "/tests/bench/data/five-moving-objects.environment",
        path("tree/cmu/long/135_06-martialArts.environment"));
    // E: the walk's objects (found there), and a decoy for 135_06 that its own file beside it
    // must win over.
    auto s = load_asf(test::shared_path("mocap/07-walk.asf"));
    auto m = load_amc(test::shared_path("mocap/07_05-walk.amc"), *s);
    auto h = build_head_frame(*s, GazeParams{});
    fs::create_directories(path("envs/cmu/long"));
    EXPECT_TRUE(write_file_atomic(path("envs/07_05-walk.environment"),
                                  test::orbit_environment(*s, *m, *h)));
    EXPECT_TRUE(write_file_atomic(path("envs/cmu/long/135_06-martialArts.environment"),
                                  "1 decoy 0 0 0 1\n"));
    return {{"07_05-walk.amc", "07-walk.asf", path("envs/07_05-walk.environment")},
            {"nonCMU-tabs.amc", "nonCMU-tabs.asf", ""},
            {"cmu/08_04.amc", "cmu/08.asf", ""},
            {"cmu/long/135_06-martialArts.amc", "cmu/long/135-martialArts.asf",
             path("tree/cmu/long/135_06-martialArts.environment")},
            {"cmu/long/run/09_06-run.amc", "cmu/long/run/skeleton.asf", ""}};
  }

  // A single run's outputs for `c`, written into single/<n>.<flag>, with `flags`.
  std::string single(const TreeClip& c, int n, const std::string& flags,
                     const std::vector<std::string>& outs) {
    std::string args = "--asf " + path("tree/" + c.asf) + " --amc " + path("tree/" + c.amc) +
                       (c.env.empty() ? "" : " --env " + c.env) + " " + flags;
    fs::create_directories(path("single"));
    for (const std::string& o : outs)
      args += " --" + o + " " + path("single/" + std::to_string(n) + "." + o);
    EXPECT_EQ(run(args), 0) << err_;
    return path("single/" + std::to_string(n) + ".");
  }

  int broken_line_ = 0;  // the line of broken/131_04-dance.amc that is wrong

  // The files under `dir`, relative, sorted.
  std::set<std::string> files_under(const std::string& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.is_regular_file()) names.insert(fs::relative(e.path(), dir).generic_string());
    return names;
  }
};

TEST_F(BatchCli, EveryOutputIsASingleRunsAndBadClipsAreReportedWhileTheOthersAreWritten) {
  const std::vector<TreeClip> clips = make_tree();
  ASSERT_EQ(run("--batch " + path("tree") + " --out-dir " + path("out") + " --env-dir " +
                path("envs") + " --jobs 2 --model natural"),
            2);
  // One line per bad clip, file:line: message, then the summary line; nothing else.
  const auto lines = test::split_lines(err_);
  ASSERT_EQ(lines.size(), 3u) << err_;
  std::set<std::string> failures = {lines[0], lines[1]};
  const std::string broken = path("tree/broken/131_04-dance.amc") + ":";
  const std::string lost = path("tree/lost/02_01-crlf.amc") + ": no skeleton: ";
  int seen = 0;
  for (const std::string& f : failures) {
    if (f.rfind(broken, 0) == 0) {
      // The reader's own message, with the line it stopped at.
      EXPECT_EQ(f, broken + std::to_string(broken_line_) +
                       ": bone 'lfemur' has 1 value(s), expected 3 (dof rx ry rz)");
      ++seen;
    }
    if (f.rfind(lost, 0) == 0) {
      EXPECT_NE(f.find("02_01-crlf.asf, 02-crlf.asf or 02.asf"), std::string::npos) << f;
      EXPECT_NE(f.find("no .asf file"), std::string::npos) << f;
      ++seen;
    }
  }
  EXPECT_EQ(seen, 2) << err_;
  EXPECT_EQ(lines[2].rfind("augment: 5 clips written, 2 failed, ", 0), 0u) << lines[2];
  EXPECT_EQ(out_, "");

  // Exactly the AMC and the eye file of every good clip, in its folder below D.
  std::set<std::string> want;
  for (const TreeClip& c : clips) {
    const std::string stem = c.amc.substr(0, c.amc.size() - 4);
    want.insert(stem + ".amc");
    want.insert(stem + "-eyes.csv");
  }
  EXPECT_EQ(files_under(path("out")), want);
  for (std::size_t i = 0; i < clips.size(); ++i) {
    const std::string stem = path("out/" + clips[i].amc.substr(0, clips[i].amc.size() - 4));
    const std::string one =
        single(clips[i], static_cast<int>(i), "--model natural", {"out-amc", "out-eyes"});
    EXPECT_EQ(read_file(stem + ".amc").value(), read_file(one + "out-amc").value()) << clips[i].amc;
    EXPECT_EQ(read_file(stem + "-eyes.csv").value(), read_file(one + "out-eyes").value())
        << clips[i].amc;
  }
  // The environments reached the model: the walk (from E) and 135_06 (its own, not E's decoy)
  // look at their objects.
  EXPECT_NE(read_file(path("out/07_05-walk-eyes.csv")).value().find(",fixated,orbit,"),
            std::string::npos);
  const std::string long_eyes = read_file(path("out/cmu/long/135_06-martialArts-eyes.csv")).value();
  EXPECT_NE(long_eyes.find(",fixated,"), std::string::npos);
  EXPECT_EQ(long_eyes.find("decoy"), std::string::npos);

  // Again, over the files of the first run: they are replaced, and the outcome is the same.
  const std::string walk = read_file(path("out/07_05-walk.amc")).value();
  ASSERT_TRUE(write_file_atomic(path("out/07_05-walk.amc"), "old\n"));
  EXPECT_EQ(run("--batch " + path("tree") + " --out-dir " + path("out") + " --env-dir " +
                path("envs") + " --jobs 1 --model natural"),
            2);
  EXPECT_EQ(read_file(path("out/07_05-walk.amc")).value(), walk);
  EXPECT_EQ(files_under(path("out")), want);
}

TEST_F(BatchCli, OutFlagsChooseTheFormatsWithTheBytesOfSingleRuns) {
  put("09_06-run.amc", "a/09_06-run.amc");
  put("09-run.asf", "a/09-run.asf");
  put("07_05-walk.amc", "07_05-walk.amc");
  put("07-walk.asf", "07-walk.asf");
  const std::vector<TreeClip> clips = {{"a/09_06-run.amc", "a/09-run.asf", ""},
                                       {"07_05-walk.amc", "07-walk.asf", ""}};
  ASSERT_EQ(run("--batch " + path("tree") + " --out-dir " + path("out") +
                " --out-bvh --out-gltf --out-asf --metres-per-unit 0.05"),
            0)
      << err_;
  EXPECT_EQ(files_under(path("out")),
            (std::set<std::string>{"a/09_06-run.bvh", "a/09_06-run.glb", "a/09_06-run-eyebones.asf",
                                   "a/09_06-run-eyebones.amc", "07_05-walk.bvh", "07_05-walk.glb",
                                   "07_05-walk-eyebones.asf", "07_05-walk-eyebones.amc"}));
  for (std::size_t i = 0; i < clips.size(); ++i) {
    const std::string stem = path("out/" + clips[i].amc.substr(0, clips[i].amc.size() - 4));
    const int n = static_cast<int>(i);
    const std::string one = single(clips[i], n, "--metres-per-unit 0.05", {"out-bvh", "out-gltf"});
    EXPECT_EQ(read_file(stem + ".bvh").value(), read_file(one + "out-bvh").value());
    EXPECT_EQ(read_file(stem + ".glb").value(), read_file(one + "out-gltf").value());
    // The eye-bone pair is what a single run writes with --out-asf and --out-amc.
    const std::string pair =
        single(clips[i], n + 10, "--metres-per-unit 0.05", {"out-amc", "out-asf"});
    EXPECT_EQ(read_file(stem + "-eyebones.asf").value(), read_file(pair + "out-asf").value());
    EXPECT_EQ(read_file(stem + "-eyebones.amc").value(), read_file(pair + "out-amc").value());
  }
  // --out-amc with --out-asf: the plain AMC stays the captured skeleton's.
  ASSERT_EQ(run("--batch " + path("tree") + " --out-dir " + path("both") + " --out-amc --out-asf"),
            0)
      << err_;
  const std::string plain = single(clips[1], 20, "", {"out-amc"});
  EXPECT_EQ(read_file(path("both/07_05-walk.amc")).value(), read_file(plain + "out-amc").value());
  EXPECT_TRUE(fs::exists(path("both/07_05-walk-eyebones.amc")));
  EXPECT_FALSE(fs::exists(path("both/07_05-walk-eyes.csv")));
}

TEST_F(BatchCli, DryRunListsEachClipWithItsFilesAndWritesNothing) {
  make_tree();
  ASSERT_EQ(run("--batch " + path("tree") + " --out-dir " + path("out") + " --env-dir " +
                path("envs") + " --dry-run"),
            2);  // the clip without a skeleton
  EXPECT_FALSE(fs::exists(path("out")));
  const std::string walk =
      path("tree/07_05-walk.amc") + "\n  skeleton     " + path("tree/07-walk.asf") +
      "\n  environment  " + path("envs/07_05-walk.environment") + "\n  output       " +
      path("out/07_05-walk.amc") + "\n  output       " + path("out/07_05-walk-eyes.csv") + "\n";
  EXPECT_NE(out_.find(walk), std::string::npos) << out_;
  EXPECT_NE(out_.find(path("tree/cmu/long/run/09_06-run.amc") + "\n  skeleton     " +
                      path("tree/cmu/long/run/skeleton.asf") + "\n  environment  none\n"),
            std::string::npos)
      << out_;
  // The broken AMC is not read in a dry run; the clip without a skeleton fails.
  EXPECT_NE(out_.find("broken/131_04-dance.amc"), std::string::npos);
  EXPECT_EQ(out_.find("02_01-crlf"), std::string::npos);
  const auto lines = test::split_lines(err_);
  ASSERT_EQ(lines.size(), 2u) << err_;
  EXPECT_EQ(lines[0].rfind(path("tree/lost/02_01-crlf.amc") + ": no skeleton", 0), 0u);
  EXPECT_EQ(lines[1].rfind("augment: dry run: 6 clips to write, 1 failed, ", 0), 0u) << lines[1];
}

TEST_F(BatchCli, AnInputIsNeverOverwrittenAndAnOutputFolderInsideIsNotAClip) {
  put("09_06-run.amc", "09_06-run.amc");
  put("09-run.asf", "09-run.asf");
  const std::string before = read_file(path("tree/09_06-run.amc")).value();
  // D is the folder itself: <base>.amc would replace the clip.
  EXPECT_EQ(run("--batch " + path("tree") + " --out-dir " + path("tree")), 2);
  EXPECT_NE(err_.find(path("tree/09_06-run.amc") + ": output " + path("tree/09_06-run.amc") +
                      " is an input"),
            std::string::npos)
      << err_;
  EXPECT_EQ(read_file(path("tree/09_06-run.amc")).value(), before);
  EXPECT_FALSE(fs::exists(path("tree/09_06-run-eyes.csv")));
  // Only the eye file: nothing is an input, and it is written beside the clip.
  EXPECT_EQ(run("--batch " + path("tree") + " --out-dir " + path("tree") + " --out-eyes"), 0)
      << err_;
  EXPECT_TRUE(fs::exists(path("tree/09_06-run-eyes.csv")));
  // D inside the folder: its AMC files are outputs, never clips of a later run.
  for (int pass = 0; pass < 2; ++pass) {
    EXPECT_EQ(run("--batch " + path("tree") + " --out-dir " + path("tree/out")), 0) << err_;
    EXPECT_EQ(test::split_lines(err_).back().rfind("augment: 1 clip written, 0 failed", 0), 0u)
        << err_;
  }
  EXPECT_FALSE(fs::exists(path("tree/out/out")));
}

TEST_F(BatchCli, MisuseExitsTwoWithAMessage) {
  put("09_06-run.amc", "09_06-run.amc");
  put("09-run.asf", "09-run.asf");
  const std::string batch = "--batch " + path("tree") + " --out-dir " + path("out");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {batch + " --asf " + path("tree/09-run.asf"), "--asf cannot be used with --batch"},
      {batch + " --amc " + path("tree/09_06-run.amc"), "--amc cannot be used with --batch"},
      {batch + " --env " + path("e.environment"), "--env cannot be used with --batch"},
      {batch + " --scene s.scene", "--scene cannot be used with --batch"},
      {batch + " --no-character-targets", "--no-character-targets cannot be used with --batch"},
      {"--batch " + path("tree"), "--batch needs --out-dir"},
      {batch + " --jobs 0", "--jobs must be from 1 to 1024"},
      {batch + " --jobs two", "option --jobs: expected an integer, got 'two'"},
      {batch + " --out-amc " + path("x.amc"), "unexpected argument '" + path("x.amc") + "'"},
      {batch + " --k 3", "--k must lie in [0, 1]"},
      {batch + " --env-dir " + path("none"), "--env-dir " + path("none") + ": not a folder"},
      {"--batch " + path("none") + " --out-dir " + path("out"), path("none") + ": not a folder"},
      {"--batch " + path("out") + " --out-dir " + path("out2"),
       path("out") + ": no .amc file in the folder or its sub-folders"},
      {"--asf a.asf --amc a.amc --out-amc x.amc --jobs 2",
       "--jobs, --env-dir and --dry-run need --batch"},
      {"--asf a.asf --amc a.amc --out-amc x.amc --dry-run",
       "--jobs, --env-dir and --dry-run need --batch"},
  };
  fs::create_directories(path("out"));  // an empty folder
  for (const Case& c : cases) {
    EXPECT_EQ(run(c.args), 2) << c.args;
    EXPECT_NE(err_.find(c.message), std::string::npos) << c.args << "\n" << err_;
  }
  EXPECT_TRUE(fs::is_empty(path("out")));
  EXPECT_FALSE(fs::exists(path("out2")));
}

TEST_F(BatchCli, TheProgressBarShowsOnATerminalOnlyAndEndsAtOneHundredPercent) {
  put("09_06-run.amc", "a/09_06-run.amc");
  put("09-run.asf", "a/09-run.asf");
  put("07_05-walk.amc", "b/07_05-walk.amc");
  put("07-walk.asf", "b/07-walk.asf");
  const std::string command = std::string(GLANCE_CLI) + " augment --batch " + path("tree") +
                              " --out-dir " + path("out") + " --jobs 2";
  // Under a pseudo-terminal (util-linux script): the bar, redrawn with '\r', ends at 100%.
  const std::string shell = "script -qfec '" + command + "' /dev/null >" + path("tty.txt");
  ASSERT_EQ(std::system(shell.c_str()), 0);
  const std::string tty = read_file(path("tty.txt")).value();
  EXPECT_NE(tty.find("0/2 clips"), std::string::npos) << tty;
  const std::size_t last = tty.rfind("\r\033[K[");
  ASSERT_NE(last, std::string::npos) << tty;
  const std::string final_bar = tty.substr(last + 4, tty.find('\n', last) - last - 4);
  EXPECT_EQ(final_bar.rfind("[" + std::string(30, '#') + "]  2/2 clips  100%", 0), 0u) << final_bar;
  EXPECT_NE(final_bar.find(" MB/s  ETA 0:00"), std::string::npos) << final_bar;
  EXPECT_NE(tty.find("\naugment: 2 clips written, 0 failed, "), std::string::npos) << tty;

  // Without a terminal: only the summary line.
  ASSERT_EQ(run("--batch " + path("tree") + " --out-dir " + path("out") + " --jobs 2"), 0);
  EXPECT_EQ(err_.rfind("augment: 2 clips written, 0 failed, ", 0), 0u) << err_;
  EXPECT_EQ(test::split_lines(err_).size(), 1u) << err_;
  EXPECT_EQ(err_.find('\r'), std::string::npos);
  EXPECT_EQ(out_, "");
}

TEST_F(BatchCli, HelpDescribesTheBatchMode) {
  EXPECT_EQ(run("--help"), 0);
  for (const char* text : {"--batch DIR --out-dir D", "--jobs N", "--env-dir E", "--dry-run",
                           "<subject>-<what>.asf", "folder's only .asf"})
    EXPECT_NE(out_.find(text), std::string::npos) << text;
}

}  // namespace
}  // namespace glance
