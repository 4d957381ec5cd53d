// The demo scenes show what they are made for: the ball stays on the stick, the bee flies
// mostly in front of the face and sometimes behind it, the scenes' files all load.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_reader.h"
#include "core/io/environment_track.h"
#include "core/io/file_io.h"
#include "core/kinematics/pose.h"
#include "core/scene/scene_loader.h"

namespace glance {
namespace {

const std::string kDemoDir = std::string(GLANCE_SOURCE_DIR) + "/assets/demo";
constexpr double kFps = 120.0;

struct Clip {
  Skeleton skeleton;
  Motion motion;
  EnvironmentTrack track;
};

// The demo skeleton, `amc` and `environment`, sampled at the clip's frames as the tools load
// them (attached objects by forward kinematics).
Clip load_clip(const std::string& amc, const std::string& environment) {
  SceneLoadOptions options;
  options.params.fps = kFps;
  Expected<Scene> scene = load_scene(
      SceneFiles{kDemoDir + "/glance-demo.asf", kDemoDir + "/" + amc, kDemoDir + "/" + environment},
      options);
  EXPECT_TRUE(scene.ok()) << scene.error().str();
  SceneCharacter& c = scene->characters[0];
  return {std::move(c.skeleton), std::move(c.motion), std::move(scene->objects)};
}

int object_index(const EnvironmentTrack& track, const std::string& name) {
  for (int i = 0; i < track.object_count; ++i)
    if (track.names[i] == name) return i;
  return -1;
}

TEST(DemoScenes, BallStaysOnTheEndOfTheStickInTheRightHand) {
  const Clip clip = load_clip("stick-swing.amc", "stick-ball.environment");
  const int ball = object_index(clip.track, "ball");
  ASSERT_GE(ball, 0);
  EXPECT_EQ(clip.track.object_count, 3);  // the ball and two still objects to choose from
  const int hand = clip.skeleton.find("rhand");
  Pose pose;
  pose.resize(clip.skeleton.bone_count());
  const double stick_length = 14.0;  // the generator's kStickLength, 0.79 m
  glm::dvec3 lo(1e9), hi(-1e9);
  for (int f = 0; f < clip.motion.frame_count(); ++f) {
    compute_pose(clip.skeleton, clip.motion.frame(f), clip.motion.angle_scale(), pose);
    const EnvironmentFrame objects = clip.track.frame(f);
    ASSERT_TRUE(objects.present[ball]) << f;
    const glm::dvec3 stick = objects.position[ball] - pose.end[hand];
    const glm::dvec3 along = glm::normalize(pose.end[hand] - pose.start[hand]);
    // The ball is carried by the hand (an attach line): on the stick to rounding.
    ASSERT_NEAR(glm::length(stick), stick_length, 1e-12) << "frame " << f + 1;
    ASSERT_LE(glm::length(objects.position[ball] - (pose.end[hand] + stick_length * along)),
              1e-12 * glm::length(objects.position[ball]))
        << "frame " << f + 1;
    lo = glm::min(lo, objects.position[ball]);
    hi = glm::max(hi, objects.position[ball]);
  }
  // The swing moves the ball across a wide arc in front of the character, at head height
  // and below.
  EXPECT_GT(hi.x - lo.x, 20.0);
  EXPECT_GT(hi.y - lo.y, 8.0);
  EXPECT_GT(lo.z, 5.0);
}

TEST(DemoScenes, StickSwingKeepsTheHeadFixedOnTheTorso) {
  const Clip clip = load_clip("stick-swing.amc", "stick-ball.environment");
  for (const char* bone : {"lowerneck", "upperneck", "head"}) {
    const BoneChannels& ch = clip.skeleton.channels(clip.skeleton.find(bone));
    for (int f = 0; f < clip.motion.frame_count(); ++f)
      for (int k = 0; k < ch.count; ++k)
        ASSERT_EQ(clip.motion.frame(f)[ch.first + k], 0.0) << bone << " frame " << f + 1;
  }
}

TEST(DemoScenes, BeeFliesMostlyInFrontOfTheFaceAndSometimesBehind) {
  const Clip clip = load_clip("still.amc", "bee.environment");
  const int bee = object_index(clip.track, "bee");
  ASSERT_EQ(bee, 0);
  const int head = clip.skeleton.find("head");
  Pose pose;
  pose.resize(clip.skeleton.bone_count());
  int in_front = 0, behind = 0, outside_fov = 0;
  double fastest = 0.0;
  for (int f = 0; f < clip.motion.frame_count(); ++f) {
    compute_pose(clip.skeleton, clip.motion.frame(f), clip.motion.angle_scale(), pose);
    const EnvironmentFrame objects = clip.track.frame(f);
    ASSERT_TRUE(objects.present[bee]) << f;
    // Every axis of the demo skeleton is zero: the head's local +Z is its forward axis.
    const glm::dvec3 forward = pose.rotation[head] * glm::dvec3(0.0, 0.0, 1.0);
    const glm::dvec3 up = pose.rotation[head] * glm::dvec3(0.0, 1.0, 0.0);
    const glm::dvec3 to_bee = objects.position[bee] - 0.5 * (pose.start[head] + pose.end[head]);
    const double ahead = glm::dot(to_bee, forward);
    (ahead > 0.0 ? in_front : behind) += 1;
    // Outside the default horizontal field of view of +-100 degrees about the forward axis.
    const glm::dvec3 flat = to_bee - glm::dot(to_bee, up) * up;
    const double azimuth = std::acos(glm::dot(glm::normalize(flat), forward)) * 180.0 / M_PI;
    if (azimuth > 100.0) ++outside_fov;
    fastest = std::max(fastest, glm::length(objects.velocity[bee]));
  }
  const int frames = clip.motion.frame_count();
  EXPECT_GT(in_front, frames * 6 / 10);
  EXPECT_GT(behind, 0);
  EXPECT_GT(outside_fov, frames / 10);  // long enough for the idle state to show
  // A bee's pace, not a jump: under 3 m/s (53 units/s) everywhere.
  EXPECT_GT(fastest, 5.0);
  EXPECT_LT(fastest, 53.0);
}

// The lines of a .scene file: `character` entries and the environment path.
struct SceneFile {
  struct Character {
    std::string name, asf, amc;
    double x, y, z, heading;
  };
  std::vector<Character> characters;
  std::vector<std::string> environments;
};

SceneFile read_scene(const std::string& path) {
  Expected<std::string> text = read_file(path);
  EXPECT_TRUE(text.ok()) << path;
  SceneFile scene;
  std::istringstream lines(text.ok() ? *text : std::string());
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword) || keyword[0] == '#') continue;
    if (keyword == "character") {
      SceneFile::Character c;
      EXPECT_TRUE(words >> c.name >> c.asf >> c.amc >> c.x >> c.y >> c.z >> c.heading) << line;
      scene.characters.push_back(c);
    } else {
      EXPECT_EQ(keyword, "environment") << line;
      std::string env;
      EXPECT_TRUE(words >> env) << line;
      scene.environments.push_back(env);
    }
    std::string extra;
    EXPECT_FALSE(words >> extra) << line;
  }
  return scene;
}

