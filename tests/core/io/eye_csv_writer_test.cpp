// The eye CSV: exact header, degrees with 6 decimals, names or '-', one row per frame.

#include <gtest/gtest.h>

#include <cmath>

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
