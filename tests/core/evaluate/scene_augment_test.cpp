// Gaze for every character of a scene: the environment moved into each character's own space,
// characters as each other's targets (never their own), results in world coordinates, the
// batch equal to the per-frame form and, for a character at the origin, to augment_motion().

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include <glm/geometric.hpp>

#include "core/evaluate/augment.h"
#include "core/evaluate/gaze_evaluator.h"
#include "core/io/environment_track.h"
#include "core/scene/scene_environment.h"
#include "core/scene/scene_loader.h"
#include "core/util/parallel_for.h"
#include "tests/core/evaluate/scene_test_support.h"

namespace glance {
namespace {

constexpr double kDeg = M_PI / 180.0;

void expect_vec(const glm::dvec3& got, const glm::dvec3& want, double tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

TEST(GazeEvaluator, ObjectStraightAheadOfATurnedCharacterNeedsNoTurn) {
  // Heading 90: the character faces world +X. The ball sits 10 units straight ahead of its
  // eyes, placed in the world as offset + Ry(90) * (eye midpoint + (0, 0, 10)).
  Scene scene = test::neutral_scene({{"solo", {10.0, 0.0, 20.0}, 90.0}});
  auto head = build_head_frame(scene.characters[0].skeleton, GazeParams{});
  ASSERT_TRUE(head);
  const glm::dvec3 mid = test::local_eye_mid(scene.characters[0], *head, 0);
  ASSERT_NEAR(mid.x, 0.0, 1e-12);  // the demo character is symmetric
  const glm::dvec3 ball = scene.characters[0].placement.to_world(mid + glm::dvec3(0, 0, 10));
  expect_vec(ball, {10.0 + mid.z + 10.0, mid.y, 20.0}, 1e-12);  // by hand: ahead is +X
  scene.environment.objects.push_back(test::still_object("ball", ball, 1.0, 3));

  test::configure(scene, GazeParams{});
  auto gaze = GazeEvaluator::create(scene);
  ASSERT_TRUE(gaze) << gaze.error().str();
  gaze->reset();
  gaze->evaluate(0);
  const GazeFrame& g = gaze->gaze(0);
  ASSERT_EQ(g.state, GazeState::fixated);
  ASSERT_EQ(g.target, 0);
  EXPECT_EQ(gaze->target_names(0), std::vector<std::string>{"ball"});
  EXPECT_NEAR(g.head_yaw, 0.0, 1e-9);
  EXPECT_NEAR(g.head_pitch, 0.0, 1e-9);
  // The eyes converge on the ball: each sits 0.35 head lengths beside the midpoint.
  const double converge = std::atan2(0.35 * head->length, 10.0);
  EXPECT_NEAR(g.eye_yaw[0], -converge, 1e-9);  // the left eye turns right
  EXPECT_NEAR(g.eye_yaw[1], converge, 1e-9);
  EXPECT_NEAR(g.eye_pitch[0], 0.0, 1e-9);
  // Results are world coordinates: the fixation is the ball, the eyes beside the midpoint
  // along the character's left (world -Z), looking along +X.
  expect_vec(g.fix, ball, 1e-9);
  expect_vec(g.eye_centre[0], {10.0 + mid.z, mid.y, 20.0 - 0.35 * head->length}, 1e-9);
  expect_vec(g.eye_centre[1], {10.0 + mid.z, mid.y, 20.0 + 0.35 * head->length}, 1e-9);
  expect_vec(g.eye_dir[0], glm::normalize(ball - g.eye_centre[0]), 1e-9);
  // The target track is the ball in the character's own space.
  expect_vec(gaze->targets(0).position[0], mid + glm::dvec3(0, 0, 10), 1e-12);
}

TEST(GazeEvaluator, ObjectAlongWorldZIsOnTheRightOfACharacterFacingX) {
  // The same character; the ball 10 units from its eyes along world +Z, which is its right.
  Scene scene = test::neutral_scene({{"solo", {10.0, 0.0, 20.0}, 90.0}});
  auto head = build_head_frame(scene.characters[0].skeleton, GazeParams{});
  const glm::dvec3 eyes =
      scene.characters[0].placement.to_world(test::local_eye_mid(scene.characters[0], *head, 0));
  scene.environment.objects.push_back(
      test::still_object("ball", eyes + glm::dvec3(0, 0, 10), 1.0, 3));
  test::configure(scene, GazeParams{});
  auto gaze = GazeEvaluator::create(scene);
  ASSERT_TRUE(gaze) << gaze.error().str();
  gaze->evaluate(0);
  const GazeFrame& g = gaze->gaze(0);
  ASSERT_EQ(g.target, 0);
  // Half (k = 0.5) of a 90-degree turn to the right, less the eyes' parallax.
  EXPECT_LT(g.head_yaw, -40.0 * kDeg);
  EXPECT_GT(g.head_yaw, -50.0 * kDeg);
}

TEST(GazeEvaluator, CharactersLookAtEachOtherAndNeverAtThemselves) {
  // a faces +Z toward b (60 ahead, facing back); c stands 60 behind a, facing a's back.
  Scene scene = test::neutral_scene(
      {{"a", {0.0, 0.0, 0.0}, 0.0}, {"b", {0.0, 0.0, 60.0}, 180.0}, {"c", {0.0, 0.0, -60.0}, 0.0}});
  test::configure(scene, GazeParams{});
  auto gaze = GazeEvaluator::create(scene);
  ASSERT_TRUE(gaze) << gaze.error().str();
  EXPECT_EQ(gaze->target_names(0), (std::vector<std::string>{"b", "c"}));
  EXPECT_EQ(gaze->target_names(1), (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(gaze->target_names(2), (std::vector<std::string>{"a", "b"}));
  const HeadFrame& head = gaze->head(0);
  const glm::dvec3 mid = test::local_eye_mid(scene.characters[0], head, 0);
  gaze->reset();
  for (int f = 0; f < gaze->frame_count(); ++f) {
    gaze->evaluate(f);
    // a sees b (c is behind it), b sees a nearer than c, c sees a nearer than b.
    EXPECT_EQ(gaze->gaze(0).target, 0) << "a";
    EXPECT_EQ(gaze->gaze(1).target, 0) << "b";
    EXPECT_EQ(gaze->gaze(2).target, 0) << "c";
    // b's eyes by hand: Ry(180) (x, y, z) = (-x, y, -z), moved 60 along +Z.
    expect_vec(gaze->gaze(0).fix, {-mid.x, mid.y, 60.0 - mid.z}, 1e-9);
    expect_vec(gaze->gaze(1).fix, mid, 1e-9);
    expect_vec(gaze->gaze(2).fix, mid, 1e-9);
    EXPECT_NEAR(gaze->gaze(0).head_yaw, 0.0, 1e-9);
    EXPECT_NEAR(gaze->gaze(0).head_pitch, 0.0, 1e-9);
    // A character target: a sphere of one head length, present, still; b in a's space is b's
    // eye midpoint by hand (a stands at the origin with heading 0).
    const EnvironmentFrame& t = gaze->targets(0);
    EXPECT_EQ(t.count, 2);
    EXPECT_EQ(t.radius[0], head.length);
    EXPECT_EQ(t.present[0], 1);
    expect_vec(t.position[0], {-mid.x, mid.y, 60.0 - mid.z}, 1e-9);
    expect_vec(t.velocity[0], glm::dvec3(0.0), 1e-12);
  }

  // Switched off, nobody has anything to look at.
  test::configure(scene, GazeParams{}, SceneOptions{false});
  auto off = GazeEvaluator::create(scene);
  ASSERT_TRUE(off) << off.error().str();
  off->evaluate(0);
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(off->target_names(c).empty());
    EXPECT_EQ(off->targets(c).count, 0);
    EXPECT_EQ(off->gaze(c).state, GazeState::idle);
  }
}

TEST(GazeEvaluator, AShorterClipHoldsItsLastFrame) {
  Scene scene = test::neutral_scene({{"short", {0, 0, 0}, 0.0, 4}, {"long", {0, 0, 50}, 180, 9}});
  test::configure(scene, GazeParams{});
  auto gaze = GazeEvaluator::create(scene);
  ASSERT_TRUE(gaze) << gaze.error().str();
  EXPECT_EQ(gaze->frame_count(), 9);
  EXPECT_EQ(gaze->clip_frame(0, 2), 2);
  EXPECT_EQ(gaze->clip_frame(0, 7), 3);
  EXPECT_EQ(gaze->clip_frame(1, 7), 7);
  gaze->reset();
  for (int f = 0; f < 9; ++f) gaze->evaluate(f);
  EXPECT_EQ(gaze->gaze(0).target, 0);  // still looking at "long"
  const std::vector<std::string> want{"long"};
  EXPECT_EQ(gaze->target_names(0), want);
}

TEST(GazeEvaluator, BadSetupsFailNamingTheCharacter) {
  Scene scene = test::neutral_scene({{"a", {0, 0, 0}, 0.0}, {"b", {0, 0, 50}, 180}});
  GazeParams bad;
  bad.k = 2.0;
  test::configure(scene, std::vector<GazeParams>{GazeParams{}, bad});
  auto g = GazeEvaluator::create(scene);
  ASSERT_FALSE(g);
  EXPECT_EQ(g.error().str(), "mem.scene:2: character 'b': --k must lie in [0, 1]");
  scene.characters[0].motion = Motion{};
  scene.characters[0].motion.channel_count = scene.characters[0].skeleton.channel_count();
  test::configure(scene, GazeParams{});
  auto empty = GazeEvaluator::create(scene);
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.error().str(), "mem.scene:1: character 'a': its clip has no frames");
  auto batch = augment_scene(test::configured(scene, GazeParams{}));
  EXPECT_FALSE(batch);
}

TEST(GazeEvaluator, PerCharacterParametersReachEachModel) {
  Scene scene = test::neutral_scene({{"a", {0, 0, 0}, 0.0}, {"b", {30, 0, 30}, -90}});
  GazeParams still;
  still.k = 0.0;  // b's head does not turn
  auto out = augment_scene(test::configured(scene, std::vector<GazeParams>{GazeParams{}, still}));
  ASSERT_TRUE(out) << out.error().str();
  // a sees b 45 degrees to its left and turns half way; b sees a 45 degrees to its right.
  EXPECT_EQ((*out)[0].track.target[0], 0);
  EXPECT_GT((*out)[0].track.head_yaw[0], 20.0 * kDeg);
  EXPECT_EQ((*out)[1].track.target[0], 0);
  EXPECT_EQ((*out)[1].track.head_yaw[0], 0.0);
  EXPECT_LT((*out)[1].track.eye_yaw[0][0], -40.0 * kDeg);
}

// Every demo scene: the batch equals the per-frame form, and no character looks at itself.
// The flag: whether the characters look at each other at times (thesis Fig. 3.6 street: yes;
// Fig. 3.5 rolling spheres: the spheres always win).
class DemoSceneEvaluator : public ::testing::TestWithParam<std::pair<const char*, bool>> {};

TEST_P(DemoSceneEvaluator, BatchEqualsPerFrameAndNobodyLooksAtThemselves) {
  auto scene = load_scene_file(test::demo_dir() + "/" + GetParam().first);
  ASSERT_TRUE(scene) << scene.error().str();
  auto batch = augment_scene(test::configured(*scene, GazeParams{}));
  ASSERT_TRUE(batch) << batch.error().str();
  test::configure(*scene, GazeParams{});
  auto gaze = GazeEvaluator::create(*scene);
  ASSERT_TRUE(gaze);
  gaze->reset();
  const int count = gaze->character_count();
  int character_targets = 0;
  for (int f = 0; f < gaze->frame_count(); ++f) {
    gaze->evaluate(f);
    for (int c = 0; c < count; ++c) {
      const SceneCharacterGaze& r = (*batch)[c];
      const GazeFrame g = r.track.get(f);
      const GazeFrame& s = gaze->gaze(c);
      ASSERT_EQ(g.target, s.target) << c << " " << f;
      ASSERT_EQ(g.fix, s.fix);
      ASSERT_EQ(g.head_yaw, s.head_yaw);
      ASSERT_EQ(g.eye_dir[1], s.eye_dir[1]);
      const int n = r.motion.channel_count;
      for (int k = 0; k < n; ++k) ASSERT_EQ(r.motion.frame(f)[k], gaze->channels(c)[k]);
      if (g.target >= 0) {
        const std::string& name = r.target_names[g.target];
        ASSERT_NE(name, r.name);
        character_targets += scene->find(name) >= 0;
      }
    }
  }
  if (GetParam().second) {
    EXPECT_GT(character_targets, 100);
  } else {
    EXPECT_EQ(character_targets, 0);
  }
  // Only the head's channels change.
  for (int c = 0; c < count; ++c) {
    const SceneCharacter& sc = scene->characters[c];
    const Motion& m = (*batch)[c].motion;
    const BoneChannels& head = sc.skeleton.channels(gaze->head(c).bone);
    int changed = 0;
    for (int f = 0; f < m.frame_count(); ++f)
      for (int k = 0; k < m.channel_count; ++k) {
        const bool is_head = k >= head.first && k < head.first + head.count;
        if (!is_head) {
          ASSERT_EQ(m.frame(f)[k], sc.motion.frame(f)[k]);
        }
        changed += m.frame(f)[k] != sc.motion.frame(f)[k];
      }
    EXPECT_GT(changed, 0) << sc.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Demo, DemoSceneEvaluator,
                         ::testing::Values(std::make_pair("rolling-spheres.scene", false),
                                           std::make_pair("street.scene", true)));

TEST(SceneAugment, CharacterAtTheOriginEqualsTheSingleClipAugment) {
  // cleo stands at (0, 0, 0) with heading 0: without character targets her scene run is the
  // single-clip augment_motion() on the same environment, bit for bit.
  auto scene = load_scene_file(test::demo_dir() + "/rolling-spheres.scene");
  ASSERT_TRUE(scene) << scene.error().str();
  const int cleo = scene->find("cleo");
  ASSERT_GE(cleo, 0);
  auto out = augment_scene(test::configured(*scene, GazeParams{}, SceneOptions{false}));
  ASSERT_TRUE(out) << out.error().str();
  Motion m = scene->characters[cleo].motion;
  const EnvironmentTrack objects = sample_environment(scene->environment, m.frame_numbers, 120.0);
  auto single = augment_motion(scene->characters[cleo].skeleton, objects, GazeParams{}, m);
  ASSERT_TRUE(single);
  EXPECT_EQ((*out)[cleo].motion.values, m.values);
  EXPECT_EQ((*out)[cleo].track.target, single->target);
  EXPECT_EQ((*out)[cleo].track.fix, single->fix);
  EXPECT_EQ((*out)[cleo].track.eye_dir[0], single->eye_dir[0]);
  EXPECT_EQ((*out)[cleo].target_names, objects.names);

  // dev (25, 0, -3), heading 12: the single-clip run on the environment moved into dev's
  // space gives the same head; its positions are dev's world ones moved back.
  const int dev = scene->find("dev");
  const ScenePlacement& place = scene->characters[dev].placement;
  Motion md = scene->characters[dev].motion;
  const EnvironmentTrack local = environment_in_character_space(
      sample_environment(scene->environment, md.frame_numbers, 120.0), place);
  auto single_dev = augment_motion(scene->characters[dev].skeleton, local, GazeParams{}, md);
  ASSERT_TRUE(single_dev);
  EXPECT_EQ((*out)[dev].motion.values, md.values);
  EXPECT_EQ((*out)[dev].track.target, single_dev->target);
  int fixated = 0;
  for (int f = 0; f < md.frame_count(); ++f) {
    expect_vec(place.to_local((*out)[dev].track.fix[f]), single_dev->fix[f], 1e-9);
    expect_vec(place.to_local((*out)[dev].track.eye_centre[1][f]), single_dev->eye_centre[1][f],
               1e-9);
    fixated += single_dev->target[f] >= 0;
  }
  EXPECT_GT(fixated, 100);
}

TEST(SceneAugment, SameInputsSameResults) {
  auto scene = load_scene_file(test::demo_dir() + "/street.scene");
  ASSERT_TRUE(scene) << scene.error().str();
  auto a = augment_scene(test::configured(*scene, GazeParams{}));
  auto b = augment_scene(test::configured(*scene, GazeParams{}));
  ASSERT_TRUE(a && b);
  for (size_t c = 0; c < a->size(); ++c) {
    EXPECT_EQ((*a)[c].motion.values, (*b)[c].motion.values);
    EXPECT_EQ((*a)[c].track.eye_dir[0], (*b)[c].track.eye_dir[0]);
  }
  // The in-place batch writes the same into the scene's own motions.
  Scene copy = *scene;
  auto in_place = augment_scene_in_place((test::configure(copy, GazeParams{}), copy));
  ASSERT_TRUE(in_place) << in_place.error().str();
  for (size_t c = 0; c < a->size(); ++c) {
    EXPECT_EQ(copy.characters[c].motion.values, (*a)[c].motion.values);
    EXPECT_NE(copy.characters[c].motion.values, scene->characters[c].motion.values);
    EXPECT_EQ((*in_place)[c].track.target, (*a)[c].track.target);
    EXPECT_EQ((*in_place)[c].track.fix, (*a)[c].track.fix);
    EXPECT_EQ((*in_place)[c].target_names, (*a)[c].target_names);
  }
}

TEST(SceneAugment, CharactersSideBySideGiveTheBitsOfOneAtATime) {
  // The characters run on several cores at once; each must come out as it does when they run
  // one after the other on one thread (no state shared between them, none read half-written).
  auto scene = load_scene_file(test::demo_dir() + "/street.scene");
  ASSERT_TRUE(scene) << scene.error().str();
  GazeParams natural;
  natural.model = GazeModel::natural;
  Scene alone = *scene, side_by_side = *scene;
  test::configure(alone, natural);
  test::configure(side_by_side, natural);
  Expected<std::vector<CharacterGaze>> one{std::vector<CharacterGaze>{}}, many = one;
  {
    const ParallelForCap one_thread(1);
    one = augment_scene_in_place(alone);
  }
  {
    const ParallelForCap four_threads(4);
    many = augment_scene_in_place(side_by_side);
  }
  ASSERT_TRUE(one && many);
  ASSERT_EQ(one->size(), 16u);
  for (std::size_t c = 0; c < one->size(); ++c) {
    SCOPED_TRACE(alone.characters[c].name);
    EXPECT_EQ(side_by_side.characters[c].motion.values, alone.characters[c].motion.values);
    EXPECT_NE(side_by_side.characters[c].motion.values, scene->characters[c].motion.values);
    EXPECT_EQ((*many)[c].track.target, (*one)[c].track.target);
    EXPECT_EQ((*many)[c].track.fix, (*one)[c].track.fix);
    EXPECT_EQ((*many)[c].track.eye_dir[1], (*one)[c].track.eye_dir[1]);
  }
}

}  // namespace
}  // namespace glance
