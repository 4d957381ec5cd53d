// The BVH export opened by a real client: Blender's own BVH importer. Every imported bone's
// world head must be Glance's joint (forward kinematics) and each eye bone must point along the
// eye file's gaze, at several frames of real clips.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/evaluate/augment.h"
#include "core/io/file_io.h"
#include "core/kinematics/pose.h"
#include "core/output/bvh_writer.h"
#include "core/scene/scene_loader.h"

namespace glance {
namespace {

namespace fs = std::filesystem;

const std::string kSource = std::string(GLANCE_SOURCE_DIR) + "/";
const std::string kMocap = std::string(GLANCE_SHARED_DIR) + "/mocap/";

struct BlenderBone {
  glm::dvec3 head, tail;
};

void check_in_blender(const std::string& asf, const std::string& amc, const std::string& env,
                      const std::vector<int>& frames) {
  const std::string blender = GLANCE_BLENDER;
  ASSERT_FALSE(blender.empty()) << "Blender is not installed (blender not found on PATH at "
                                   "configure time): the BVH export cannot be checked";
  GazeParams p;
  p.model = GazeModel::natural;
  auto scene =
      load_scene(SceneFiles{kMocap + asf, kMocap + amc, env.empty() ? "" : kSource + env}, {p});
  ASSERT_TRUE(scene) << scene.error().str();
  auto results = augment_scene(*scene);
  ASSERT_TRUE(results) << results.error().str();
  const SceneCharacterGaze& r = results->front();
  const Motion* m = &r.motion;
  const CharacterGaze* g = &r;
  const fs::path d = fs::temp_directory_path() / ("glance_bvh_blender_" + amc);
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string bvh = (d / "clip.bvh").string(), out = (d / "bones.txt").string();
  ASSERT_TRUE(write_file_atomic(bvh, format_bvh(OutputContext{*scene, 0, {&m, 1}, {&g, 1}, {}})));
  std::string list;
  for (int f : frames) list += (list.empty() ? "" : ",") + std::to_string(f);
  const std::string cmd = blender + " -b --factory-startup --python " + kSource +
                          "tests/export/bvh_blender_check.py -- " + bvh + " " + out + " " + list +
                          " > " + (d / "blender.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  std::map<std::pair<int, std::string>, BlenderBone> bones;
  std::ifstream in(out);
  int frame;
  std::string name;
  BlenderBone b;
  while (in >> frame >> name >> b.head.x >> b.head.y >> b.head.z >> b.tail.x >> b.tail.y >>
         b.tail.z)
    bones[{frame, name}] = b;

  const SceneCharacter& who = scene->characters[0];
  const Skeleton& sk = who.skeleton;
  const double cm = who.metres_per_unit * 100.0;
  ASSERT_EQ(bones.size(), frames.size() * static_cast<std::size_t>(sk.bone_count() + 2));
  Pose pose;
  pose.resize(sk.bone_count());
  compute_pose(sk, m->frame(0), m->angle_scale(), pose);
  double lo = 1e300, hi = -1e300;
  for (const glm::dvec3& s : pose.end) lo = std::min(lo, s.y), hi = std::max(hi, s.y);
  const double height = (hi - lo) * cm;
  const char* eyes[2] = {"lefteye", "righteye"};
  for (int f : frames) {
    compute_pose(sk, m->frame(f), m->angle_scale(), pose);
    for (int bone = 0; bone < sk.bone_count(); ++bone) {
      const BlenderBone& got = bones[{f, sk.name(bone)}];
      EXPECT_LE(glm::length(got.head - pose.start[bone] * cm), 1e-4 * height)
          << "frame " << f << " " << sk.name(bone);
    }
    for (int e = 0; e < 2; ++e) {
      const BlenderBone& got = bones[{f, eyes[e]}];
      const glm::dvec3 centre = who.placement.to_local(r.track.eye_centre[e][f]) * cm;
      EXPECT_LE(glm::length(got.head - centre), 1e-4 * height) << "frame " << f << eyes[e];
      const glm::dvec3 gaze = who.placement.dir_to_local(r.track.eye_dir[e][f]);
      const glm::dvec3 dir = got.tail - got.head;
      const double deg =
          std::atan2(glm::length(glm::cross(dir, gaze)), glm::dot(dir, gaze)) * 180.0 / M_PI;
      EXPECT_LE(deg, 0.5) << "frame " << f << " " << eyes[e];
    }
  }
}

TEST(BvhInBlender, WalkJointsAndEyesMatchGlance) {
  check_in_blender("07-walk.asf", "07_05-walk.amc", "tests/pinned/walk-objects.environment",
                   {0, 57, 150, 315});
}

TEST(BvhInBlender, MartialArtsJointsAndEyesMatchGlance) {
  check_in_blender("135-martialArts.asf", "135_06-martialArts.amc",
                   "tests/bench/data/five-moving-objects.environment", {0, 800, 2000, 3260});
}

// A skeleton of another make: tabs, units as words, children listed before parents, the root
// line not first in each frame; no environment (idle gaze).
TEST(BvhInBlender, AnotherMakesSkeletonJointsAndEyesMatchGlance) {
  check_in_blender("nonCMU-tabs.asf", "nonCMU-tabs.amc", "", {0, 99, 199, 299});
}

}  // namespace
}  // namespace glance
