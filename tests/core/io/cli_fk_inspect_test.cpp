// glance-cli inspect and fk end to end: exact output format, exit codes, messages.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <sstream>

#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

struct CliResult {
  int status;
  std::string out;
};

// Runs glance-cli with `args` (a shell-quoted string); stderr joins stdout when `merge`.
CliResult cli(const std::string& args, bool merge = false) {
  std::string cmd = std::string(GLANCE_CLI) + " " + args + (merge ? " 2>&1" : " 2>/dev/null");
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 65536> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

std::string mocap(const std::string& f) { return test::shared_path("mocap/" + f); }

TEST(CliFk, HeaderRowsAndSixDecimalsMatchTheReference) {
  CliResult r = cli("fk --asf " + mocap("09-run.asf") + " --amc " + mocap("09_06-run.amc") +
                    " --frames 1,25");
  ASSERT_EQ(r.status, 0);
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frame,bone,x,y,z");
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 62u);  // 31 bones x 2 frames
  // Sorted by frame, then bone name.
  EXPECT_EQ(rows[0].substr(0, 7), "1,head,");
  EXPECT_EQ(rows[31].substr(0, 8), "25,head,");
  for (size_t i = 1; i < 31; ++i) EXPECT_LT(rows[i - 1], rows[i]);
  // The reference's rows for the same frames, to 1e-3.
  FILE* f = fopen(test::shared_path("reference/09_06-run.csv").c_str(), "r");
  ASSERT_NE(f, nullptr);
  char ref[256];
  fgets(ref, sizeof ref, f);
  size_t matched = 0;
  while (fgets(ref, sizeof ref, f)) {
    int frame;
    char bone[64];
    double x, y, z;
    if (sscanf(ref, "%d,%63[^,],%lf,%lf,%lf", &frame, bone, &x, &y, &z) != 5 ||
        (frame != 1 && frame != 25))
      continue;
    for (const std::string& row : rows) {
      int rf;
      char rb[64];
      double rx, ry, rz;
      sscanf(row.c_str(), "%d,%63[^,],%lf,%lf,%lf", &rf, rb, &rx, &ry, &rz);
      if (rf == frame && std::string(rb) == bone) {
        EXPECT_NEAR(rx, x, 1e-3);
        EXPECT_NEAR(ry, y, 1e-3);
        EXPECT_NEAR(rz, z, 1e-3);
        // Six decimals.
        size_t dot = row.rfind('.');
        EXPECT_EQ(row.size() - dot - 1, 6u) << row;
        ++matched;
      }
    }
  }
  fclose(f);
  EXPECT_EQ(matched, 62u);
}

TEST(CliFk, FramesAreSortedAndListedOnce) {
  CliResult a = cli("fk --asf " + mocap("09-run.asf") + " --amc " + mocap("09_06-run.amc") +
                    " --frames 25,1,25");
  CliResult b = cli("fk --asf " + mocap("09-run.asf") + " --amc " + mocap("09_06-run.amc") +
                    " --frames 1,25");
  ASSERT_EQ(a.status, 0);
  EXPECT_EQ(a.out, b.out);
  CliResult range =
      cli("fk --asf " + mocap("09-run.asf") + " --amc " + mocap("09_06-run.amc") + " --frames 3-5");
  EXPECT_EQ(std::count(range.out.begin(), range.out.end(), '\n'), 1 + 3 * 31);
}

TEST(CliFk, AllFramesByDefault) {
  CliResult r = cli("fk --asf " + mocap("nonCMU-tabs.asf") + " --amc " + mocap("nonCMU-tabs.amc"));
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1 + 300 * 19);  // root + 18 bones
}

TEST(CliFk, BadInputExitsTwoWithFileAndLine) {
  CliResult missing = cli("fk --asf /nonexistent.asf --amc x.amc", true);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("/nonexistent.asf: cannot open"), std::string::npos) << missing.out;
  CliResult mismatch =
      cli("fk --asf " + mocap("nonCMU-tabs.asf") + " --amc " + mocap("07_05-walk.amc"), true);
  EXPECT_EQ(mismatch.status, 2);
  EXPECT_NE(mismatch.out.find("07_05-walk.amc:6: unknown bone 'lowerback'"), std::string::npos)
      << mismatch.out;
  CliResult frame =
      cli("fk --asf " + mocap("09-run.asf") + " --amc " + mocap("09_06-run.amc") + " --frames 9999",
          true);
  EXPECT_EQ(frame.status, 2);
  EXPECT_NE(frame.out.find("frame 9999 is not in"), std::string::npos);
  CliResult usage = cli("fk --asf", true);
  EXPECT_EQ(usage.status, 2);
  EXPECT_EQ(cli("fk --help").status, 0);
  EXPECT_NE(cli("fk --help").out.find("frame,bone,x,y,z"), std::string::npos);
}

TEST(CliInspect, TextAndJson) {
  CliResult t = cli("inspect " + mocap("07-walk.asf") + " " + mocap("07_05-walk.amc"));
  ASSERT_EQ(t.status, 0);
  EXPECT_NE(t.out.find("bones      31 (29 with dofs), 62 channels, hierarchy depth 10"),
            std::string::npos)
      << t.out;
  EXPECT_NE(t.out.find("frames     517 (1..517), 4.308 s at 120 fps"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("units      mass 1, length 0.45, angle deg"), std::string::npos);
  CliResult j = cli("inspect " + mocap("nonCMU-tabs.asf") + " " + mocap("nonCMU-tabs.amc") +
                    " --json --fps 30");
  ASSERT_EQ(j.status, 0);
  EXPECT_NE(j.out.find("\"units\": {\"mass\": \"kg\", \"length\": \"m\", \"angle\": \"deg\"}"),
            std::string::npos)
      << j.out.substr(0, 400);
  EXPECT_NE(j.out.find("\"frame_count\": 300"), std::string::npos);
  EXPECT_NE(j.out.find("\"duration_s\": 10"), std::string::npos);
  EXPECT_EQ(j.out.back(), '\n');
  EXPECT_EQ(cli("inspect").status, 2);
  EXPECT_EQ(cli("inspect --help").status, 0);
  EXPECT_EQ(cli("nosuchcommand").status, 2);
}

}  // namespace
}  // namespace glance
