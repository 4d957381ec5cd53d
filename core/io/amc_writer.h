#pragma once
// Writes AMC motion. Unchanged values keep the characters they were read with, so a clip
// read and written without change is byte-identical to its source.

#include <string>
#include <string_view>
#include <vector>

#include "core/io/file_io.h"
#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"
#include "core/util/error.h"

namespace glance {

std::string format_amc(const Motion& motion, const Skeleton& skeleton);

// The same text as pieces: runs of the motion's source (views into it) and stretches of
// `generated` (changed and added lines). Valid while both live and neither changes.
void format_amc_pieces(const Motion& motion, const Skeleton& skeleton, std::string& generated,
                       std::vector<std::string_view>& pieces);

// format_amc()'s text as a file content, straight from the pieces (the unchanged source is
// never copied in memory); valid while `motion` lives and does not change.
FileContent amc_file_content(const Motion& motion, const Skeleton& skeleton);

// Writes format_amc()'s text to `path` atomically, straight from the pieces. Fails like
// write_file_atomic().
Expected<void> write_amc_file(const std::string& path, const Motion& motion,
                              const Skeleton& skeleton);

}  // namespace glance
