// glance-cli augment end to end: the built executable writes what the core computes, every flag
// reaches the model, and bad usage or bad input exits 2 without writing.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/evaluate/augment.h"
#include "core/gaze/head_frame.h"
#include "core/io/amc_reader.h"
#include "core/io/amc_writer.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_reader.h"
#include "core/io/environment_track.h"
#include "core/io/eye_csv_writer.h"
#include "core/io/file_io.h"
#include "tests/core/evaluate/augment_test_support.h"
#include "tests/core/support/cli_fixture.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

namespace fs = std::filesystem;

class AugmentCli : public test::CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    asf_ = test::shared_path("mocap/07-walk.asf");
    amc_ = test::shared_path("mocap/07_05-walk.amc");
  }
  std::string write_environment() {
    auto s = load_asf(asf_);
    auto m = load_amc(amc_, *s);
    auto h = build_head_frame(*s, GazeParams{});
    const std::string env = path("scene.environment");
    EXPECT_TRUE(write_file_atomic(env, test::orbit_environment(*s, *m, *h)));
    return env;
  }

  // The files augment must write, computed in this process.
  void expected_outputs(const std::string& env_path, const GazeParams& p, std::string& amc,
                        std::string& csv) {
    auto s = load_asf(asf_);
    auto m = load_amc(amc_, *s);
    auto env = load_environment(env_path);
    ASSERT_TRUE(env);
    EnvironmentTrack objects = sample_environment(*env, m->frame_numbers, p.fps);
    auto track = augment_motion(*s, objects, p, *m);
    ASSERT_TRUE(track) << track.error().str();
    amc = format_amc(*m, *s);
    csv = format_eye_csv(*track, m->frame_numbers, objects.names);
  }

  std::string common() const {
    return "--asf " + asf_ + " --amc " + amc_ + " --out-amc " + path("out.amc") + " --out-eyes " +
           path("out.csv");
  }

  std::string asf_, amc_;
};

TEST_F(AugmentCli, WritesWhatTheCoreComputes) {
  const std::string env = write_environment();
  ASSERT_EQ(run(common() + " --env " + env), 0) << err_;
  std::string amc, csv;
  expected_outputs(env, GazeParams{}, amc, csv);
  EXPECT_TRUE(read_file(path("out.amc")).value() == amc);
  const std::string got = read_file(path("out.csv")).value();
  EXPECT_TRUE(got == csv);
  EXPECT_EQ(got.substr(0, got.find('\n')), kEyeCsvHeader);
  EXPECT_EQ(std::count(got.begin(), got.end(), '\n'), 518);  // header + 517 frames
  EXPECT_NE(got.find("\n1,"), std::string::npos);            // AMC frame numbers from 1
  EXPECT_NE(got.find(",fixated,orbit,"), std::string::npos);
  EXPECT_NE(got.find(",idle,-,"), std::string::npos);
}

TEST_F(AugmentCli, EveryFlagReachesTheModel) {
  const std::string env = write_environment();
  ASSERT_EQ(run(common() + " --env " + env +
                " --k 0.8 --k1 0 --k2=2 --k3 0.5 --fov-h 90 --fov-v 45 --eye-limit 30 --fps 60"
                " --model thesis"),
            0)
      << err_;
  GazeParams p;
  p.k = 0.8;
  p.k1 = 0;
  p.k2 = 2;
  p.k3 = 0.5;
  p.fov_h = 90;
  p.fov_v = 45;
  p.eye_limit = 30;
  p.fps = 60;
  std::string amc, csv, default_amc, default_csv;
  expected_outputs(env, p, amc, csv);
  expected_outputs(env, GazeParams{}, default_amc, default_csv);
  EXPECT_TRUE(read_file(path("out.amc")).value() == amc);
  EXPECT_TRUE(read_file(path("out.csv")).value() == csv);
  EXPECT_FALSE(csv == default_csv);  // the flags did change the result
}

TEST_F(AugmentCli, AxisOverridesAreAccepted) {
  const std::string env = write_environment();
  ASSERT_EQ(run(common() + " --env " + env + " --head-forward +z --head-up 0,1,0"), 0) << err_;
  std::string amc, csv;
  expected_outputs(env, GazeParams{}, amc, csv);  // CMU: the derived axes are these
  EXPECT_TRUE(read_file(path("out.csv")).value() == csv);
  EXPECT_EQ(run(common() + " --env " + env + " --head-forward sideways"), 2);
  EXPECT_NE(err_.find("--head-forward"), std::string::npos);
}

