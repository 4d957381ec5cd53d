// Multi-character scenes: every character's view equals augment_scene()'s result.

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/evaluate/augment.h"
#include "core/scene/scene_loader.h"
#include "tests/ui/scene/evaluate_support.h"
#include "tests/ui/scene/scene_test_paths.h"
#include "ui/scene/framing.h"
#include "ui/scene/scene_draw.h"

namespace glance::scene {
namespace {

TEST(SceneEvaluator, EveryCharacterShowsWhatAugmentSceneComputes) {
  auto s = load_scene(SceneFiles{"", "", "", test::demo("rolling-spheres.scene")});
  ASSERT_TRUE(s) << s.error().str();
  ASSERT_TRUE(s->is_multi());
  const int characters = static_cast<int>(s->characters.size());
  ASSERT_EQ(characters, 5);
  EXPECT_EQ(s->frame_count(), s->frame_count());
  EXPECT_EQ(s->objects.frame_count, s->frame_count());

  // Both models; the natural one carries state, so the forward jumps (2 -> 200 -> 450) and
  // the backward one (-> 10) must step or replay it to agree with the batch run.
  for (GazeModel model : {GazeModel::thesis, GazeModel::natural}) {
    GazeParams params;
    params.model = model;
    test::ViewEvaluator evaluator;
    evaluator.prepare(*s, params);
    ASSERT_EQ(evaluator.gaze_error(), "");
    auto batch = augment_scene(test::configured(*s, params));
    ASSERT_TRUE(batch) << batch.error().str();

    std::vector<FrameView> views;
    int fixated = 0;
    for (int f : {0, 1, 2, 200, 450, 10}) {
      evaluator.evaluate(*s, f, views);
      ASSERT_EQ(static_cast<int>(views.size()), characters);
      for (int c = 0; c < characters; ++c) {
        const SceneCharacter& ch = s->characters[static_cast<size_t>(c)];
        const GazeFrame g = (*batch)[static_cast<size_t>(c)].track.get(f);
        const FrameView& v = views[static_cast<size_t>(c)];
        ASSERT_EQ(v.gaze.fixated, g.state == GazeState::fixated) << f << " " << c;
        fixated += v.gaze.fixated;
        EXPECT_EQ(v.gaze.fixation, g.fix);
        EXPECT_EQ(v.gaze.eye_center[1], g.eye_centre[1]);
        // The drawn pose is the gazed clip's forward kinematics, placed in the world.
        Pose expect;
        expect.resize(ch.skeleton.bone_count());
        const Motion& m = (*batch)[static_cast<size_t>(c)].motion;
        compute_pose(ch.skeleton, m.frame(f), m.angle_scale(), expect);
        for (int b = 0; b < ch.skeleton.bone_count(); ++b)
          EXPECT_NEAR(glm::distance(v.pose.end[b], ch.placement.to_world(expect.end[b])), 0.0,
                      1e-9);
      }
      // The scene's objects are drawn once, with the first view.
      const EnvironmentFrame env = s->objects.frame(f);
      size_t present = 0;
      for (int o = 0; o < env.count; ++o) present += env.present[o];
      EXPECT_EQ(views[0].objects.size(), present);
      EXPECT_TRUE(views[1].objects.empty());
    }
    EXPECT_GT(fixated, 0);
  }
}

TEST(SceneEvaluator, CharactersStandWhereTheSceneFilePlacesThem) {
  auto s = load_scene(SceneFiles{"", "", "", test::demo("rolling-spheres.scene")});
  ASSERT_TRUE(s) << s.error().str();
  test::ViewEvaluator evaluator;
  evaluator.prepare(*s, GazeParams{});
  std::vector<FrameView> views;
  evaluator.evaluate(*s, 0, views);
  // ana at x = -50 and eli at x = +50 (rolling-spheres.scene): their roots 100 units apart.
  EXPECT_NEAR(views[4].pose.start[0].x - views[0].pose.start[0].x, 100.0, 1.0);
  DrawScale scale = draw_scale(*s);
  render::DrawList list;
  Layers layers;
  begin_draw_list(*s, scale, layers, list);
  for (const FrameView& v : views)
    append_frame(*s, v, scale, layers, 100, 60, glm::dvec3(0.0), list);
  EXPECT_EQ(list.eyes.size(), 10u);  // two per character
}

}  // namespace
}  // namespace glance::scene
