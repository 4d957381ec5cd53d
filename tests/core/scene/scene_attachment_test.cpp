// Objects carried by bones: on real clips, every frame of an attached object is the carrying
// bone's end plus its offset in the bone's posed axis frame R·C (forward kinematics of the
// captured motion, placed into the world in a scene), its velocity comes from that path, a
// range limits the frames it exists on, and a bone the scene lacks fails the load with
// file:line.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/io/file_io.h"
#include "core/kinematics/pose.h"
#include "core/scene/scene_environment.h"
#include "core/scene/scene_loader.h"
#include "tests/core/support/shared_data.h"
#include "tests/core/support/temp_files.h"

namespace glance {
namespace {

namespace fs = std::filesystem;

// The relative tolerance of positions against forward kinematics computed here.
constexpr double kRelative = 1e-9;

const std::string kWalkAsf = test::shared_path("mocap/07-walk.asf");
const std::string kWalkAmc = test::shared_path("mocap/07_05-walk.amc");
const std::string kRunAsf = test::shared_path("mocap/09-run.asf");
const std::string kRunAmc = test::shared_path("mocap/09_06-run.amc");

// |got - want| within kRelative of |want| (and of 1 near the origin).
::testing::AssertionResult near_rel(const glm::dvec3& got, const glm::dvec3& want,
                                    double scale = 0.0) {
  const double tol = kRelative * std::max({glm::length(want), scale, 1.0});
  if (glm::length(got - want) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "(" << got.x << ", " << got.y << ", " << got.z << ") vs (" << want.x << ", " << want.y
         << ", " << want.z << "), off by " << glm::length(got - want);
}

int object_index(const Scene& scene, const std::string& name) {
  for (int o = 0; o < scene.objects.object_count; ++o)
    if (scene.objects.names[o] == name) return o;
  return -1;
}

// Every scene frame of character `c`'s bone `bone` carrying `offset`, computed here: the bone's
// end plus W·offset at clip frame min(s, last), through the character's placement.
std::vector<glm::dvec3> expected_path(const Scene& scene, int c, const std::string& bone,
                                      const glm::dvec3& offset) {
  const SceneCharacter& who = scene.characters[c];
  const int b = who.skeleton.find(bone);
  EXPECT_GE(b, 0) << bone;
  Pose pose;
  pose.resize(who.skeleton.bone_count());
  std::vector<glm::dvec3> path;
  for (int s = 0; s < scene.frame_count(); ++s) {
    const int f = std::min(s, who.motion.frame_count() - 1);
    compute_pose(who.skeleton, who.motion.frame(f), who.motion.angle_scale(), pose);
    path.push_back(who.placement.to_world(pose.frame[b] * offset + pose.end[b]));
  }
  return path;
}

// Checks the row of object `name`: present exactly on the scene frames whose AMC number lies in
// [first, last], there at `want` with radius `radius`, and its velocity the path's central
// difference inside the present frames (one-sided at their ends) at the scene's frame rate.
void expect_row(const Scene& scene, const std::string& name, const std::vector<glm::dvec3>& want,
                double radius, int first, int last) {
  const int o = object_index(scene, name);
  ASSERT_GE(o, 0) << name;
  const std::vector<int> numbers = scene.frame_numbers();
  const int n = scene.frame_count();
  int present = 0;
  for (int s = 0; s < n; ++s) {
    const EnvironmentFrame row = scene.objects.frame(s);
    const bool inside = numbers[s] >= first && numbers[s] <= last;
    ASSERT_EQ(row.present[o], inside ? 1 : 0) << name << " frame " << numbers[s];
    if (!inside) continue;
    ++present;
    ASSERT_TRUE(near_rel(row.position[o], want[s])) << name << " frame " << numbers[s];
    ASSERT_EQ(row.radius[o], radius);
    const bool prev = s > 0 && numbers[s - 1] >= first;
    const bool next = s + 1 < n && numbers[s + 1] <= last;
    const int a = prev ? s - 1 : s, b = next ? s + 1 : s;
    const glm::dvec3 v = (want[b] - want[a]) * (scene.fps / double(numbers[b] - numbers[a]));
    // A difference of positions: its rounding scales with the positions, not the velocity.
    ASSERT_TRUE(near_rel(row.velocity[o], v, glm::length(want[s]) * scene.fps))
        << name << " velocity, frame " << numbers[s];
  }
  EXPECT_GT(present, 1) << name;
}

// A fresh folder of its own for the running test (ctest runs tests side by side).
fs::path test_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return test::fresh_dir(std::string("attach_") + info->test_suite_name() + "_" + info->name() +
                         "_" + tag);
}

// An environment file `text` in a fresh folder named after the test and `tag`.
std::string write_env(const std::string& tag, const std::string& text) {
  const fs::path dir = test_dir(tag);
  const std::string path = (dir / "objects.environment").string();
  EXPECT_TRUE(write_file_atomic(path, text));
  return path;
}

TEST(SceneAttachment, ObjectOnABoneOfAClipFollowsForwardKinematics) {
  const std::string env = write_env("clip",
                                    "# carried by the walker\n"
                                    "attach orb lhand 1.5 -2 0.75 0.8\n"
                                    "1 post 30 22 0 2\n"
                                    "attach cup 07_05-walk/rhand 0 0.5 -1 0.25 100 200\n"
                                    "517 post 30 22 0 2\n"
                                    "attach pin root 0 0 3 0.1\n");
  auto scene = load_scene(SceneFiles{kWalkAsf, kWalkAmc, env});
  ASSERT_TRUE(scene) << scene.error().str();
  ASSERT_EQ(scene->frame_count(), 517);
  const Skeleton& s = scene->characters[0].skeleton;
  // lhand's axis frame is not the identity: an offset in R alone would land elsewhere.
  ASSERT_FALSE(s.axis_is_identity(s.find("lhand")));
  ASSERT_FALSE(s.axis_is_identity(s.find("rhand")));
  expect_row(*scene, "orb", expected_path(*scene, 0, "lhand", {1.5, -2.0, 0.75}), 0.8, 1, 517);
  expect_row(*scene, "cup", expected_path(*scene, 0, "rhand", {0.0, 0.5, -1.0}), 0.25, 100, 200);
  expect_row(*scene, "pin", expected_path(*scene, 0, "root", {0.0, 0.0, 3.0}), 0.1, 1, 517);
  // The keyed post is sampled as before.
  const int post = object_index(*scene, "post");
  EXPECT_EQ(scene->objects.frame(300).position[post], glm::dvec3(30.0, 22.0, 0.0));
  // The cup rides somewhere else than the orb, and moves: the test sees a real path.
  const auto orb = expected_path(*scene, 0, "lhand", {1.5, -2.0, 0.75});
  EXPECT_GT(glm::length(orb[400] - orb[0]), 20.0);
}

TEST(SceneAttachment, AttachedRowEqualsTheSamePathKeyedOnEveryFrame) {
  // The same path, keyed on every frame with the positions the attachment gives: the two rows
  // are the same bits (a keyed object's velocity comes from its positions the same way).
  const std::string carried = write_env("carried", "attach orb lhand 1.5 -2 0.75 0.8\n");
  auto scene = load_scene(SceneFiles{kWalkAsf, kWalkAmc, carried});
  ASSERT_TRUE(scene) << scene.error().str();
  std::string keys;
  char line[160];
  for (int s = 0; s < scene->frame_count(); ++s) {
    const glm::dvec3 p = scene->objects.frame(s).position[0];
    std::snprintf(line, sizeof line, "%d orb %.17g %.17g %.17g 0.8\n", scene->frame_numbers()[s],
                  p.x, p.y, p.z);
    keys += line;
  }
  auto keyed = load_scene(SceneFiles{kWalkAsf, kWalkAmc, write_env("keyed", keys)});
  ASSERT_TRUE(keyed) << keyed.error().str();
  EXPECT_TRUE(keyed->objects.position == scene->objects.position);
  EXPECT_TRUE(keyed->objects.velocity == scene->objects.velocity);
  EXPECT_TRUE(keyed->objects.present == scene->objects.present);
}

TEST(SceneAttachment, BonesOfAClipResolveAndUnknownOnesFailWithTheLine) {
  const std::string ok = write_env("resolve", "attach a lhand 0 0 0 1\n");
  auto scene = load_scene(SceneFiles{kWalkAsf, kWalkAmc, ok});
  ASSERT_TRUE(scene) << scene.error().str();
  const int lhand = scene->characters[0].skeleton.find("lhand");
  for (const char* name : {"lhand", "07_05-walk/lhand"}) {
    auto bone = resolve_attachment_bone(*scene, name);
    ASSERT_TRUE(bone) << bone.error().str();
    EXPECT_EQ(bone->character, 0);
    EXPECT_EQ(bone->bone, lhand);
  }
  EXPECT_EQ(attachment_bone_name(*scene, 0, lhand), "lhand");

  struct Bad {
    std::string text;
    int line;
    std::string message;
  };
  const Bad cases[] = {
      {"# x\n1 post 0 0 0 1\nattach a rhandx 0 0 0 1\n", 3,
       "unknown bone 'rhandx' (skeleton '" + kWalkAsf + "' has no such bone)"},
      {"attach a lhand 0 0 0 1\nattach b bob/rhand 0 0 0 1\n", 2,
       "unknown character 'bob' (the clip's character is '07_05-walk'"},
      {"attach a 07_05-walk/nose 0 0 0 1\n", 1, "unknown bone 'nose'"},
  };
  for (const Bad& c : cases) {
    const std::string env = write_env("bad", c.text);
    auto bad = load_scene(SceneFiles{kWalkAsf, kWalkAmc, env});
    ASSERT_FALSE(bad) << c.text;
    EXPECT_EQ(bad.error().file, env);
    EXPECT_EQ(bad.error().line, c.line) << c.text;
    EXPECT_EQ(bad.error().str().rfind(env + ":" + std::to_string(c.line) + ": " + c.message, 0), 0u)
        << bad.error().str();
  }
  // Without a skeleton nothing can carry the object: it loads, absent on every frame.
  auto alone = load_scene(SceneFiles{"", "", write_env("alone", "attach a rhandx 0 0 0 1\n")});
  ASSERT_TRUE(alone) << alone.error().str();
  EXPECT_EQ(alone->objects.object_count, 1);
  EXPECT_FALSE(resolve_attachment_bone(*alone, "rhandx"));
}

// Two placed characters of different clip lengths (07_05 walk, 517 frames; 09_06 run, 141)
// carrying things named <character>/<bone>, in a scene read from files.
class SceneAttachmentFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test_dir("scene"); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    EXPECT_TRUE(write_file_atomic(path, text));
    return path;
  }
  std::string scene_with(const std::string& environment) {
    write("objects.environment", environment);
    return write("two.scene",
                 "# a walker and a runner\n"
                 "character alice " +
                     kWalkAsf + " " + kWalkAmc +
                     " 100 0 -50 90\n"
                     "character bob " +
                     kRunAsf + " " + kRunAmc +
                     " -30 0 20 -35\n"
                     "environment objects.environment\n");
  }
  fs::path dir_;
};

