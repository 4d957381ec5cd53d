// ASF skeletons: parse_asf, then build_skeleton on what it accepts. Either refuses with a
// printable message, or gives a skeleton whose bones come parents first and whose channel
// layout covers every channel once.

#include <cstddef>
#include <cstdint>

#include "core/io/asf_reader.h"
#include "core/kinematics/skeleton.h"
#include "fuzz/fuzz_support.h"

namespace glance::fuzz {
namespace {

constexpr std::string_view kFile = "fuzz.asf";

void check_skeleton(const Skeleton& s) {
  GLANCE_FUZZ_CHECK(s.bone_count() >= 1);
  GLANCE_FUZZ_CHECK(s.parent(0) == kNoParent);
  int channels = 0;
  for (int b = 0; b < s.bone_count(); ++b) {
    if (b > 0) GLANCE_FUZZ_CHECK(s.parent(b) >= 0 && s.parent(b) < b);
    GLANCE_FUZZ_CHECK(s.find(s.name(b)) == b);
    const BoneChannels& c = s.channels(b);
    GLANCE_FUZZ_CHECK(c.count == static_cast<int>(s.dofs(b).size()));
    GLANCE_FUZZ_CHECK(c.first >= 0 && c.first + c.count <= s.channel_count());
    for (int k = 0; k < c.count; ++k) {
      GLANCE_FUZZ_CHECK(s.channel_bone(c.first + k) == b);
      GLANCE_FUZZ_CHECK(s.channel_dof(c.first + k) == s.dofs(b)[k]);
    }
    channels += c.count;
  }
  GLANCE_FUZZ_CHECK(channels == s.channel_count());
  GLANCE_FUZZ_CHECK(static_cast<int>(s.chain_to(s.bone_count() - 1).size()) <= s.depth());
}

void fuzz_one(std::string_view text) {
  const Expected<SkeletonDesc> desc = parse_asf(text, std::string(kFile));
  if (!accepted(desc, kFile)) return;
  const Expected<Skeleton> skeleton = build_skeleton(*desc);
  if (const Skeleton* s = accepted(skeleton, kFile)) check_skeleton(*s);
}

}  // namespace
}  // namespace glance::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  glance::fuzz::fuzz_one(glance::fuzz::as_text(data, size));
  return 0;
}
