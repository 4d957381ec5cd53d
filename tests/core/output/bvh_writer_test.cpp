// The BVH export read back by the tests' own BVH reader: its forward kinematics must give
// Glance's (compute_pose) at every frame, the eyes must sit at the eye file's centres and look
// along its gaze, and the row must be reachable as `glance-cli augment --out-bvh`.

#include "core/output/bvh_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/evaluate/augment.h"
#include "core/io/file_io.h"
#include "core/kinematics/pose.h"
#include "core/output/output_files.h"
#include "core/scene/scene_loader.h"
#include "tests/core/output/bvh_reader.h"

namespace glance {
namespace {

namespace fs = std::filesystem;
using test::Bvh;
using test::BvhJoint;
using test::BvhPose;

const std::string kMocap = std::string(GLANCE_SHARED_DIR) + "/mocap/";
const std::string kSource = std::string(GLANCE_SOURCE_DIR) + "/";

struct Gazed {
  Scene scene;
  std::vector<SceneCharacterGaze> results;
  std::string bvh;
};

Gazed gaze_clip(const std::string& asf, const std::string& amc, const std::string& env) {
  GazeParams p;
  p.model = GazeModel::natural;
  auto scene = load_scene(SceneFiles{kMocap + asf, kMocap + amc, kSource + env}, {p});
  EXPECT_TRUE(scene) << scene.error().str();
  auto results = augment_scene(*scene);
  EXPECT_TRUE(results) << results.error().str();
  Gazed g{std::move(*scene), std::move(*results), {}};
  const Motion* m = &g.results[0].motion;
  const CharacterGaze* cg = &g.results[0];
  g.bvh = format_bvh(OutputContext{g.scene, 0, {&m, 1}, {&cg, 1}, {}});
  return g;
}

double angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180.0 / M_PI;
}

// Every joint and End Site of every frame against compute_pose (bone starts and leaf ends),
// and the eyes against the eye file.
void expect_same_figure(const Gazed& g) {
  const SceneCharacter& who = g.scene.characters[0];
  const Skeleton& sk = who.skeleton;
  const Motion& motion = g.results[0].motion;
  const GazeTrack& track = g.results[0].track;
  const double cm = who.metres_per_unit * 100.0;
  const Bvh bvh = test::parse_bvh(g.bvh);
  ASSERT_EQ(bvh.frames, motion.frame_count());
  EXPECT_DOUBLE_EQ(bvh.frame_time, 1.0 / g.scene.fps);
  ASSERT_EQ(static_cast<int>(bvh.joints.size()), sk.bone_count() + 2);
  const int eye[2] = {bvh.find("lefteye"), bvh.find("righteye")};
  const int head = bvh.find("head");
  ASSERT_GE(head, 0);
  for (int e : eye) {
    ASSERT_GE(e, 0);
    EXPECT_EQ(bvh.joints[static_cast<std::size_t>(e)].parent, head);
  }
  std::vector<int> joint_of(static_cast<std::size_t>(sk.bone_count()));
  for (int b = 0; b < sk.bone_count(); ++b) {
    joint_of[static_cast<std::size_t>(b)] = bvh.find(sk.name(b));
    ASSERT_GE(joint_of[static_cast<std::size_t>(b)], 0) << sk.name(b);
  }

  Pose pose;
  pose.resize(sk.bone_count());
  BvhPose bp;
  // The figure's size: its height in the first frame, centimetres.
  compute_pose(sk, motion.frame(0), motion.angle_scale(), pose);
  double lo = 1e300, hi = -1e300;
  for (const glm::dvec3& s : pose.end) lo = std::min(lo, s.y), hi = std::max(hi, s.y);
  const double size = (hi - lo) * cm;
  ASSERT_GT(size, 100.0);  // a person, in centimetres
  double worst = 0.0, worst_centre = 0.0, worst_gaze = 0.0;
  int ends = 0;
  for (int f = 0; f < motion.frame_count(); ++f) {
    compute_pose(sk, motion.frame(f), motion.angle_scale(), pose);
    test::bvh_pose(bvh, f, bp);
    for (int b = 0; b < sk.bone_count(); ++b) {
      const auto j = static_cast<std::size_t>(joint_of[static_cast<std::size_t>(b)]);
      worst = std::max(worst, glm::length(bp.position[j] - pose.start[b] * cm));
      if (bvh.joints[j].has_end) {
        worst = std::max(worst, glm::length(bp.end[j] - pose.end[b] * cm));
        ends += f == 0;
      }
    }
    for (int e = 0; e < 2; ++e) {
      const auto j = static_cast<std::size_t>(eye[e]);
      const glm::dvec3 centre = who.placement.to_local(track.eye_centre[e][f]) * cm;
      worst_centre = std::max(worst_centre, glm::length(bp.position[j] - centre));
      ASSERT_TRUE(bvh.joints[j].has_end);
      const glm::dvec3 dir = who.placement.dir_to_local(track.eye_dir[e][f]);
      worst_gaze = std::max(worst_gaze, angle_deg(bp.end[j] - bp.position[j], dir));
    }
  }
  EXPECT_LE(worst / size, 1e-9);
  EXPECT_LE(worst_centre / size, 1e-6);
  EXPECT_LE(worst_gaze, 0.01);
  EXPECT_GE(ends, 5);  // hands, feet, ... (the head's end gives way to the eyes)
  // The eyes move: the gaze is carried, not a constant.
  double spread = 0.0;
  for (int f = 0; f < motion.frame_count(); ++f)
    spread = std::max(spread, angle_deg(track.eye_dir[0][f], track.eye_dir[0][0]));
  EXPECT_GT(spread, 5.0);
}

TEST(BvhWriter, WalkReproducesGlancesFigureAndGaze) {
  expect_same_figure(
      gaze_clip("07-walk.asf", "07_05-walk.amc", "tests/pinned/walk-objects.environment"));
}

TEST(BvhWriter, MartialArtsReproducesGlancesFigureAndGaze) {
  expect_same_figure(gaze_clip("135-martialArts.asf", "135_06-martialArts.amc",
                               "tests/bench/data/five-moving-objects.environment"));
}

TEST(BvhWriter, HierarchyFollowsTheAsf) {
  const Gazed g =
      gaze_clip("07-walk.asf", "07_05-walk.amc", "tests/pinned/walk-objects.environment");
  const Bvh bvh = test::parse_bvh(g.bvh);
  const Skeleton& sk = g.scene.characters[0].skeleton;
  const double cm = g.scene.characters[0].metres_per_unit * 100.0;
  EXPECT_NEAR(cm, 5.644444, 1e-6);  // CMU: 0.0254 / 0.45 m
  ASSERT_EQ(bvh.joints[0].name, "root");
  EXPECT_EQ(bvh.joints[0].channels,
            (std::vector<std::string>{"Xposition", "Yposition", "Zposition", "Zrotation",
                                      "Xrotation", "Yrotation"}));
  for (std::size_t j = 1; j < bvh.joints.size(); ++j)
    EXPECT_EQ(bvh.joints[j].channels,
              (std::vector<std::string>{"Zrotation", "Xrotation", "Yrotation"}));
  const BvhJoint& femur = bvh.joints[static_cast<std::size_t>(bvh.find("ltibia"))];
  EXPECT_EQ(bvh.joints[static_cast<std::size_t>(femur.parent)].name, "lfemur");
  const glm::dvec3 femur_vector = sk.bone_vector(sk.find("lfemur")) * cm;
  EXPECT_LT(glm::length(femur.offset - femur_vector), 1e-12);
  EXPECT_EQ(bvh.joints[static_cast<std::size_t>(bvh.find("lhipjoint"))].offset, glm::dvec3(0.0));
  // An eye's End Site: 24 mm ahead along the head's forward axis (CMU: +Z).
  const BvhJoint& eye = bvh.joints[static_cast<std::size_t>(bvh.find("lefteye"))];
  EXPECT_LT(glm::length(eye.end_offset - glm::dvec3(0.0, 0.0, 2.4)), 1e-12);
  EXPECT_FALSE(bvh.joints[static_cast<std::size_t>(bvh.find("head"))].has_end);
}

// A bone with translation dofs and one with a length dof (rare outside CMU): the moving joints
// get position channels and the figure still comes out as Glance's, through gimbal lock too.
TEST(BvhWriter, TranslationAndLengthDofsBecomePositionChannels) {
  const fs::path d = fs::temp_directory_path() / "glance_bvh_moving";
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string asf =
      ":version 1.10\n:name moving\n:units\n  mass 1.0\n  length 0.45\n  angle deg\n"
      ":root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 1 2 3\n  orientation 0 0 0\n"
      ":bonedata\n"
      "  begin\n    id 1\n    name a\n    direction 0 1 0\n    length 2\n"
      "    axis 0 0 30 XYZ\n    dof tx ty tz rx ry rz\n  end\n"
      "  begin\n    id 2\n    name b\n    direction 1 0 0\n    length 3\n"
      "    axis 10 0 0 XYZ\n    dof rx rz l\n  end\n"
      "  begin\n    id 3\n    name c\n    direction 0 0 1\n    length 1\n"
      "    axis 0 20 0 XYZ\n    dof ry\n  end\n"
      "  begin\n    id 4\n    name d\n    direction 1 0 0\n    length 1\n"
      "    axis 0 0 0 XYZ\n    dof rx ry rz\n  end\n"
      ":hierarchy\n  begin\n    root a\n    a b\n    b c\n    c d\n  end\n";
  std::string amc = ":FULLY-SPECIFIED\n:DEGREES\n";
  // d's local rotation Rz * Rx(90 degrees): gimbal lock of the Z X Y channels, exactly and
  // nearly; then ordinary angles.
  const char* d_line[5] = {"d 90 0 30\n", "d -90 0 -60\n", "d 89.9999999 7 20\n", "d 10 20 30\n",
                           "d -50 170 -100\n"};
  for (int f = 1; f <= 5; ++f) {
    const std::string k = std::to_string(f);
    amc += k + "\nroot " + k + " 2 -" + k + " 10 " + k + "5 -30\na 0." + k + " -0.3 " + k +
           " 15 -25 4" + k + "\nb 3" + k + " -20 0." + k + "\nc 4" + k + "\n" + d_line[f - 1];
  }
  ASSERT_TRUE(write_file_atomic((d / "m.asf").string(), asf));
  ASSERT_TRUE(write_file_atomic((d / "m.amc").string(), amc));
  auto scene = load_scene(SceneFiles{(d / "m.asf").string(), (d / "m.amc").string(), ""});
  ASSERT_TRUE(scene) << scene.error().str();
  const Motion* m = &scene->characters[0].motion;
  const CharacterGaze none;  // no head: no gaze, no eyes
  const CharacterGaze* g = &none;
  const Bvh bvh = test::parse_bvh(format_bvh(OutputContext{*scene, 0, {&m, 1}, {&g, 1}, {}}));
  ASSERT_EQ(bvh.joints.size(), 5u);
  const std::vector<std::string> moving = {"Xposition", "Yposition", "Zposition",
                                           "Zrotation", "Xrotation", "Yrotation"};
  EXPECT_EQ(bvh.joints[1].channels, moving);     // a: its own tx ty tz
  EXPECT_EQ(bvh.joints[2].channels.size(), 3u);  // b: rotations only
  EXPECT_EQ(bvh.joints[3].channels, moving);     // c: its parent's length moves it
  const Skeleton& sk = scene->characters[0].skeleton;
  const double cm = scene->characters[0].metres_per_unit * 100.0;
  const double size = (2.0 + 3.0 + 1.0 + 1.0) * cm;  // the bones' lengths end to end
  Pose pose;
  pose.resize(sk.bone_count());
  BvhPose bp;
  ASSERT_EQ(bvh.frames, 5);
  for (int f = 0; f < 5; ++f) {
    compute_pose(sk, m->frame(f), m->angle_scale(), pose);
    test::bvh_pose(bvh, f, bp);
    for (int b = 0; b < sk.bone_count(); ++b) {
      const auto j = static_cast<std::size_t>(bvh.find(sk.name(b)));
      EXPECT_LT(glm::length(bp.position[j] - pose.start[b] * cm), 1e-9 * size) << sk.name(b) << f;
    }
    EXPECT_LT(glm::length(bp.end[4] - pose.end[sk.find("d")] * cm), 1e-9 * size) << f;
    // The length dof really moved c.
    const double b_length = glm::length(pose.start[sk.find("c")] - pose.start[sk.find("b")]);
    EXPECT_GT(std::abs(b_length - 3.0), 0.05);
  }
}

std::string slurp(const fs::path& p) {
  auto text = read_file(p.string());
  EXPECT_TRUE(text) << p;
  return text ? *text : std::string();
}

TEST(BvhWriter, CliWritesItAloneAndPerCharacterInAFolder) {
  const fs::path d = fs::temp_directory_path() / "glance_bvh_cli";
  fs::remove_all(d);
  fs::create_directories(d / "folder");
  const std::string alone = (d / "walk.bvh").string();
  const std::string cmd = std::string(GLANCE_CLI) + " augment --asf " + kMocap +
                          "07-walk.asf --amc " + kMocap + "07_05-walk.amc --env " + kSource +
                          "tests/pinned/walk-objects.environment --model natural --out-bvh " +
                          alone;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const Gazed g =
      gaze_clip("07-walk.asf", "07_05-walk.amc", "tests/pinned/walk-objects.environment");
  EXPECT_EQ(slurp(alone), g.bvh);

  const std::string scene = kSource + "assets/demo/rolling-spheres.scene";
  const std::string folder = std::string(GLANCE_CLI) + " augment --scene " + scene + " --out-dir " +
                             (d / "folder").string();
  ASSERT_EQ(std::system(folder.c_str()), 0) << folder;
  auto loaded = load_scene(SceneFiles{"", "", "", scene});
  ASSERT_TRUE(loaded) << loaded.error().str();
  for (const SceneCharacter& c : loaded->characters) {
    const std::string text = slurp(d / "folder" / (c.name + ".bvh"));
    const Bvh bvh = test::parse_bvh(text);
    EXPECT_EQ(bvh.frames, c.motion.frame_count()) << c.name;
    EXPECT_GE(bvh.find("lefteye"), 0) << c.name;
  }
}

}  // namespace
}  // namespace glance