TEST_F(SceneAttachmentFiles, CharacterBoneAttachmentIsPlacedIntoTheWorld) {
  const std::string path = scene_with(
      "attach ball bob/rhand 0.5 1 -2 1\n"
      "attach hat alice/head 0 3 0 0.5 50 120\n"
      "1 post 0 10 0 1\n"
      "517 post 0 10 0 1\n");
  auto scene = load_scene_file(path);
  ASSERT_TRUE(scene) << scene.error().str();
  ASSERT_EQ(scene->frame_count(), 517);
  ASSERT_EQ(scene->characters[1].motion.frame_count(), 141);
  ASSERT_FALSE(scene->characters[1].placement.identity);
  // bob's clip ends at frame 141: the ball then stays where his hand was.
  const auto ball = expected_path(*scene, 1, "rhand", {0.5, 1.0, -2.0});
  expect_row(*scene, "ball", ball, 1.0, 1, 517);
  EXPECT_EQ(scene->objects.frame(300).position[0], scene->objects.frame(140).position[0]);
  EXPECT_EQ(scene->objects.frame(300).velocity[0], glm::dvec3(0.0));
  expect_row(*scene, "hat", expected_path(*scene, 0, "head", {0.0, 3.0, 0.0}), 0.5, 50, 120);

  // The local point, placed: what attachment_position() gives, bit for bit what was sampled.
  auto bone = resolve_attachment_bone(*scene, "bob/rhand");
  ASSERT_TRUE(bone) << bone.error().str();
  EXPECT_EQ(bone->character, 1);
  EXPECT_EQ(attachment_bone_name(*scene, bone->character, bone->bone), "bob/rhand");
  for (int s : {0, 70, 140, 400}) {
    const glm::dvec3 world = attachment_position(*scene, *bone, {0.5, 1.0, -2.0}, s);
    EXPECT_EQ(world, scene->objects.frame(s).position[0]) << s;
    // attachment_offset() inverts it, for the ball and for any other world point.
    EXPECT_TRUE(near_rel(attachment_offset(*scene, *bone, world, s), {0.5, 1.0, -2.0}, 100.0));
    const glm::dvec3 q(12.0, 34.0, -56.0);
    EXPECT_TRUE(
        near_rel(attachment_position(*scene, *bone, attachment_offset(*scene, *bone, q, s), s), q));
  }
}

