#pragma once
// Reads Acclaim ASF skeletons: the whole format, not only the CMU subset.

#include <string>
#include <string_view>

#include "core/kinematics/skeleton.h"
#include "core/kinematics/skeleton_desc.h"
#include "core/util/error.h"

namespace glance {

// Parses ASF text; `file` names it in errors. Fails on the first malformed line.
Expected<SkeletonDesc> parse_asf(std::string_view text, const std::string& file);
// Reads and parses a file, then builds the runtime skeleton.
Expected<Skeleton> load_asf(const std::string& path);

}  // namespace glance
