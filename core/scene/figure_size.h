#pragma once
// Whether a character's declared length unit gives it a person's size. Exports in metres (glTF,
// BVH, the eye bones of the ASF) scale a skeleton by its metres per ASF unit, from its
// `:units length` (or --metres-per-unit); a file whose numbers are in another unit than it
// declares (millimetres under "length m") would come out a kilometre tall, and nothing else
// would show it.

#include <string>
#include <vector>

#include "core/kinematics/skeleton.h"
#include "core/scene/scene.h"
#include "core/util/error.h"

namespace glance {

// The largest side of the box around the skeleton's bones at rest (every dof 0), in ASF units.
double rest_extent(const Skeleton& skeleton);

// Empty when the skeleton at rest, at `metres_per_unit`, measures 0.3 to 4 m across; else a
// warning that says its size and, where one of millimetres, centimetres, inches and metres
// gives it 1 to 2.5 m, the --metres-per-unit that would.
std::string figure_size_warning(const Skeleton& skeleton, double metres_per_unit);

// That warning for each skeleton file of the scene that needs it (once a file), about the file.
std::vector<Error> figure_size_warnings(const Scene& scene);

}  // namespace glance
