#pragma once
// What a clip keeps of its AMC text for byte-exact writing (Motion's source fields), read back:
// where a bone's line is, and a frame's values as read. Only the channels a caller expects to
// change keep their values as read (keep_values_as_read()); the others are known to be
// unchanged while their frame's fingerprint still matches and are read back from their lines
// otherwise, so the writer is exact whatever changed and the clip costs about the text and
// its values in memory.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"

namespace glance {

// A line of the source: [begin, end) its text without the line ending, `next` the start of
// the line after it.
struct AmcLineSpan {
  std::size_t begin = 0, end = 0, next = 0;
};
// The line that starts at offset `begin` of `text`.
AmcLineSpan amc_line_at(std::string_view text, std::size_t begin);

// Reads frame values as read from a clip's source (allocates on construction only).
class AmcValuesAsRead {
 public:
  AmcValuesAsRead(const Motion& motion, const Skeleton& skeleton);
  // Frame `f`'s values as read into `was` (channel_count of them): the kept ones as kept; the
  // others the current values while the frame's fingerprint matches, else read back from the
  // frame's lines (0, the neutral value, for a bone the frame has no line for). Allocates
  // nothing.
  void frame(int f, double* was) const;
  // Whether frame `f`'s channels that are not kept are all as read (by the fingerprint): only
  // kept channels can then differ from their values as read, which are kept(f). Cheaper than
  // frame(): it takes the fingerprint of the other channels alone, against the frame's less
  // the kept channels' share (worked out once, on construction).
  bool only_kept_may_differ(int f) const;
  // Frame `f`'s kept values as read (Motion::kept_channels' order).
  const double* kept(int f) const {
    return m_.kept_values.data() + static_cast<std::size_t>(f) * m_.kept_channels.size();
  }

 private:
  const Motion& m_;
  const Skeleton& s_;
  std::vector<char> kept_;                      // per channel: whether its value as read is kept
  std::vector<int> others_;                     // the channels not kept, increasing
  std::vector<std::uint64_t> print_of_others_;  // per frame: value_print less the kept share
};

// Keeps the values as read of `bones`' channels (replacing what was kept; the others are read
// back from the text when they change). Call it on a clip that was read from AMC text before
// changing those channels many times over (a gaze run), so that writing it compares them
// directly instead of reading their lines back. Exact whenever it is called.
// Nothing to do when the channels of `bones` are kept already: values as read do not change.
void keep_values_as_read(Motion& motion, const Skeleton& skeleton, std::span<const int> bones);
// The same right after the clip is read, before any value changes: the values as read are
// then the clip's values, copied as they are (keep_values_as_read() checks each frame's
// fingerprint).
void keep_values_as_read_just_read(Motion& motion, const Skeleton& skeleton,
                                   std::span<const int> bones);

}  // namespace glance
