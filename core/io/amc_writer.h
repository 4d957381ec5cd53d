#pragma once
// Writes AMC motion. Unchanged values keep the characters they were read with, so a clip
// read and written without change is byte-identical to its source.

#include <string>

#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"
#include "core/util/error.h"

namespace glance {

std::string format_amc(const Motion& motion, const Skeleton& skeleton);

}  // namespace glance
