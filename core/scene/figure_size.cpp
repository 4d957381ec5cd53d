#include "core/scene/figure_size.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "core/kinematics/pose.h"

namespace glance {

double rest_extent(const Skeleton& skeleton) {
  const int n = skeleton.bone_count();
  if (n == 0) return 0.0;
  const std::vector<double> rest(static_cast<std::size_t>(skeleton.channel_count()), 0.0);
  Pose pose;
  pose.resize(n);
  compute_pose(skeleton, rest.data(), 1.0, pose);
  glm::dvec3 lo = pose.start[0], hi = pose.start[0];
  for (int b = 0; b < n; ++b)
    for (const glm::dvec3& p : {pose.start[b], pose.end[b]}) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  const glm::dvec3 size = hi - lo;
  return std::max({size.x, size.y, size.z});
}

std::string figure_size_warning(const Skeleton& skeleton, double metres_per_unit) {
  const double units = rest_extent(skeleton);
  const double metres = units * metres_per_unit;
  if (!(units > 0.0) || (metres >= 0.3 && metres <= 4.0)) return "";
  char size[32], text[320];
  std::snprintf(size, sizeof size, metres >= 10.0 ? "%.0f" : "%.2f", metres);
  std::snprintf(text, sizeof text,
                "the skeleton measures %s m across at rest at %.4g m per ASF length unit (its "
                "':units length', or --metres-per-unit): glTF and BVH exports show it at that "
                "size",
                size, metres_per_unit);
  std::string out = text;
  struct Unit {
    const char* name;
    double metres;
  };
  for (const Unit u : {Unit{"millimetres", 0.001}, Unit{"centimetres", 0.01},
                       Unit{"inches", 0.0254}, Unit{"metres", 1.0}}) {
    const double as = units * u.metres;
    if (as >= 1.0 && as <= 2.5) {
      std::snprintf(text, sizeof text, "; its lengths look like %s (--metres-per-unit %g)", u.name,
                    u.metres);
      out += text;
      break;
    }
  }
  return out;
}

std::vector<Error> figure_size_warnings(const Scene& scene) {
  std::vector<Error> out;
  std::vector<std::string> seen;
  for (const SceneCharacter& c : scene.characters) {
    if (std::find(seen.begin(), seen.end(), c.asf_path) != seen.end()) continue;
    seen.push_back(c.asf_path);
    if (std::string w = figure_size_warning(c.skeleton, c.metres_per_unit); !w.empty())
      out.push_back({c.asf_path, 0, std::move(w)});
  }
  return out;
}

}  // namespace glance
