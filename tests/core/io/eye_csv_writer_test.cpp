// The eye CSV: exact header, degrees with 6 decimals, names or '-', one row per frame.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <random>

#include "core/io/eye_csv_writer.h"

namespace glance {
namespace {

TEST(EyeCsvWriter, HeaderIsTheIssuesExactly) {
  EXPECT_STREQ(kEyeCsvHeader,
               "frame,state,target,fix_x,fix_y,fix_z,head_yaw,head_pitch,l_yaw,l_pitch,r_yaw,"
               "r_pitch,l_x,l_y,l_z,l_dx,l_dy,l_dz,r_x,r_y,r_z,r_dx,r_dy,r_dz");
}

TEST(EyeCsvWriter, WritesOneRowPerFrameInDegrees) {
  GazeTrack t;
  t.resize(2);
  GazeFrame a;
  a.state = GazeState::fixated;
  a.target = 1;
  a.fix = {1.0, -2.5, 3.25};
  a.head_yaw = M_PI / 4;     // 45 degrees
  a.head_pitch = -M_PI / 6;  // -30 degrees
  a.eye_yaw[0] = M_PI / 180.0;
  a.eye_pitch[0] = -1e-9;  // rounds to zero: printed without a minus sign
  a.eye_yaw[1] = -M_PI / 2;
  a.eye_pitch[1] = M_PI / 3;
  a.eye_centre[0] = {0.1, 0.2, 0.3};
  a.eye_dir[0] = {0.0, 0.0, 1.0};
  a.eye_centre[1] = {-0.1, 0.2, 0.3};
  a.eye_dir[1] = {0.6, 0.0, -0.8};
  t.set(0, a);
  GazeFrame idle;
  idle.fix = {0.0, 0.0, 30.0};
  idle.eye_dir[0] = idle.eye_dir[1] = {0.0, 0.0, 1.0};
  t.set(1, idle);
  const std::string csv = format_eye_csv(t, {7, 8}, {"ball", "bee, the big one"});
  const std::string expected =
      std::string(kEyeCsvHeader) +
      "\n7,fixated,\"bee, the big one\",1.000000,-2.500000,3.250000,45.000000,-30.000000,"
      "1.000000,0.000000,-90.000000,60.000000,0.100000,0.200000,0.300000,0.000000,0.000000,"
      "1.000000,-0.100000,0.200000,0.300000,0.600000,0.000000,-0.800000\n"
      "8,idle,-,0.000000,0.000000,30.000000,0.000000,0.000000,0.000000,0.000000,0.000000,"
      "0.000000,0.000000,0.000000,0.000000,0.000000,0.000000,1.000000,0.000000,0.000000,"
      "0.000000,0.000000,0.000000,1.000000\n";
  EXPECT_EQ(csv, expected);
}

TEST(GazeTrack, SetAndGetRoundTrip) {
  GazeTrack t;
  t.resize(3);
  GazeFrame g;
  g.state = GazeState::fixated;
  g.target = 2;
  g.head_yaw = 0.5;
  g.eye_pitch[1] = -0.25;
  g.eye_centre[0] = {1, 2, 3};
  t.set(2, g);
  GazeFrame r = t.get(2);
  EXPECT_EQ(r.state, GazeState::fixated);
  EXPECT_EQ(r.target, 2);
  EXPECT_EQ(r.head_yaw, 0.5);
  EXPECT_EQ(r.eye_pitch[1], -0.25);
  EXPECT_EQ(r.eye_centre[0].z, 3.0);
  EXPECT_EQ(t.get(0).state, GazeState::idle);
  EXPECT_EQ(t.get(0).target, -1);
}

}  // namespace
}  // namespace glance

namespace glance {
namespace {

// The writer's fast number path must print exactly what std::to_chars prints.
TEST(EyeCsvWriter, NumbersMatchExactlyRoundedToChars) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mag(-7.0, 7.0);
  std::vector<double> values = {0.0000005, -0.0000005, 0.0000015,      2.5e-7,
                                -2.5e-7,   0.1234565,  999999.9999995, -1e9,
                                1.25e12,   1e-300,     123.0000004999};
  for (int i = 0; i < 20000; ++i) {
    double v = std::pow(10.0, mag(rng)) * (rng() & 1 ? 1.0 : -1.0);
    if (i % 7 == 0) v = std::round(v * 2e6) / 2e6;  // many exact ties in decimal
    values.push_back(v);
  }
  GazeTrack t;
  t.resize(static_cast<int>(values.size()));
  for (size_t i = 0; i < values.size(); ++i) {
    GazeFrame g;
    g.fix = {values[i], 0.0, 0.0};
    t.set(static_cast<int>(i), g);
  }
  const std::string csv = format_eye_csv(t, {}, {});
  size_t pos = csv.find('\n') + 1;
  for (size_t i = 0; i < values.size(); ++i) {
    const size_t a = csv.find(",-,", pos) + 3;
    const size_t b = csv.find(',', a);
    char buf[400];
    auto r = std::to_chars(buf, buf + sizeof buf, values[i], std::chars_format::fixed, 6);
    std::string want(buf, r.ptr);
    if (want == "-0.000000") want = "0.000000";
    ASSERT_EQ(csv.substr(a, b - a), want) << values[i];
    pos = csv.find('\n', b) + 1;
  }
}

}  // namespace
}  // namespace glance
