#pragma once
// Reads Acclaim AMC motion for a given skeleton.

#include <functional>
#include <string>
#include <string_view>

#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"
#include "core/util/error.h"
#include "core/util/load_progress.h"
#include "core/util/text_buffer.h"

namespace glance {

// Parses AMC text (moved into the Motion for exact writing). Fails with file:line on an
// unknown bone, a wrong value count, a non-numeric or non-finite value, ... With `progress`,
// reports the share of the text read (LoadProgress::report_part) and stops with "loading
// cancelled" once it is cancelled.
Expected<Motion> parse_amc(std::string text, const Skeleton& skeleton, const std::string& file);
Expected<Motion> parse_amc(TextBuffer text, const Skeleton& skeleton, const std::string& file,
                           LoadProgress* progress = nullptr);
// How load_amc() holds the file's text. `map` reads it straight from the page cache (fastest,
// for short-lived batch commands); a mapped file truncated by another program while the clip
// is alive would fault, so long-lived programs (the viewer) use `copy`.
enum class FileAccess { copy, map };
Expected<Motion> load_amc(const std::string& path, const Skeleton& skeleton,
                          FileAccess access = FileAccess::copy, LoadProgress* progress = nullptr);

// parse_amc() of `text` with `beside` (other work) on a second core, which then reads the
// text's last part: the part from the first frame at least half-way between where the first
// core has got to and the end, so that both are done at about the same time. The Motion, or
// the error, is the very one parse_amc() gives, and `beside` runs exactly once. A text under
// 256 KiB is read whole on one core while `beside` runs on the other (one after the other when
// the calling thread's ParallelForCap leaves one core). `second_part`, if given, is set to
// where the second core's part began (npos: the text was read whole). An empty `beside` is no
// other work: the second core claims its part at once, and a short text is read on this one.
Expected<Motion> parse_amc_beside(TextBuffer text, const Skeleton& skeleton,
                                  const std::string& file, const std::function<void()>& beside,
                                  std::size_t* second_part = nullptr);
// load_amc() the same way (`beside` runs also when the file cannot be read).
Expected<Motion> load_amc_beside(const std::string& path, const Skeleton& skeleton,
                                 FileAccess access, const std::function<void()>& beside);

}  // namespace glance
