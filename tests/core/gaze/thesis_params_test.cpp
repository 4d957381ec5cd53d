// The thesis parameter table: its rows are GazeParams' user-set fields with their defaults and
// the viewer's slider settings; validate_params() checks each row with the CLI's messages, in
// their order, at exactly the boundaries written down here (so a changed range fails); and the
// help section has a line for every flag.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/gaze/gaze_params.h"
#include "core/gaze/thesis_params.h"
#include "tests/core/support/text.h"

namespace glance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Just below and just above `v`.
double below(double v) { return std::nextafter(v, -kInf); }
double above(double v) { return std::nextafter(v, kInf); }

// What each row must be, written out independently of the table.
struct Want {
  double GazeParams::*member;
  const char* name;
  const char* flag;
  const char* message;          // validate_params()' message for a bad value
  std::vector<double> valid;    // the boundary values (and a far one for open ranges)
  std::vector<double> invalid;  // just outside them
  bool slider;
  double slider_min, slider_max, slider_step;
  const char* label;
  bool natural_ignores;
};

const std::vector<Want>& wanted() {
  const double big = 1e300;
  static const std::vector<Want> rows = {
      {&GazeParams::k,
       "k",
       "k",
       "--k must lie in [0, 1]",
       {0.0, 1.0},
       {below(0.0), above(1.0)},
       true,
       0.0,
       1.0,
       0.01,
       "k  head share",
       true},
      {&GazeParams::k1,
       "k1",
       "k1",
       "--k1 must be >= 0",
       {0.0, big},
       {below(0.0)},
       true,
       0.0,
       5.0,
       0.05,
       "k1  size weight",
       false},
      {&GazeParams::k2,
       "k2",
       "k2",
       "--k2 must be >= 0",
       {0.0, big},
       {below(0.0)},
       true,
       0.0,
       5.0,
       0.05,
       "k2  nearness weight",
       false},
      {&GazeParams::k3,
       "k3",
       "k3",
       "--k3 must be >= 0",
       {0.0, big},
       {below(0.0)},
       true,
       0.0,
       5.0,
       0.05,
       "k3  speed weight",
       false},
      {&GazeParams::fov_h,
       "fov_h",
       "fov-h",
       "--fov-h must lie in [0, 180] degrees",
       {0.0, 180.0},
       {below(0.0), above(180.0)},
       true,
       0.0,
       180.0,
       1.0,
       "Field of view, horizontal (\xc2\xb1\xc2\xb0)",
       false},
      {&GazeParams::fov_v,
       "fov_v",
       "fov-v",
       "--fov-v must lie in [0, 90] degrees",
       {0.0, 90.0},
       {below(0.0), above(90.0)},
       true,
       0.0,
       90.0,
       1.0,
       "Field of view, vertical (\xc2\xb1\xc2\xb0)",
       false},
      {&GazeParams::eye_limit,
       "eye_limit",
       "eye-limit",
       "--eye-limit must lie in [0, 90] degrees",
       {0.0, 90.0},
       {below(0.0), above(90.0)},
       true,
       0.0,
       90.0,
       1.0,
       "Eye limit (\xc2\xb0)",
       true},
      {&GazeParams::fps,
       "fps",
       "fps",
       "--fps must be > 0",
       {above(0.0), big},
       {0.0, -0.0, -1.0},
       false,
       0.0,
       0.0,
       0.0,
       "Frame rate",
       false},
  };
  return rows;
}

TEST(ThesisParams, TableHasTheUserSetFieldsInOrderWithGazeParamsDefaults) {
  const auto table = thesis_param_table();
  ASSERT_EQ(table.size(), wanted().size());
  const GazeParams defaults;
  for (size_t i = 0; i < table.size(); ++i) {
    const ThesisParamInfo& row = table[i];
    const Want& w = wanted()[i];
    EXPECT_EQ(row.member, w.member) << w.name;
    EXPECT_STREQ(row.name, w.name);
    EXPECT_STREQ(row.flag, w.flag);
    EXPECT_EQ(row.default_value, defaults.*w.member) << w.name;
    EXPECT_STREQ(row.label, w.label);
    EXPECT_NE(row.tooltip[0], '\0') << w.name;
    EXPECT_NE(row.help[0], '\0') << w.name;
    EXPECT_EQ(row.natural_ignores, w.natural_ignores) << w.name;
    EXPECT_EQ(find_thesis_param(w.flag), &row);
  }
  EXPECT_EQ(find_thesis_param("omr"), nullptr);
  EXPECT_EQ(find_thesis_param("model"), nullptr);
}