TEST_F(SceneAttachmentFiles, OneObjectResampledInPlaceEqualsAWholeSampling) {
  auto scene =
      load_scene_file(scene_with("1 post 0 10 0 1\n"
                                 "attach ball bob/rhand 0.5 1 -2 1\n"
                                 "9 post 5 10 0 1\n"));
  ASSERT_TRUE(scene) << scene.error().str();
  // Drag the ball to alice's head for a range, and move the post: resampled one at a time.
  EnvironmentAttachment& a = *scene->environment.objects[1].attachment;
  a.bone = "alice/head";
  a.offset = {1.0, 2.0, 3.0};
  a.ranged = true;
  a.first = 20;
  a.last = 30;
  scene->environment.objects[0].keys[1].position.x = -5.0;
  const std::size_t cells = scene->objects.position.size();
  sample_scene_object(*scene, 1);
  sample_scene_object(*scene, 0);
  EXPECT_EQ(scene->objects.position.size(), cells);
  Scene fresh = *scene;
  sample_scene_environment(fresh);
  EXPECT_TRUE(scene->objects.position == fresh.objects.position);
  EXPECT_TRUE(scene->objects.velocity == fresh.objects.velocity);
  EXPECT_TRUE(scene->objects.radius == fresh.objects.radius);
  EXPECT_TRUE(scene->objects.present == fresh.objects.present);
  expect_row(*scene, "ball", expected_path(*scene, 0, "head", {1.0, 2.0, 3.0}), 1.0, 20, 30);
  // An attachment that no longer resolves leaves its row absent.
  a.bone = "carol/head";
  sample_scene_object(*scene, 1);
  for (int s = 0; s < scene->frame_count(); ++s) ASSERT_EQ(scene->objects.frame(s).present[1], 0);
}

TEST_F(SceneAttachmentFiles, BadBonesFailWithTheSceneTheEnvironmentAndTheirLines) {
  const std::string env = (dir_ / "objects.environment").string();
  const std::string scene_file = (dir_ / "two.scene").string();
  const std::pair<std::string, std::string> cases[] = {
      {"attach ball rhand 0 0 0 1\n",
       env + ":1: expected <character>/<bone> in a scene's environment, got 'rhand'"},
      {"1 post 0 0 0 1\nattach ball carol/rhand 0 0 0 1\n",
       env + ":2: unknown character 'carol' (the scene has alice and bob)"},
      {"\n\nattach ball bob/rhandx 0 0 0 1\n",
       env + ":3: unknown bone 'rhandx' of character 'bob' (skeleton '" + kRunAsf +
           "' has no such bone)"},
  };
  for (const auto& [text, message] : cases) {
    auto scene = load_scene_file(scene_with(text));
    ASSERT_FALSE(scene) << text;
    EXPECT_EQ(scene.error().str(), scene_file + ":4: environment: " + message);
  }
}

}  // namespace
}  // namespace glance
