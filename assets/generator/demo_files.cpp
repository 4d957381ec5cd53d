#include "assets/generator/demo_files.h"

#include "assets/generator/demo_environment.h"
#include "assets/generator/demo_motion.h"
#include "assets/generator/demo_scene.h"
#include "assets/generator/demo_skeleton.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/environment_writer.h"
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

  // The ball rides on the stick, which continues the right hand: an attach line, so readers
  // place it by forward kinematics of the clip as stored.
  Expected<LoadedClip> swing = load_clip(asf, stick, "stick-swing.amc");
  if (!swing) return swing.error();
  files.push_back({"stick-ball.environment",
                   format_environment(stick_ball_environment(
                       swing->skeleton, swing->motion.frame_count(),
                       "Glance demo environment for stick-swing.amc, written by glance-make-demo: "
                       "regenerate, do not edit.\n"
                       "ball: carried by rhand, on the end of a " +
                           std::to_string(static_cast<int>(kStickLength)) +
                           "-unit stick that continues the right hand;\n"
                           "lamp and pot: still things that compete for attention."))});

  // The bee circles the middle of the head bone of the still posture's first frame.
  Expected<LoadedClip> rest = load_clip(asf, still, "still.amc");
  if (!rest) return rest.error();
  const int head = rest->skeleton.find("head");
  Pose pose;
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
