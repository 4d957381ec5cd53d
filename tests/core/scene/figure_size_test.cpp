// A skeleton's size at rest in its declared units, and the warning for one that no person's
// size matches (exports in metres would show it so), in the viewer's warnings and from
// glance-cli where it writes a metric export.

#include <gtest/gtest.h>

#include <string>

#include "core/scene/figure_size.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_warnings.h"
#include "tests/core/gaze/gaze_test_support.h"
#include "tests/core/support/cli_fixture.h"
#include "tests/core/support/shared_data.h"
#include "tests/ui/scene/scene_test_paths.h"

namespace glance {
namespace {

TEST(FigureSize, TheRestExtentIsTheLargestSideOfTheBonesBox) {
  // test_asf(): spine 2, neck 1 and head 1 straight up (4 in y), a clavicle of 1 to each side
  // (2 in x).
  const Skeleton s = test::make_skeleton(test::test_asf());
  EXPECT_EQ(rest_extent(s), 4.0);
  EXPECT_EQ(figure_size_warning(s, 0.5), "");  // 2 m
  EXPECT_EQ(figure_size_warning(s, 0.0254),
            "the skeleton measures 0.10 m across at rest at 0.0254 m per ASF length unit (its "
            "':units length', or --metres-per-unit): glTF and BVH exports show it at that size");
  EXPECT_NE(figure_size_warning(s, 0.074), "");  // 0.296 m: below 0.3
  EXPECT_EQ(figure_size_warning(s, 0.076), "");  // 0.304 m
  EXPECT_EQ(figure_size_warning(s, 1.0), "");    // 4 m
  EXPECT_NE(figure_size_warning(s, 1.01), "");
}

TEST(FigureSize, EveryRealSkeletonIsAPersonsSizeButTheOneInMillimetresUnderMetres) {
  for (const char* asf : {"07-walk.asf", "08.asf", "09-run.asf", "12-crlf.asf", "131-dance.asf",
                          "135-martialArts.asf"}) {
    auto scene = load_scene(SceneFiles{test::shared_path(std::string("mocap/") + asf), "", "", ""});
    ASSERT_TRUE(scene) << scene.error().str();
    EXPECT_TRUE(figure_size_warnings(*scene).empty()) << asf;
  }
  auto demo = load_scene(SceneFiles{test::demo_asf(), "", "", ""});
  ASSERT_TRUE(demo) << demo.error().str();
  EXPECT_TRUE(figure_size_warnings(*demo).empty());
  // nonCMU-tabs.asf declares 'length m' for millimetre lengths (its head bone is 123.9 long).
  const std::string asf = test::shared_path("mocap/nonCMU-tabs.asf");
  auto scene = load_scene(SceneFiles{asf, test::shared_path("mocap/nonCMU-tabs.amc"), "", ""});
  ASSERT_TRUE(scene) << scene.error().str();
  const std::vector<Error> w = scene_warnings(*scene);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].str(),
            asf +
                ": the skeleton measures 1582 m across at rest at 1 m per ASF length unit (its "
                "':units length', or --metres-per-unit): glTF and BVH exports show it at that "
                "size; its lengths look like millimetres (--metres-per-unit 0.001)");
}

class FigureSizeCli : public test::CliFixture {};

TEST_F(FigureSizeCli, SaidWhereAMetricExportTakesTheDeclaredUnit) {
  const std::string clip = "--asf " + test::shared_path("mocap/nonCMU-tabs.asf") + " --amc " +
                           test::shared_path("mocap/nonCMU-tabs.amc");
  ASSERT_EQ(run(clip + " --out-gltf " + path("a.glb")), 0) << err_;
  EXPECT_NE(err_.find("nonCMU-tabs.asf: warning: the skeleton measures 1582 m across"),
            std::string::npos)
      << err_;
  EXPECT_NE(err_.find("(--metres-per-unit 0.001)"), std::string::npos) << err_;
  ASSERT_EQ(run(clip + " --out-bvh " + path("a.bvh")), 0) << err_;
  EXPECT_NE(err_.find("warning: the skeleton measures"), std::string::npos) << err_;
  // Given the scale, or writing no metric file: nothing to say.
  ASSERT_EQ(run(clip + " --out-gltf " + path("b.glb") + " --metres-per-unit 0.001"), 0) << err_;
  EXPECT_EQ(err_, "");
  ASSERT_EQ(run(clip + " --out-amc " + path("b.amc") + " --out-eyes " + path("b.csv")), 0) << err_;
  EXPECT_EQ(err_, "");
  // A CMU clip: a person's size.
  ASSERT_EQ(run("--asf " + test::shared_path("mocap/07-walk.asf") + " --amc " +
                test::shared_path("mocap/07_05-walk.amc") + " --out-gltf " + path("w.glb")),
            0)
      << err_;
  EXPECT_EQ(err_, "");
}

}  // namespace
}  // namespace glance
