// AMC motion read against the bundled demo skeleton: parse_amc refuses with a printable
// message, or gives a clip whose values are finite, one row of the skeleton's channels per
// frame, with what the exact writer needs (frame and bone-line offsets inside the source text,
// each frame's fingerprint of its values).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/amc_reader.h"
#include "core/io/amc_source.h"
#include "core/io/text_lines.h"
#include "fuzz/fuzz_support.h"

namespace glance::fuzz {
namespace {

constexpr std::string_view kFile = "fuzz.amc";

void check_motion(const Motion& m, const Skeleton& s) {
  GLANCE_FUZZ_CHECK(m.channel_count == s.channel_count());
  const std::size_t n = static_cast<std::size_t>(m.frame_count()) * m.channel_count;
  GLANCE_FUZZ_CHECK(m.values.size() == n);
  for (std::size_t i = 0; i < n; ++i) GLANCE_FUZZ_CHECK(std::isfinite(m.values[i]));
  const auto frames = static_cast<std::size_t>(m.frame_count());
  GLANCE_FUZZ_CHECK(m.frame_begin.size() == frames && m.value_print.size() == frames);
  GLANCE_FUZZ_CHECK(m.line_stride == s.bone_count());
  GLANCE_FUZZ_CHECK(m.bone_line.size() == frames * static_cast<std::size_t>(s.bone_count()));
  GLANCE_FUZZ_CHECK(m.kept_channels.empty() && m.kept_values.empty());
  const std::string_view text = m.source.view();
  for (std::size_t f = 0; f < frames; ++f) {
    // Frames in order, each frame's fingerprint that of its values, each bone line inside
    // its frame and starting with the bone's name.
    const std::size_t end = f + 1 < frames ? m.frame_begin[f + 1] : text.size();
    GLANCE_FUZZ_CHECK(m.frame_begin[f] < end && end <= text.size());
    GLANCE_FUZZ_CHECK(m.value_print[f] ==
                      frame_print(m.frame(static_cast<int>(f)), m.channel_count));
    for (int b = 0; b < s.bone_count(); ++b) {
      const std::uint32_t at = m.bone_line[f * static_cast<std::size_t>(s.bone_count()) + b];
      if (at == Motion::kNoLine) continue;
      GLANCE_FUZZ_CHECK(m.frame_begin[f] < at && at < end);
      GLANCE_FUZZ_CHECK(at == 0 || text[at - 1] == '\n');
      std::string_view rest = text.substr(at, amc_line_at(text, at).end - at);
      GLANCE_FUZZ_CHECK(next_token(rest) == s.name(b));
    }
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
