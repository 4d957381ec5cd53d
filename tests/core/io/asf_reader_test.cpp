// The ASF reader on the real CMU and non-CMU skeletons and on hand-written files that use
// the rest of the format.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "core/io/asf_reader.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

TEST(AsfReader, CmuWalkSkeleton) {
  auto s = load_asf(test::shared_path("mocap/07-walk.asf"));
  ASSERT_TRUE(s) << s.error().str();
  EXPECT_EQ(s->bone_count(), 31);
  EXPECT_EQ(s->channel_count(), 62);  // root 6 + 56 rotation dofs on 27 bones
  EXPECT_EQ(s->name(0), "root");
  EXPECT_EQ(s->desc().version, "1.10");
  EXPECT_EQ(s->desc().name, "VICON");
  EXPECT_DOUBLE_EQ(s->desc().units.length, 0.45);
  EXPECT_EQ(s->desc().units.angle, AngleUnit::degrees);
  // Parents first.
  for (int b = 1; b < s->bone_count(); ++b) EXPECT_LT(s->parent(b), b);
  int femur = s->find("lfemur");
  ASSERT_GT(femur, 0);
  EXPECT_EQ(s->name(s->parent(femur)), "lhipjoint");
  EXPECT_EQ(s->dofs(femur), (std::vector<Dof>{Dof::rx, Dof::ry, Dof::rz}));
  ASSERT_EQ(s->limits(femur).size(), 3u);
  EXPECT_DOUBLE_EQ(s->limits(femur)[0].lo, -160.0);
  EXPECT_DOUBLE_EQ(s->limits(femur)[0].hi, 20.0);
  // axis 0 0 20 XYZ: C = Rz(20 deg).
  const glm::dmat3& c = s->axis(femur);
  EXPECT_NEAR(c[0][0], std::cos(20.0 * M_PI / 180.0), 1e-15);
  EXPECT_NEAR(c[0][1], std::sin(20.0 * M_PI / 180.0), 1e-15);
  EXPECT_NEAR(c[2][2], 1.0, 1e-15);
  // root lowerback upperback thorax lclavicle lhumerus lradius lwrist lhand lfingers
  EXPECT_EQ(s->depth(), 10);
}

TEST(AsfReader, NonCmuTabsWordUnitsUnnormalisedDirectionsChildrenFirst) {
  auto s = load_asf(test::shared_path("mocap/nonCMU-tabs.asf"));
  ASSERT_TRUE(s) << s.error().str();
  const SkeletonDesc& d = s->desc();
  EXPECT_EQ(d.units.mass_word, "kg");
  EXPECT_EQ(d.units.length_word, "m");
  EXPECT_NE(d.documentation.find("fps:30"), std::string::npos);
  int head = s->find("Head");
  ASSERT_GT(head, 0);
  EXPECT_NEAR(glm::length(s->direction(head)), 1.0, 1e-12);
  EXPECT_NEAR(s->direction(head).y, 116.2 / std::sqrt(18.5 * 18.5 + 116.2 * 116.2 + 38.8 * 38.8),
              1e-12);
  EXPECT_TRUE(std::isinf(s->limits(head)[0].lo));
  EXPECT_LT(s->limits(head)[0].lo, 0);
  EXPECT_TRUE(std::isinf(s->limits(head)[0].hi));
  for (int b = 1; b < s->bone_count(); ++b) EXPECT_LT(s->parent(b), b);
}

const char* kSmall =
    "# a hand-written skeleton\r\n"
    ":version 1.10\r\n"
    ":name test\r\n"
    ":units mass 2.0 length 1.0 angle rad\r\n"
    ":root\r\n"
    "  order RZ TX TY TZ\r\n"
    "  axis ZYX\r\n"
    "  position 1 2 3\r\n"
    "  orientation 0 0 0\r\n"
    ":bonedata\r\n"
    "  begin\r\n"
    "\tid 1\r\n"
    "\tname arm   # comment after a value\r\n"
    "\tdirection 0 2 0\r\n"
    "\tlength 4\r\n"
    "\taxis 0 0 0 YZX\r\n"
    "\tdof l rz tx\r\n"
    "\tlimits ( -1 1 ) (-inf\r\n"
    "\t  inf) (0 2)\r\n"
    "  end\r\n"
    ":hierarchy\r\n"
    "  begin\r\n"
    "    root arm\r\n"
    "  end\r\n";

TEST(AsfReader, HandWrittenCrlfAnyDofOrderLimitsAcrossLines) {
  auto d = parse_asf(kSmall, "small.asf");
  ASSERT_TRUE(d) << d.error().str();
  EXPECT_EQ(d->units.angle, AngleUnit::radians);
  EXPECT_DOUBLE_EQ(d->units.mass, 2.0);
  EXPECT_EQ(d->root.order, (std::vector<Dof>{Dof::rz, Dof::tx, Dof::ty, Dof::tz}));
  EXPECT_EQ(d->root.axis_order.axis, (std::array<int, 3>{2, 1, 0}));
  ASSERT_EQ(d->bones.size(), 1u);
  const BoneDesc& arm = d->bones[0];
  EXPECT_EQ(arm.name, "arm");
  EXPECT_EQ(arm.direction, glm::dvec3(0, 1, 0));  // normalised
  EXPECT_EQ(arm.axis_order.axis, (std::array<int, 3>{1, 2, 0}));
  EXPECT_EQ(arm.dofs, (std::vector<Dof>{Dof::l, Dof::rz, Dof::tx}));
  ASSERT_EQ(arm.limits.size(), 3u);
  EXPECT_DOUBLE_EQ(arm.limits[0].lo, -1);
  EXPECT_TRUE(std::isinf(arm.limits[1].hi));
  EXPECT_DOUBLE_EQ(arm.limits[2].hi, 2);
  auto s = build_skeleton(*d);
  ASSERT_TRUE(s) << s.error().str();
  EXPECT_EQ(s->channel_count(), 7);
  EXPECT_EQ(s->channel_label(4), "arm.l");
  EXPECT_EQ(s->channels(1).length_channel, 4);
  EXPECT_EQ(s->channels(1).trans_channel[0], 6);
  EXPECT_EQ(s->channels(1).rot_channel[0], 5);
}

TEST(AsfReader, EulerOrdersApplyFirstLetterFirst) {
  glm::dvec3 a(0.3, -0.7, 1.1);
  glm::dmat3 xyz = euler_to_matrix(a, EulerOrder{{0, 1, 2}});
  glm::dmat3 expect = axis_rotation(2, 1.1) * axis_rotation(1, -0.7) * axis_rotation(0, 0.3);
  glm::dmat3 zxy = euler_to_matrix(a, EulerOrder{{2, 0, 1}});
  glm::dmat3 expect_zxy = axis_rotation(1, -0.7) * axis_rotation(0, 0.3) * axis_rotation(2, 1.1);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(xyz[c][r], expect[c][r], 1e-15);
      EXPECT_NEAR(zxy[c][r], expect_zxy[c][r], 1e-15);
    }
  // Rz(90 deg) takes +X to +Y.
  glm::dvec3 y = axis_rotation(2, M_PI / 2) * glm::dvec3(1, 0, 0);
  EXPECT_NEAR(y.x, 0, 1e-15);
  EXPECT_NEAR(y.y, 1, 1e-15);
}

}  // namespace
}  // namespace glance
