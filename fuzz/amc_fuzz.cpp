// AMC motion read against the bundled demo skeleton: parse_amc refuses with a printable
// message, or gives a clip whose values are finite and as read, one row of the skeleton's
// channels per frame, with the source lines the exact writer needs inside the source text.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/amc_reader.h"
#include "fuzz/fuzz_support.h"

namespace glance::fuzz {
namespace {

constexpr std::string_view kFile = "fuzz.amc";

void check_motion(const Motion& m, const Skeleton& s) {
  GLANCE_FUZZ_CHECK(m.channel_count == s.channel_count());
  const std::size_t n = static_cast<std::size_t>(m.frame_count()) * m.channel_count;
  GLANCE_FUZZ_CHECK(m.values.size() == n);
  GLANCE_FUZZ_CHECK(m.original_values.size() == n);
  for (std::size_t i = 0; i < n; ++i) {
    GLANCE_FUZZ_CHECK(std::isfinite(m.values[i]));
    GLANCE_FUZZ_CHECK(std::bit_cast<std::uint64_t>(m.values[i]) ==
                      std::bit_cast<std::uint64_t>(m.original_values[i]));
  }
  std::uint32_t at = 0;
  for (const AmcLine& line : m.lines) {
    GLANCE_FUZZ_CHECK(at <= line.begin && line.begin <= line.end && line.end <= line.next);
    GLANCE_FUZZ_CHECK(line.next <= m.source.size());
    GLANCE_FUZZ_CHECK(line.frame >= -1 && line.frame < m.frame_count());
    GLANCE_FUZZ_CHECK(line.bone >= -1 && line.bone < s.bone_count());
    at = line.next;
  }
  GLANCE_FUZZ_CHECK(m.warnings.size() == m.warning_lines.size());
}

void fuzz_one(std::string_view text) {
  const Expected<Motion> motion = parse_demo_amc(text, kFile);
  if (const Motion* m = accepted(motion, kFile)) check_motion(*m, demo_skeleton());
}

}  // namespace
}  // namespace glance::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  glance::fuzz::fuzz_one(glance::fuzz::as_text(data, size));
  return 0;
}
