// Reading and writing real clips: byte-identical without change; changed values re-read
// exactly; only the touched lines change.

#include <gtest/gtest.h>

#include <algorithm>

#include "core/io/amc_reader.h"
#include "core/io/amc_writer.h"
#include "core/io/asf_reader.h"
#include "core/io/file_io.h"
#include "tests/core/support/shared_data.h"
#include "tests/core/support/text.h"

namespace glance {
namespace {

class AmcRoundTrip : public ::testing::TestWithParam<test::Clip> {};

using test::split_lines;

TEST_P(AmcRoundTrip, UnchangedClipIsByteIdentical) {
  const test::Clip& clip = GetParam();
  auto skeleton = load_asf(test::shared_path("mocap/" + clip.asf));
  ASSERT_TRUE(skeleton) << skeleton.error().str();
  auto original = read_file(test::shared_path("mocap/" + clip.amc));
  ASSERT_TRUE(original);
  auto motion = parse_amc(*original, *skeleton, clip.amc);
  ASSERT_TRUE(motion) << motion.error().str();
  EXPECT_EQ(motion->frame_count(), clip.frames);
  std::string written = format_amc(*motion, *skeleton);
  EXPECT_EQ(written.size(), original->size());
  EXPECT_TRUE(written == *original)
      << "first difference at byte "
      << std::mismatch(written.begin(), written.end(), original->begin()).first - written.begin();
}

TEST_P(AmcRoundTrip, ChangedValuesReadBackExactlyAndOnlyTheirLinesChange) {
  const test::Clip& clip = GetParam();
  auto skeleton = load_asf(test::shared_path("mocap/" + clip.asf));
  ASSERT_TRUE(skeleton);
  auto original = read_file(test::shared_path("mocap/" + clip.amc));
  ASSERT_TRUE(original);
  auto motion = parse_amc(*original, *skeleton, clip.amc);
  ASSERT_TRUE(motion);
  // Change one channel of the last bone with dofs on every 7th frame by an awkward amount.
  int bone = -1;
  for (int b = skeleton->bone_count() - 1; b > 0 && bone < 0; --b)
    if (skeleton->channels(b).count > 0) bone = b;
  ASSERT_GT(bone, 0);
  int channel = skeleton->channels(bone).first;
  int changed = 0;
  for (int f = 0; f < motion->frame_count(); f += 7) {
    motion->frame(f)[channel] += 1.0 / 3.0;
    ++changed;
  }
  std::string written = format_amc(*motion, *skeleton);
  auto reread = parse_amc(written, *skeleton, "rewritten.amc");
  ASSERT_TRUE(reread) << reread.error().str();
  ASSERT_EQ(reread->values.size(), motion->values.size());
  for (size_t i = 0; i < motion->values.size(); ++i)
    ASSERT_EQ(reread->values[i], motion->values[i]) << i;
  auto a = split_lines(*original), b = split_lines(written);
  ASSERT_EQ(a.size(), b.size());
  int differing = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) {
      ++differing;
      EXPECT_EQ(a[i].substr(0, skeleton->name(bone).size()), skeleton->name(bone));
    }
  EXPECT_EQ(differing, changed);
}

INSTANTIATE_TEST_SUITE_P(AllClips, AmcRoundTrip, ::testing::ValuesIn(test::shared_clips()),
                         test::ClipTestName());

}  // namespace
}  // namespace glance