// Loads every file a scene names (paths relative to the scene file) and returns its track.
EnvironmentTrack load_scene(const SceneFile& scene, int expected_frames) {
  for (const SceneFile::Character& c : scene.characters) {
    Expected<Skeleton> skeleton = load_asf(kDemoDir + "/" + c.asf);
    EXPECT_TRUE(skeleton.ok()) << c.asf;
    if (!skeleton.ok()) continue;
    Expected<Motion> motion = load_amc(kDemoDir + "/" + c.amc, *skeleton);
    EXPECT_TRUE(motion.ok()) << c.amc;
    if (motion.ok()) {
      EXPECT_EQ(motion->frame_count(), expected_frames) << c.amc;
    }
  }
  EXPECT_EQ(scene.environments.size(), 1u);
  Expected<Environment> env = load_environment(kDemoDir + "/" + scene.environments.at(0));
  EXPECT_TRUE(env.ok()) << env.error().str();
  std::vector<int> numbers(expected_frames);
  for (int f = 0; f < expected_frames; ++f) numbers[f] = f + 1;
  return sample_environment(*env, numbers, kFps);
}

TEST(DemoScenes, RollingSpheresPassARowOfCharactersOnTheGround) {
  const SceneFile scene = read_scene(kDemoDir + "/rolling-spheres.scene");
  ASSERT_GE(scene.characters.size(), 4u);
  ASSERT_LE(scene.characters.size(), 6u);
  const EnvironmentTrack track = load_scene(scene, 720);
  ASSERT_GE(track.object_count, 3);
  for (int o = 0; o < track.object_count; ++o) {
    bool passed_in_front = false;
    for (int f = 0; f < track.frame_count; ++f) {
      const size_t at = static_cast<size_t>(f) * track.object_count + o;
      if (!track.present[at]) continue;
      // Rolling on the ground: the centre one radius above it.
      ASSERT_NEAR(track.position[at].y, track.radius[at], 1e-3) << track.names[o];
      // In front of the row (the characters stand near z = 0 and face +Z).
      if (track.position[at].z > 10.0 && std::abs(track.position[at].x) < 60.0)
        passed_in_front = true;
    }
    EXPECT_TRUE(passed_in_front) << track.names[o];
  }
}

TEST(DemoScenes, StreetHasSixteenCharactersOnTheSidewalksAndACarCrossing) {
  const SceneFile scene = read_scene(kDemoDir + "/street.scene");
  ASSERT_EQ(scene.characters.size(), 16u);
  for (const SceneFile::Character& c : scene.characters) {
    // On a corner's sidewalk, outside both 110-unit roads through the origin.
    EXPECT_GT(std::abs(c.x), 60.0) << c.name;
    EXPECT_GT(std::abs(c.z), 60.0) << c.name;
    EXPECT_EQ(c.y, 0.0) << c.name;
  }
  const EnvironmentTrack track = load_scene(scene, 720);
  const int car = object_index(track, "car");
  ASSERT_GE(car, 0);
  const glm::dvec3 first = track.position[car];
  const glm::dvec3 last =
      track.position[static_cast<size_t>(track.frame_count - 1) * track.object_count + car];
  EXPECT_LT(first.x, -300.0);  // starts out of the crossing, ends beyond it
  EXPECT_GT(last.x, 300.0);
  EXPECT_LT(std::abs(first.z), 55.0);  // on the road
  EXPECT_GE(track.radius[car], 15.0);  // large
}

}  // namespace
}  // namespace glance
