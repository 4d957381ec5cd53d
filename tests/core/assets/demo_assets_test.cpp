// The committed demo files are exactly what glance-make-demo writes, and they load.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/file_io.h"
#include "core/kinematics/pose.h"

namespace glance {
namespace {

namespace fs = std::filesystem;

const std::string kDemoDir = std::string(GLANCE_SOURCE_DIR) + "/assets/demo";

std::string generator_path() {
#ifdef GLANCE_MAKE_DEMO
  return GLANCE_MAKE_DEMO;
#else
  // Built beside glance-cli (build/bin) when the tool's CMake could not wire the path in.
  return (fs::path(GLANCE_CLI).parent_path() / "glance-make-demo").string();
#endif
}

// Runs the generator into a fresh temporary folder and returns it.
fs::path generate(const std::string& tag) {
  const fs::path out =
      fs::temp_directory_path() / ("glance-demo-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string command = "'" + generator_path() + "' '" + out.string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

std::set<std::string> file_names(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename());
  return names;
}

std::string read(const fs::path& path) {
  Expected<std::string> text = read_file(path.string());
  EXPECT_TRUE(text.ok()) << path;
  return text.ok() ? *text : std::string();
}

TEST(DemoAssets, CommittedFilesAreExactlyTheGeneratorsOutput) {
  ASSERT_TRUE(fs::exists(generator_path())) << generator_path();
  const fs::path a = generate("a");
  const fs::path b = generate("b");
  const std::set<std::string> made = file_names(a);
  ASSERT_EQ(made.size(), 11u);
  // Nothing committed that the generator no longer makes, besides the hand-written README.
  std::set<std::string> committed = file_names(kDemoDir);
  committed.erase("README.md");
  EXPECT_EQ(committed, made);
  std::uintmax_t total = 0;
  for (const std::string& name : made) {
    const std::string text = read(a / name);
    EXPECT_EQ(text, read(b / name)) << name << " differs between two runs";
    EXPECT_TRUE(text == read(fs::path(kDemoDir) / name))
        << name << " is stale: run build/bin/glance-make-demo assets/demo";
    // Our own files: never the CMU AMC header line.
    EXPECT_NE(text.rfind("#!OML:ASF", 0), 0u) << name;
    EXPECT_EQ(text.rfind("# Glance demo", 0), 0u) << name;
    total += text.size();
  }
  EXPECT_LT(total, 3u * 1000u * 1000u);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(DemoAssets, GeneratorRefusesABadCommandLine) {
  const std::string command = "'" + generator_path() + "' > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

TEST(DemoAssets, SkeletonHasTheCmuBonesAndAnAdultsSize) {
  Expected<Skeleton> skeleton = load_asf(kDemoDir + "/glance-demo.asf");
  ASSERT_TRUE(skeleton.ok()) << skeleton.error().str();
  const char* names[] = {
      "root",      "lhipjoint", "lfemur", "ltibia",    "lfoot",     "ltoes",     "rhipjoint",
      "rfemur",    "rtibia",    "rfoot",  "rtoes",     "lowerback", "upperback", "thorax",
      "lowerneck", "upperneck", "head",   "lclavicle", "lhumerus",  "lradius",   "lwrist",
      "lhand",     "lfingers",  "lthumb", "rclavicle", "rhumerus",  "rradius",   "rwrist",
      "rhand",     "rfingers",  "rthumb"};
  ASSERT_EQ(skeleton->bone_count(), 31);
  for (const char* name : names) EXPECT_GE(skeleton->find(name), 0) << name;
  // CMU's channel layout: 6 root channels and 56 bone dofs over 28 bones (no dofs on the
  // hip joints).
  EXPECT_EQ(skeleton->channel_count(), 62);
  EXPECT_EQ(skeleton->dofs(skeleton->find("lhipjoint")).size(), 0u);
  EXPECT_EQ(skeleton->dofs(skeleton->find("lclavicle")).size(), 2u);
  EXPECT_EQ(skeleton->parent(skeleton->find("head")), skeleton->find("upperneck"));
  EXPECT_EQ(skeleton->parent(skeleton->find("rthumb")), skeleton->find("rwrist"));
  EXPECT_DOUBLE_EQ(skeleton->desc().units.length, 0.45);

  // Neutral pose: a 1.75 m adult at 1/0.45 inch a unit. From the lowest joint (the toes) to
  // the head bone's end is 30.43 units, 1.72 m; sole and crown add the rest. Toes forward
  // (+Z), left side at +X.
  std::vector<double> zeros(skeleton->channel_count(), 0.0);
  Pose pose;
  pose.resize(skeleton->bone_count());
  compute_pose(*skeleton, zeros.data(), 1.0, pose);
  double lowest = 0.0;
  for (int b = 0; b < skeleton->bone_count(); ++b) lowest = std::min(lowest, pose.end[b].y);
  const double height_m = (pose.end[skeleton->find("head")].y - lowest) * 0.0254 / 0.45;
  EXPECT_NEAR(height_m, 1.72, 0.01);
  const int ltoes = skeleton->find("ltoes");
  EXPECT_GT(pose.end[ltoes].z - pose.start[skeleton->find("lfoot")].z, 3.0);
  EXPECT_GT(pose.end[skeleton->find("lhumerus")].x, 3.0);
  EXPECT_LT(pose.end[skeleton->find("rhumerus")].x, -3.0);
}

TEST(DemoAssets, EveryMotionLoadsWithinTheSkeletonsLimits) {
  Expected<Skeleton> skeleton = load_asf(kDemoDir + "/glance-demo.asf");
  ASSERT_TRUE(skeleton.ok()) << skeleton.error().str();
  const std::pair<const char*, int> clips[] = {{"stick-swing.amc", 600},
                                               {"still.amc", 720},
                                               {"idle-shift.amc", 720},
                                               {"walk-in-place.amc", 720}};
  const int root_channels = 6;
  for (const auto& [name, frames] : clips) {
    Expected<Motion> motion = load_amc(kDemoDir + "/" + name, *skeleton);
    ASSERT_TRUE(motion.ok()) << motion.error().str();
    EXPECT_EQ(motion->frame_count(), frames) << name;
    EXPECT_TRUE(motion->warnings.empty()) << name;
    EXPECT_EQ(motion->frame_numbers.front(), 1);
    EXPECT_EQ(motion->frame_numbers.back(), frames);
    for (int f = 0; f < motion->frame_count(); ++f) {
      const double* values = motion->frame(f);
      for (int c = root_channels; c < motion->channel_count; ++c) {
        const int bone = skeleton->channel_bone(c);
        const int k = c - skeleton->channels(bone).first;
        const DofLimit& limit = skeleton->limits(bone)[k];
        ASSERT_GE(values[c], limit.lo)
            << name << " frame " << f + 1 << " " << skeleton->channel_label(c);
        ASSERT_LE(values[c], limit.hi)
            << name << " frame " << f + 1 << " " << skeleton->channel_label(c);
      }
    }
  }
}

TEST(DemoAssets, FeetStayOnTheGroundInEveryFrame) {
  Expected<Skeleton> skeleton = load_asf(kDemoDir + "/glance-demo.asf");
  ASSERT_TRUE(skeleton.ok()) << skeleton.error().str();
  Pose pose;
  pose.resize(skeleton->bone_count());
  for (const char* name : {"stick-swing.amc", "still.amc", "idle-shift.amc", "walk-in-place.amc"}) {
    Expected<Motion> motion = load_amc(kDemoDir + "/" + name, *skeleton);
    ASSERT_TRUE(motion.ok()) << motion.error().str();
    for (int f = 0; f < motion->frame_count(); ++f) {
      compute_pose(*skeleton, motion->frame(f), motion->angle_scale(), pose);
      double lowest = 1e9;
      for (int b = 0; b < skeleton->bone_count(); ++b) lowest = std::min(lowest, pose.end[b].y);
      // The lowest joint (a toe) sits one sole, 0.35 units (2 cm), above the ground at y = 0;
      // within 0.1 units (6 mm) the feet neither float nor sink.
      ASSERT_NEAR(lowest, 0.35, 0.1) << name << " frame " << f + 1;
    }
  }
}

}  // namespace
}  // namespace glance
