#pragma once
// Writes Acclaim ASF skeletons: every section Glance reads (:version, :name, :units,
// :documentation, :root, :bonedata, :hierarchy), numbers in their shortest exact form, so that
// parse_asf() reads back the same description (directions normalised again on read).

#include <string>

#include "core/kinematics/skeleton_desc.h"

namespace glance {

// The ASF text of `desc`. Units keep their words or numbers as read; limits of +-inf are
// written as inf; a bone without limits gets no limits line.
std::string format_asf(const SkeletonDesc& desc);

}  // namespace glance
