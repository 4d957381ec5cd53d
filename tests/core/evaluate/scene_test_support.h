#pragma once
// Scenes built in memory for the scene tests: the demo character in its neutral pose, placed
// where a test wants it.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/gaze/head_frame.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/kinematics/pose.h"
#include "core/scene/scene.h"

namespace glance::test {

inline const std::string& demo_dir() {
  static const std::string dir = std::string(GLANCE_SOURCE_DIR) + "/assets/demo";
  return dir;
}

// `frames` frames of the demo character with every channel zero (neutral pose, root at the
// origin), numbered from 1.
inline Motion neutral_motion(const Skeleton& s, int frames) {
  std::string text = ":FULLY-SPECIFIED\n:DEGREES\n";
  for (int f = 1; f <= frames; ++f) {
    text += std::to_string(f) + "\n";
    for (int b = 0; b < s.bone_count(); ++b) {
      if (s.channels(b).count == 0) continue;
      text += s.name(b);
      for (int k = 0; k < s.channels(b).count; ++k) text += " 0";
      text += "\n";
    }
  }
  auto m = parse_amc(text, s, "neutral.amc");
  EXPECT_TRUE(m) << m.error().str();
  return std::move(*m);
}

struct Placed {
  std::string name;
  glm::dvec3 offset;
  double heading;
  int frames = 3;
};

// A scene of neutral demo characters; `env` in world coordinates.
inline Scene neutral_scene(const std::vector<Placed>& who, Environment env = {}) {
  auto s = load_asf(demo_dir() + "/glance-demo.asf");
  EXPECT_TRUE(s) << s.error().str();
  Scene scene;
  scene.file = "mem.scene";
  for (size_t i = 0; i < who.size(); ++i) {
    SceneCharacter c;
    c.name = who[i].name;
    c.line = static_cast<int>(i) + 1;
    c.placement = make_placement(who[i].offset, who[i].heading);
    c.skeleton = *s;
    c.motion = neutral_motion(*s, who[i].frames);
    scene.characters.push_back(std::move(c));
  }
  scene.environment = std::move(env);
  return scene;
}

// Gives every character of `scene` `params` (or params[c]), sets the options and samples the
// environment at the scene's frames: what the loader does for a scene read from files.
inline void configure(Scene& scene, const std::vector<GazeParams>& params,
                      SceneOptions options = {}) {
  EXPECT_EQ(params.size(), scene.characters.size());
  for (std::size_t c = 0; c < scene.characters.size() && c < params.size(); ++c)
    scene.characters[c].params = params[c];
  scene.options = options;
  set_scene_fps(scene, params.empty() ? GazeParams{}.fps : params.front().fps);
}
inline void configure(Scene& scene, const GazeParams& params, SceneOptions options = {}) {
  configure(scene, std::vector<GazeParams>(scene.characters.size(), params), options);
}
// A configured copy of `scene`.
template <class Params>
Scene configured(Scene scene, const Params& params, SceneOptions options = {}) {
  configure(scene, params, options);
  return scene;
}

// The eye midpoint of character `c` at clip frame `f`, in its own ASF space.
inline glm::dvec3 local_eye_mid(const SceneCharacter& c, const HeadFrame& h, int f) {
  Pose pose;
  pose.resize(c.skeleton.bone_count());
  compute_chain_pose(c.skeleton, h.chain, c.motion.frame(f), c.motion.angle_scale(), pose);
  return pose.start[h.bone] + pose.rotation[h.bone] * h.eye_mid_offset;
}

// A still object `name` of radius `r` at `p` from AMC frame 1 to `last`.
inline EnvironmentObject still_object(const std::string& name, const glm::dvec3& p, double r,
                                      int last) {
  EnvironmentObject o;
  o.name = name;
  o.keys = {{1, p, r}, {last, p, r}};
  return o;
}

}  // namespace glance::test
