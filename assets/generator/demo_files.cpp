#include "assets/generator/demo_files.h"

#include <glm/geometric.hpp>

#include "assets/generator/demo_environment.h"
#include "assets/generator/demo_motion.h"
#include "assets/generator/demo_scene.h"
#include "assets/generator/demo_skeleton.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/kinematics/pose.h"

namespace glance::demo {
namespace {

// The posed clip: reads the generated text back exactly as the tools will.
struct LoadedClip {
  Skeleton skeleton;
  Motion motion;
};

Expected<LoadedClip> load_clip(const std::string& asf, const std::string& amc,
                               const std::string& amc_name) {
  Expected<SkeletonDesc> desc = parse_asf(asf, "glance-demo.asf");
  if (!desc) return desc.error();
  Expected<Skeleton> skeleton = build_skeleton(*desc);
  if (!skeleton) return skeleton.error();
  Expected<Motion> motion = parse_amc(amc, *skeleton, amc_name);
  if (!motion) return motion.error();
  return LoadedClip{std::move(*skeleton), std::move(*motion)};
}

}  // namespace

Expected<std::vector<DemoFile>> make_demo_files() {
  std::vector<DemoFile> files;
  const std::string asf = demo_asf_text();
  files.push_back({"glance-demo.asf", asf});

  const std::string stick = amc_text("stick-swing", kStickFrames, stick_swing);
  const std::string still = amc_text("still", kSceneFrames, still_standing);
  files.push_back({"stick-swing.amc", stick});
  files.push_back({"still.amc", still});
  files.push_back({"idle-shift.amc", amc_text("idle-shift", kSceneFrames, idle_shift)});
  files.push_back({"walk-in-place.amc", amc_text("walk-in-place", kSceneFrames, walk_in_place)});

  // The ball sits on the stick, which continues the right hand: from forward kinematics of
  // every frame as stored (rounded) in the AMC.
  Expected<LoadedClip> swing = load_clip(asf, stick, "stick-swing.amc");
  if (!swing) return swing.error();
  const int hand = swing->skeleton.find("rhand");
  Pose pose;
  pose.resize(swing->skeleton.bone_count());
  std::vector<glm::dvec3> hand_end, hand_direction;
  for (int f = 0; f < swing->motion.frame_count(); ++f) {
    compute_pose(swing->skeleton, swing->motion.frame(f), swing->motion.angle_scale(), pose);
    hand_end.push_back(pose.end[hand]);
    hand_direction.push_back(glm::normalize(pose.end[hand] - pose.start[hand]));
  }
  files.push_back({"stick-ball.environment",
                   environment_text("Glance demo environment for stick-swing.amc, written by "
                                    "glance-make-demo: regenerate, do not edit.\n"
                                    "ball: on the end of a stick held in the right hand, " +
                                        std::to_string(static_cast<int>(kStickLength)) +
                                        " units from the hand's end along the hand;\n"
                                        "lamp and pot: still things that compete for attention.",
                                    stick_ball_keys(hand_end, hand_direction))});

  // The bee circles the middle of the head bone of the still posture's first frame.
  Expected<LoadedClip> rest = load_clip(asf, still, "still.amc");
  if (!rest) return rest.error();
  const int head = rest->skeleton.find("head");
  pose.resize(rest->skeleton.bone_count());
  compute_pose(rest->skeleton, rest->motion.frame(0), rest->motion.angle_scale(), pose);
  const glm::dvec3 head_centre = 0.5 * (pose.start[head] + pose.end[head]);
  files.push_back(
      {"bee.environment", environment_text("Glance demo environment for still.amc, written by "
                                           "glance-make-demo: regenerate, do not edit.\n"
                                           "bee: a smooth flight around the head, mostly in front, "
                                           "once behind it (keys every 4 frames).",
                                           bee_keys(head_centre, kSceneFrames))});

  files.push_back({"rolling-spheres.environment",
                   environment_text("Glance demo environment for rolling-spheres.scene, written "
                                    "by glance-make-demo: regenerate, do not edit.\n"
                                    "Four spheres rolling on the ground past a row of five.",
                                    rolling_sphere_keys(kSceneFrames))});
  files.push_back({"rolling-spheres.scene",
                   scene_text("Glance demo scene (thesis Fig. 3.5), written by glance-make-demo: "
                              "regenerate, do not edit.\n"
                              "Five characters in a row watch spheres roll past them.",
                              rolling_spheres_characters(), "rolling-spheres.environment")});
  files.push_back({"street.environment",
                   environment_text("Glance demo environment for street.scene, written by "
                                    "glance-make-demo: regenerate, do not edit.\n"
                                    "A car drives along X through the crossing at the origin.",
                                    street_keys(kSceneFrames))});
  files.push_back({"street.scene",
                   scene_text("Glance demo scene (thesis Fig. 3.6), written by glance-make-demo: "
                              "regenerate, do not edit.\n"
                              "Sixteen characters on the corners of a crossing watch a car "
                              "pass.",
                              street_characters(), "street.environment")});
  return files;
}

}  // namespace glance::demo
