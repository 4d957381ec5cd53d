// Forward kinematics against the positions independent programs computed for every clip
// (../shared/reference/README.md): max error <= 1e-3 ASF units.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/kinematics/pose.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

struct Row {
  int frame;
  std::string bone;
  glm::dvec3 p;
};

std::vector<Row> read_reference(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frame,bone,x,y,z");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::stringstream ss(line);
    std::string f, b, x, y, z;
    std::getline(ss, f, ',');
    std::getline(ss, b, ',');
    std::getline(ss, x, ',');
    std::getline(ss, y, ',');
    std::getline(ss, z, ',');
    rows.push_back({std::stoi(f), b, {std::stod(x), std::stod(y), std::stod(z)}});
  }
  return rows;
}

class ReferenceFk : public ::testing::TestWithParam<test::Clip> {};

TEST_P(ReferenceFk, MatchesIndependentImplementations) {
  const test::Clip& clip = GetParam();
  auto skeleton = load_asf(test::shared_path("mocap/" + clip.asf));
  ASSERT_TRUE(skeleton) << skeleton.error().str();
  auto motion = load_amc(test::shared_path("mocap/" + clip.amc), *skeleton);
  ASSERT_TRUE(motion) << motion.error().str();
  ASSERT_EQ(motion->frame_count(), clip.frames);

  std::string csv = clip.amc.substr(0, clip.amc.size() - 4) + ".csv";
  auto rows = read_reference(test::shared_path("reference/" + csv));
  ASSERT_GT(rows.size(), 60u);
  Pose pose;
  pose.resize(skeleton->bone_count());
  int current = -1;
  double worst = 0.0;
  std::set<int> frames;
  for (const Row& r : rows) {
    int f = motion->find_frame(r.frame);
    ASSERT_GE(f, 0) << "frame " << r.frame;
    if (f != current) {
      compute_pose(*skeleton, motion->frame(f), motion->angle_scale(), pose);
      current = f;
      frames.insert(r.frame);
    }
    int b = skeleton->find(r.bone);
    ASSERT_GE(b, 0) << r.bone;
    glm::dvec3 d = pose.end[b] - r.p;
    double err = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
    worst = std::max(worst, err);
    EXPECT_LE(err, 1e-3) << clip.amc << " frame " << r.frame << " bone " << r.bone;
  }
  // Every bone of every listed frame is covered.
  EXPECT_EQ(rows.size(), frames.size() * static_cast<size_t>(skeleton->bone_count()));
  RecordProperty("max_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(AllClips, ReferenceFk, ::testing::ValuesIn(test::shared_clips()),
                         test::ClipTestName());

}  // namespace
}  // namespace glance
