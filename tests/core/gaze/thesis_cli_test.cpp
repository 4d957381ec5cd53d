// The thesis parameter table through the built glance-cli: augment accepts every row's flag and
// hands its value to the model, an out-of-range value exits 2 with exactly validate_params()'
// message (augment and render alike), and both commands' --help carry the generated lines.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "core/evaluate/augment.h"
#include "core/gaze/gaze_params.h"
#include "core/gaze/head_frame.h"
#include "core/gaze/thesis_params.h"
#include "core/io/amc_reader.h"
#include "core/io/amc_writer.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_reader.h"
#include "core/io/environment_track.h"
#include "core/io/eye_csv_writer.h"
#include "core/io/file_io.h"
#include "tests/core/evaluate/augment_test_support.h"
#include "tests/core/evaluate/walk_cli_fixture.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

namespace fs = std::filesystem;

class ThesisCli : public test::WalkCliFixture {
 protected:
  std::string common(const std::string& tag) const { return clip_args(tag); }
  // The eye CSV augment must write for `p`, computed in this process.
  std::string expected_csv(const GazeParams& p) {
    auto s = load_asf(asf_);
    auto m = load_amc(amc_, *s);
    auto env = load_environment(env_);
    EXPECT_TRUE(env);
    const EnvironmentTrack objects = sample_environment(*env, m->frame_numbers, p.fps);
    auto track = augment_motion(*s, objects, p, *m);
    EXPECT_TRUE(track) << track.error().str();
    return track ? format_eye_csv(*track, m->frame_numbers, objects.names) : std::string();
  }
};

// A valid value for the row that changes the thesis model's output on this clip.
double changed_value(const ThesisParamInfo& row) {
  if (row.member == &GazeParams::fps) return 30.0;
  // A third narrows the field of view and the eye range and lowers k; a weight drops to 0.
  if (row.range == ThesisRange::at_least) return 0.0;
  return row.default_value * 0.3;
}

TEST_F(ThesisCli, AugmentAcceptsEveryFlagAndTheValueReachesTheModel) {
  ASSERT_EQ(run(common("default")), 0) << err_;
  const std::string default_csv = read_file(path("default.csv")).value();
  ASSERT_EQ(default_csv, expected_csv(GazeParams{}));
  for (const ThesisParamInfo& row : thesis_param_table()) {
    const double v = changed_value(row);
    char flag[64];
    std::snprintf(flag, sizeof flag, " --%s %.17g", row.flag, v);
    ASSERT_EQ(run(common(row.name) + flag), 0) << flag << "\n" << err_;
    GazeParams p;
    p.*row.member = v;
    const std::string csv = read_file(path(std::string(row.name) + ".csv")).value();
    EXPECT_EQ(csv, expected_csv(p)) << flag;
    EXPECT_NE(csv, default_csv) << flag << " did not change the output";
    // The --flag=value spelling too.
    std::snprintf(flag, sizeof flag, " --%s=%.17g", row.flag, v);
    ASSERT_EQ(run(common("eq") + flag), 0) << flag << "\n" << err_;
    EXPECT_EQ(read_file(path("eq.csv")).value(), csv) << flag;
  }
}

TEST_F(ThesisCli, OutOfRangeValuesExitTwoWithTodaysMessages) {
  const std::pair<const char*, const char*> cases[] = {
      {"--k -0.01", "--k must lie in [0, 1]"},
      {"--k 1.01", "--k must lie in [0, 1]"},
      {"--k1 -1", "--k1 must be >= 0"},
      {"--k2 -0.5", "--k2 must be >= 0"},
      {"--k3 -1e-9", "--k3 must be >= 0"},
      {"--fov-h -1", "--fov-h must lie in [0, 180] degrees"},
      {"--fov-h 180.5", "--fov-h must lie in [0, 180] degrees"},
      {"--fov-v -1", "--fov-v must lie in [0, 90] degrees"},
      {"--fov-v 91", "--fov-v must lie in [0, 90] degrees"},
      {"--eye-limit -1", "--eye-limit must lie in [0, 90] degrees"},
      {"--eye-limit 90.001", "--eye-limit must lie in [0, 90] degrees"},
      {"--fps 0", "--fps must be > 0"},
      {"--fps -120", "--fps must be > 0"},
  };
  for (const auto& [flag, message] : cases) {
    EXPECT_EQ(run(common("bad") + " " + flag), 2) << flag;
    EXPECT_EQ(err_, std::string("glance-cli: augment: ") + message +
                        "\n(glance-cli augment --help for usage)\n")
        << flag;
    EXPECT_FALSE(fs::exists(path("bad.csv"))) << flag;
    EXPECT_EQ(run_command("render", "--asf " + asf_ + " --amc " + amc_ + " --frame 1 --out " +
                                        path("bad.png") + " " + flag),
              2)
        << flag;
    EXPECT_EQ(err_, std::string("glance-cli: render: ") + message +
                        "\n(glance-cli render --help for usage)\n")
        << flag;
    EXPECT_FALSE(fs::exists(path("bad.png"))) << flag;
  }
  // The messages are validate_params()' own.
  GazeParams p;
  p.eye_limit = 91.0;
  EXPECT_EQ(validate_params(p), "--eye-limit must lie in [0, 90] degrees");
}

TEST_F(ThesisCli, AugmentAndRenderHelpCarryTheGeneratedLines) {
  const std::string lines = thesis_params_help();
  for (const char* command : {"augment", "render"}) {
    ASSERT_EQ(run_command(command, "--help"), 0) << command;
    EXPECT_NE(out_.find(lines), std::string::npos) << command << "\n" << out_;
    for (const ThesisParamInfo& row : thesis_param_table())
      EXPECT_NE(out_.find(std::string("\n  --") + row.flag + " "), std::string::npos)
          << command << " --" << row.flag;
    for (const char* flag : {"--model", "--head-forward", "--head-up"})
      EXPECT_NE(out_.find(flag), std::string::npos) << command << " " << flag;
  }
}

}  // namespace
}  // namespace glance
