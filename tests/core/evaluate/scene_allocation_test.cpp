// GazeEvaluator::evaluate() allocates nothing: every call to malloc is counted while all sixteen
// characters of the street scene step through the clip. (The executable's operator new is
// already replaced by gaze_allocation_test.cpp and forwards to malloc, so this file counts
// malloc itself, forwarding to glibc's __libc_malloc; not under AddressSanitizer, which owns
// malloc then.)

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "core/evaluate/augment.h"
#include "core/evaluate/gaze_evaluator.h"
#include "core/io/amc_writer.h"
#include "core/scene/scene_loader.h"
#include "tests/core/evaluate/scene_test_support.h"
#include "tests/core/support/martial_arts_scene.h"

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define GLANCE_COUNT_MALLOC 1
namespace {
std::atomic<long> g_mallocs{0};
}
extern "C" void* __libc_malloc(std::size_t n);
extern "C" void* malloc(std::size_t n) noexcept {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
#endif

namespace glance {
namespace {

class SceneAllocation : public ::testing::TestWithParam<GazeModel> {};

TEST_P(SceneAllocation, SteppingEveryCharacterAllocatesNothing) {
#ifndef GLANCE_COUNT_MALLOC
  GTEST_SKIP() << "malloc cannot be counted in this build (AddressSanitizer or not glibc)";
#else
  auto scene = load_scene_file(test::demo_dir() + "/street.scene");
  ASSERT_TRUE(scene) << scene.error().str();
  GazeParams params;
  params.model = GetParam();
  test::configure(*scene, params);
  auto gaze = GazeEvaluator::create(*scene);
  ASSERT_TRUE(gaze) << gaze.error().str();
  const long created = g_mallocs.load();
  EXPECT_GT(created, 0);  // the counter counts: loading and creating did allocate
  int fixated = 0;
  const long before = g_mallocs.load();
  gaze->reset();
  for (int f = 0; f < gaze->frame_count(); ++f) {
    gaze->evaluate(f);
    for (int c = 0; c < gaze->character_count(); ++c)
      fixated += gaze->gaze(c).state == GazeState::fixated;
  }
  const long after = g_mallocs.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(fixated, 1000);  // the loop did real work
#endif
}

INSTANTIATE_TEST_SUITE_P(Models, SceneAllocation,
                         ::testing::Values(GazeModel::thesis, GazeModel::natural));

TEST(AmcContentAllocation, AGazedClipsRewrittenLinesAreReservedOnce) {
  // The natural model rewrites five lines a frame of 135_06; their text is reserved from the
  // first frame's, not regrown (and copied) a doubling at a time.
#ifndef GLANCE_COUNT_MALLOC
  GTEST_SKIP() << "malloc cannot be counted in this build (AddressSanitizer or not glibc)";
#else
  Scene scene = test::martial_arts_with_five_objects(GazeModel::natural);
  ASSERT_EQ(scene.characters.size(), 1u);
  auto gaze = augment_scene_in_place(scene);
  ASSERT_TRUE(gaze) << gaze.error().str();
  const long before = g_mallocs.load();
  FileContent content = amc_file_content(scene.characters[0].motion, scene.characters[0].skeleton);
  std::size_t bytes = 0;
  content.consume([&](std::string_view p) { bytes += p.size(); });
  const long mallocs = g_mallocs.load() - before;
  EXPECT_GT(bytes, 2500000u);
  EXPECT_LE(mallocs, 16);  // 13 now; 24 when the text regrew a doubling at a time
#endif
}

}  // namespace
}  // namespace glance