TEST_F(AugmentCli, WithoutEnvironmentTheClipIsUnchanged) {
  ASSERT_EQ(run(common()), 0) << err_;
  EXPECT_TRUE(read_file(path("out.amc")).value() == read_file(amc_).value());
  const std::string csv = read_file(path("out.csv")).value();
  EXPECT_EQ(csv.find(",fixated,"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 518);
}

TEST_F(AugmentCli, BadEnvironmentLineNamesFileAndLine) {
  const std::string env = path("bad.environment");
  ASSERT_TRUE(write_file_atomic(env, "# header\n1 ball 0 0 0\n"));
  EXPECT_EQ(run(common() + " --env " + env), 2);
  EXPECT_NE(err_.find(env + ":2: expected 6 fields"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(path("out.amc")));
  EXPECT_FALSE(fs::exists(path("out.csv")));
}

TEST_F(AugmentCli, RefusesToOverwriteAnInput) {
  const std::string env = write_environment();
  const std::string copy = path("in.amc");
  fs::copy_file(amc_, copy);
  const std::string before = read_file(copy).value();
  EXPECT_EQ(run("--asf " + asf_ + " --amc " + copy + " --env " + env + " --out-amc " + copy +
                " --out-eyes " + path("o.csv")),
            2);
  EXPECT_NE(err_.find("is an input"), std::string::npos) << err_;
  EXPECT_TRUE(read_file(copy).value() == before);
  EXPECT_EQ(run("--asf " + asf_ + " --amc " + amc_ + " --env " + env + " --out-amc " +
                path("o.amc") + " --out-eyes " + env),
            2);
  EXPECT_EQ(run("--asf " + asf_ + " --amc " + amc_ + " --out-amc " + path("same") + " --out-eyes " +
                path("same")),
            2);
  EXPECT_FALSE(fs::exists(path("o.csv")));
}

TEST_F(AugmentCli, BadUsageExitsTwo) {
  const std::string c = common();
  const std::pair<std::string, std::string> cases[] = {
      {"--asf " + asf_ + " --amc " + amc_, "needs at least one output: --out-amc"},
      {c + " --metres-per-unit 0", "--metres-per-unit must be > 0"},
      {c + " --bogus 1", "unknown option --bogus"},
      {c + " --k abc", "--k: expected a number"},
      {c + " --k 1.5", "--k must lie in [0, 1]"},
      {c + " --k2 -1", "--k2 must be >= 0"},
      {c + " --fov-h 200", "--fov-h"},
      {c + " --fps 0", "--fps"},
      {c + " --model foo", "unknown model 'foo'"},
      {c + " --env " + path("missing.environment"), "missing.environment"},
      {c + " stray", "unexpected argument"},
  };
  for (const auto& [args, message] : cases) {
    EXPECT_EQ(run(args), 2) << args;
    EXPECT_NE(err_.find(message), std::string::npos) << args << "\n" << err_;
  }
  EXPECT_FALSE(fs::exists(path("out.amc")));
}

TEST_F(AugmentCli, AnyOneOutputWillDo) {
  ASSERT_EQ(run("--asf " + asf_ + " --amc " + amc_ + " --out-eyes " + path("only.csv")), 0) << err_;
  EXPECT_TRUE(fs::exists(path("only.csv")));
  ASSERT_EQ(run("--asf " + asf_ + " --amc " + amc_ + " --out-amc " + path("only.amc")), 0) << err_;
  // Without objects the modified clip is the input, byte for byte.
  EXPECT_EQ(read_file(path("only.amc")).value(), read_file(amc_).value());
}

TEST_F(AugmentCli, HelpListsEveryFlag) {
  ASSERT_EQ(run("--help"), 0);
  for (const char* flag :
       {"--asf", "--amc", "--env", "--out-amc", "--out-eyes", "--k ", "--k1", "--k2", "--k3",
        "--fov-h", "--fov-v", "--eye-limit", "--fps", "--model", "--head-forward", "--head-up"})
    EXPECT_NE(out_.find(flag), std::string::npos) << flag;
}

TEST_F(AugmentCli, UnwritableOutputExitsOne) {
  EXPECT_EQ(run("--asf " + asf_ + " --amc " + amc_ + " --out-amc " + path("no/such/dir/o.amc") +
                " --out-eyes " + path("o.csv")),
            1);
  EXPECT_FALSE(fs::exists(path("o.csv")));
}

}  // namespace
}  // namespace glance
