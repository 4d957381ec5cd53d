// Load warnings with their file and line: bones missing from frames of a motion, and objects
// that exist only outside the clip's frames.

#include <fstream>

#include <gtest/gtest.h>

#include "core/scene/scene_loader.h"
#include "core/scene/scene_warnings.h"
#include "tests/core/support/temp_files.h"
#include "tests/ui/scene/scene_test_paths.h"

namespace glance {
namespace {

TEST(SceneWarnings, MissingBonesAndUnseenObjectsWithFileAndLine) {
  const auto dir = test::fresh_dir("scene_warnings");
  // The demo's still clip with its last frame cut after the root line: every other bone is
  // missing there.
  std::string amc = test::slurp(test::demo("still.amc"));
  const std::size_t last = amc.rfind("\n720\n");
  ASSERT_NE(last, std::string::npos);
  const std::size_t root_end = amc.find('\n', amc.find("root", last)) + 1;
  const int frame_line =
      1 + static_cast<int>(std::count(amc.begin(), amc.begin() + last + 1, '\n'));
  amc.resize(root_end);
  const std::string amc_path = (dir / "cut.amc").string();
  std::ofstream(amc_path) << amc;
  const std::string env_path = (dir / "objects.environment").string();
  std::ofstream(env_path) << "# objects\n1 lamp 0 30 40 2\n"  // static: never a warning
                             "800 late 0 0 0 1\n900 late 1 1 1 1\n"
                             "attach gone head 0 0 0 1 2000 2100\n";
  auto scene = load_scene(SceneFiles{test::demo_asf(), amc_path, env_path, ""});
  ASSERT_TRUE(scene) << scene.error().str();
  const std::vector<Error> w = scene_warnings(*scene);
  // 30 bones have values in the demo skeleton; root is there, the others are missing.
  int missing = 0;
  for (const Error& e : w)
    if (e.file == amc_path) {
      ++missing;
      EXPECT_EQ(e.line, frame_line) << e.str();
      EXPECT_NE(e.message.find("missing from 1 frame(s) (first: frame 720)"), std::string::npos)
          << e.str();
    }
  EXPECT_GT(missing, 20);
  ASSERT_EQ(static_cast<int>(w.size()), missing + 2);
  EXPECT_EQ(w[w.size() - 2].str(),
            env_path +
                ":3: object 'late' exists on frames 800-900 only, outside the clip's "
                "frames 1-720: no character ever sees it");
  EXPECT_EQ(w.back().str(), env_path +
                                ":5: object 'gone' exists on frames 2000-2100 only, outside the "
                                "clip's frames 1-720: no character ever sees it");
}

TEST(SceneWarnings, NoneForCleanFiles) {
  auto scene = load_scene(SceneFiles{test::demo_asf(), test::demo_amc(), test::demo_env(), ""});
  ASSERT_TRUE(scene) << scene.error().str();
  EXPECT_TRUE(scene_warnings(*scene).empty());
}

}  // namespace
}  // namespace glance
