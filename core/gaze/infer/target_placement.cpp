#include "core/gaze/infer/target_placement.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/kinematics/pose.h"
#include "core/util/portable_math.h"

namespace glance {

namespace {

bool is_foot(const std::string& name) {
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower.find("foot") != std::string::npos || lower.find("toe") != std::string::npos;
}

}  // namespace

GroundPlane find_ground_plane(const Skeleton& skeleton, const HeadFrame& head,
                              const Motion& motion) {
  GroundPlane g;
  g.up = glm::normalize(head.up);
  std::vector<int> feet;
  for (int b = 0; b < skeleton.bone_count(); ++b)
    if (is_foot(skeleton.name(b))) feet.push_back(b);
  if (feet.empty())
    for (int b = 0; b < skeleton.bone_count(); ++b) feet.push_back(b);
  // The union of their chains, parents first (bones are stored parents first).
  std::vector<int> chain;
  for (int f : feet)
    for (int b : skeleton.chain_to(f)) chain.push_back(b);
  std::sort(chain.begin(), chain.end());
  chain.erase(std::unique(chain.begin(), chain.end()), chain.end());
  Pose pose;
  pose.resize(skeleton.bone_count());
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < motion.frame_count(); ++i) {
    compute_chain_pose(skeleton, chain, motion.frame(i), motion.angle_scale(), pose);
    for (int f : feet)
      lowest = std::min({lowest, glm::dot(pose.start[f], g.up), glm::dot(pose.end[f], g.up)});
  }
  g.height = std::isfinite(lowest) ? lowest : 0.0;
  return g;
}

PlacedTarget place_target(const glm::dvec3& eye, const glm::dvec3& dir, double head_length,
                          const GroundPlane& ground, const EnvironmentFrame& objects, double snap) {
  PlacedTarget t;
  double best = snap;
  for (int o = 0; o < objects.count; ++o) {
    if (!objects.present[o]) continue;
    const glm::dvec3 to = objects.position[o] - eye;
    const double along = glm::dot(to, dir);
    if (!(along > 0.0)) continue;
    const double angle = pmath::atan2(glm::length(glm::cross(dir, to)), along);
    if (angle <= best) {
      best = angle;
      t.object = o;
    }
  }
  if (t.object >= 0) {
    t.how = TargetPlacement::object;
    t.position = objects.position[t.object];
    return t;
  }
  const double down = glm::dot(dir, ground.up);
  if (down < 0.0) {
    const double dist = (ground.height - glm::dot(eye, ground.up)) / down;
    if (dist >= 0.0 && dist <= kGroundReach * head_length) {
      t.how = TargetPlacement::ground;
      t.position = eye + dir * dist;
      return t;
    }
  }
  t.how = TargetPlacement::ahead;
  t.position = eye + dir * (kAheadDistance * head_length);
  return t;
}

}  // namespace glance