TEST(ThesisParams, SlidersKeepTheViewersRangesInsideTheValidOnes) {
  const auto table = thesis_param_table();
  for (size_t i = 0; i < table.size(); ++i) {
    const ThesisParamInfo& row = table[i];
    const Want& w = wanted()[i];
    EXPECT_EQ(row.slider, w.slider) << w.name;
    if (!w.slider) continue;
    EXPECT_EQ(row.slider_min, w.slider_min) << w.name;
    EXPECT_EQ(row.slider_max, w.slider_max) << w.name;
    EXPECT_EQ(row.slider_step, w.slider_step) << w.name;
    EXPECT_TRUE(thesis_param_valid(row, row.slider_min)) << w.name;
    EXPECT_TRUE(thesis_param_valid(row, row.slider_max)) << w.name;
    EXPECT_GE(row.default_value, row.slider_min) << w.name;
    EXPECT_LE(row.default_value, row.slider_max) << w.name;
  }
}

TEST(ThesisParams, ValidateAcceptsTheBoundariesAndRejectsJustOutsideWithTheMessage) {
  for (const Want& w : wanted()) {
    for (double v : w.valid) {
      GazeParams p;
      p.*w.member = v;
      EXPECT_EQ(validate_params(p), "") << w.name << " = " << v;
    }
    std::vector<double> bad = w.invalid;
    for (double v : {kInf, -kInf, std::nan("")}) bad.push_back(v);
    for (double v : bad) {
      GazeParams p;
      p.*w.member = v;
      EXPECT_EQ(validate_params(p), w.message) << w.name << " = " << v;
    }
  }
}

TEST(ThesisParams, ValidateReportsTheFirstBadRowInTodaysOrderThenTheOtherChecks) {
  GazeParams p;
  for (const Want& w : wanted()) p.*w.member = -1.0;
  p.size_ref = 0.0;
  p.idle_distance = 0.0;
  for (const Want& w : wanted()) {
    EXPECT_EQ(validate_params(p), w.message);
    p.*w.member = GazeParams{}.*w.member;
  }
  EXPECT_EQ(validate_params(p), "reference scales must be > 0");
  p.size_ref = 1.0;
  EXPECT_EQ(validate_params(p), "eye placement must be finite and the idle distance > 0");
  p.idle_distance = 30.0;
  p.natural.min_dwell = -1.0;
  EXPECT_EQ(validate_params(p), "--min-dwell must lie in [0, 5]");
  p.natural.min_dwell = 0.4;
  EXPECT_EQ(validate_params(p), "");
}

TEST(ThesisParams, HelpHasOneAlignedLinePerFlag) {
  const std::vector<std::string> lines = test::split_lines(thesis_params_help());
  const auto table = thesis_param_table();
  ASSERT_EQ(lines.size(), table.size());
  for (size_t i = 0; i < table.size(); ++i) {
    char head[64];
    std::snprintf(head, sizeof head, "  --%s %g ", table[i].flag, table[i].default_value);
    EXPECT_EQ(lines[i].rfind(head, 0), 0u) << lines[i];
    // The description starts in the column of the commands' other option lines.
    EXPECT_EQ(lines[i].substr(21), table[i].help) << lines[i];
  }
  EXPECT_EQ(lines[0],
            "  --k 0.5            fraction of the gaze shift taken by the head, in [0, 1]");
  EXPECT_EQ(lines[6],
            "  --eye-limit 45     eye yaw and pitch relative to the head are clamped to "
            "+-this");
  EXPECT_EQ(lines[7], "  --fps 120          clip frame rate, for object velocities");
}

}  // namespace
}  // namespace glance
