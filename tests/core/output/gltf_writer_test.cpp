// The glTF export read back by a reader of its own (glb_reader.h): the container and its
// alignment, the joints and eyes with their names and parents, the skin's bind matrices, and,
// at every frame, every joint where Glance's forward kinematics puts it and every eye looking
// along the eye file's gaze.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "core/evaluate/augment.h"
#include "core/kinematics/pose.h"
#include "core/output/gltf_writer.h"
#include "core/output/output_files.h"
#include "core/scene/scene_loader.h"
#include "tests/core/gaze/gaze_test_support.h"
#include "tests/core/output/glb_reader.h"
#include "tests/core/support/shared_data.h"

namespace glance {
namespace {

using glm::dvec3;

// A scene (a clip or a .scene file) gazed with the natural model, ready to export.
struct Exported {
  Scene scene;
  std::vector<SceneCharacterGaze> results;
  std::vector<const Motion*> motions;
  std::vector<const CharacterGaze*> gazes;

  OutputContext context(int c) const { return {scene, c, motions, gazes, {}, 0.0}; }
  std::string bytes(FileContent (*write)(const OutputContext&), int c) const {
    const FileContent content = write(context(c));
    std::string out;
    for (std::string_view p : content.pieces) out += p;
    return out;
  }
};

Exported gaze(const SceneFiles& files, GazeModel model = GazeModel::natural) {
  SceneLoadOptions options;
  options.params.model = model;
  Exported e;
  auto scene = load_scene(files, options);
  EXPECT_TRUE(scene) << scene.error().str();
  if (!scene) return e;
  e.scene = std::move(*scene);
  auto results = augment_scene(e.scene);
  EXPECT_TRUE(results) << results.error().str();
  if (!results) return e;
  e.results = std::move(*results);
  for (const SceneCharacterGaze& r : e.results) {
    e.motions.push_back(&r.motion);
    e.gazes.push_back(&r);
  }
  return e;
}

Exported clip(const std::string& asf, const std::string& amc, const std::string& env) {
  return gaze(SceneFiles{test::shared_path("mocap/" + asf), test::shared_path("mocap/" + amc),
                         std::string(GLANCE_SOURCE_DIR) + "/" + env});
}

dvec3 position(const glm::dmat4& m) { return dvec3(m[3]); }

double degrees_between(const dvec3& a, const dvec3& b) {
  const double c = glm::dot(glm::normalize(a), glm::normalize(b));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

// Every `step`th frame of character c: each joint at its FK start, each eye at the eye file's
// centre and looking along its gaze; in the world of the scene when `placed`.
void expect_follows_fk(const test::Glb& glb, const Exported& e, int c, bool placed, int step) {
  const SceneCharacter& who = e.scene.characters[static_cast<std::size_t>(c)];
  const Skeleton& s = who.skeleton;
  const Motion& motion = *e.motions[static_cast<std::size_t>(c)];
  const GazeTrack& track = e.gazes[static_cast<std::size_t>(c)]->track;
  const double m = who.metres_per_unit;
  test::GltfPose gp(glb);
  // Nodes are found by name below the character's own top node.
  const int top = placed ? gp.find(who.name) : -1;
  std::vector<int> node(static_cast<std::size_t>(s.bone_count()) + 2, -1);
  const auto under_top = [&](int n) {
    while (gp.parent(n) >= 0) n = gp.parent(n);
    return !placed || n == top;
  };
  const auto nodes = glb.json["nodes"];
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const std::string& name = nodes[n]["name"].text;
    const int bone = name == "lefteye"    ? s.bone_count()
                     : name == "righteye" ? s.bone_count() + 1
                                          : s.find(name);
    if (bone >= 0 && node[static_cast<std::size_t>(bone)] < 0 && under_top(static_cast<int>(n)))
      node[static_cast<std::size_t>(bone)] = static_cast<int>(n);
  }
  for (int i = 0; i < s.bone_count() + 2; ++i) ASSERT_GE(node[static_cast<std::size_t>(i)], 0) << i;
  Pose pose;
  pose.resize(s.bone_count());
  double worst_m = 0.0, worst_eye_m = 0.0, worst_deg = 0.0;
  int checked = 0;
  for (int f = 0; f < motion.frame_count(); f += step) {
    gp.set_key(f);
    compute_pose(s, motion.frame(f), motion.angle_scale(), pose);
    for (int i = 0; i < s.bone_count(); ++i) {
      const dvec3 want = (placed ? who.placement.to_world(pose.start[i]) : pose.start[i]) * m;
      worst_m = std::max(worst_m, glm::length(position(gp.world(node[i])) - want));
    }
    for (int eye = 0; eye < 2; ++eye) {
      const auto fi = static_cast<std::size_t>(f);
      const glm::dmat4& w = gp.world(node[static_cast<std::size_t>(s.bone_count() + eye)]);
      const dvec3 centre =
          placed ? track.eye_centre[eye][fi] : who.placement.to_local(track.eye_centre[eye][fi]);
      const dvec3 dir =
          placed ? track.eye_dir[eye][fi] : who.placement.dir_to_local(track.eye_dir[eye][fi]);
      worst_eye_m = std::max(worst_eye_m, glm::length(position(w) - centre * m));
      worst_deg = std::max(worst_deg, degrees_between(dvec3(w[2]), dir));
    }
    ++checked;
  }
  EXPECT_GT(checked, 0);
  EXPECT_LT(worst_m, 1e-6) << who.name;
  EXPECT_LT(worst_eye_m, 1e-6) << who.name;
  EXPECT_LT(worst_deg, 0.01) << who.name;
}

test::Glb read(const std::string& bytes) {
  test::Glb glb = test::read_glb(bytes);
  EXPECT_EQ(glb.error, "");
  return glb;
}

// Every object of the environment at every frame: at its position, scaled to its radius (to
// nothing where it does not exist). The number of frames objects were absent on.
int expect_objects_follow_the_environment(const test::Glb& glb, const Exported& e) {
  const EnvironmentTrack& objects = e.scene.objects;
  EXPECT_GT(objects.object_count, 0);
  test::GltfPose gp(glb);
  const double m = e.scene.characters[0].metres_per_unit;
  int absent = 0;
  double worst_m = 0.0, worst_r = 0.0;
  for (int f = 0; f < objects.frame_count; ++f) {
    gp.set_key(f);
    for (int o = 0; o < objects.object_count; ++o) {
      const int node = gp.find(objects.names[static_cast<std::size_t>(o)]);
      EXPECT_GE(node, 0);
      if (node < 0) return -1;
      const glm::dmat4& w = gp.world(node);
      const EnvironmentFrame at = objects.frame(f);
      const double r = at.present[o] ? at.radius[o] * m : 0.0;
      absent += !at.present[o];
      worst_m = std::max(worst_m, glm::length(position(w) - at.position[o] * m));
      worst_r = std::max(worst_r, std::abs(glm::length(dvec3(w[0])) - r));
    }
  }
  EXPECT_LT(worst_m, 1e-5);
  EXPECT_LT(worst_r, 1e-6);
  return absent;
}

TEST(GltfWriter, TheContainerIsAlignedAndNamesGlance) {
  const Exported e = clip("07-walk.asf", "07_05-walk.amc", "tests/pinned/walk-objects.environment");
  ASSERT_EQ(e.results.size(), 1u);
  const std::string bytes = e.bytes(gltf_character_content, 0);
  const test::Glb glb = read(bytes);
  EXPECT_EQ(glb.json["asset"]["version"].text, "2.0");
  EXPECT_EQ(glb.json["asset"]["generator"].text, "Glance");
  EXPECT_EQ(glb.json_chunk_length % 4, 0u);
  EXPECT_EQ(glb.bin.size() % 4, 0u);
  // The JSON chunk is padded with spaces.
  const std::string chunk = bytes.substr(20, glb.json_chunk_length);
  EXPECT_EQ(chunk[chunk.find_last_not_of(' ')], '}');
  ASSERT_GT(glb.json["accessors"].size(), 40u);
  for (const test::Json& a : glb.json["accessors"].items) {
    const test::Json& v =
        glb.json["bufferViews"][static_cast<std::size_t>(a["bufferView"].integer())];
    EXPECT_EQ(static_cast<long>(v["byteOffset"].number + a["byteOffset"].number) % 4, 0);
  }
  // One animation; every sampler LINEAR over frame times with their bounds.
  ASSERT_EQ(glb.json["animations"].size(), 1u);
  const test::Json& anim = glb.json["animations"][0];
  const int input = anim["samplers"][0]["input"].integer();
  const std::vector<float> t = test::accessor_floats(glb, input);
  ASSERT_EQ(t.size(), 517u);
  EXPECT_FLOAT_EQ(t[120], static_cast<float>(120 / e.scene.fps));
  EXPECT_FLOAT_EQ(static_cast<float>(glb.json["accessors"][input]["max"][0].number), t.back());
  for (const test::Json& s : anim["samplers"].items) {
    EXPECT_EQ(s["interpolation"].text, "LINEAR");
  }
  // Every bone plus two eyes rotates; the root moves.
  EXPECT_EQ(anim["channels"].size(),
            static_cast<std::size_t>(e.scene.characters[0].skeleton.bone_count() + 2 + 1 + 2));
}

TEST(GltfWriter, JointsAreTheAsfBonesAndTheEyesHangFromTheHead) {
  const Exported e = clip("07-walk.asf", "07_05-walk.amc", "tests/pinned/walk-objects.environment");
  const test::Glb glb = read(e.bytes(gltf_character_content, 0));
  const test::GltfPose gp(glb);
  const Skeleton& s = e.scene.characters[0].skeleton;
  for (int i = 0; i < s.bone_count(); ++i) {
    const int n = gp.find(s.name(i));
    ASSERT_GE(n, 0) << s.name(i);
    if (s.parent(i) >= 0) {
      EXPECT_EQ(gp.parent(n), gp.find(s.name(s.parent(i)))) << s.name(i);
    }
  }
  EXPECT_EQ(gp.parent(gp.find("lefteye")), gp.find("head"));
  EXPECT_EQ(gp.parent(gp.find("righteye")), gp.find("head"));
  // The skin lists every joint; each inverse bind matrix undoes its joint's rest world matrix.
  const test::Json& skin = glb.json["skins"][0];
  ASSERT_EQ(skin["joints"].size(), static_cast<std::size_t>(s.bone_count() + 2));
  const std::vector<float> ibm = test::accessor_floats(glb, skin["inverseBindMatrices"].integer());
  ASSERT_EQ(ibm.size(), skin["joints"].size() * 16);
  test::GltfPose rest(glb);
  rest.set_key(-1);
  double worst = 0.0;
  for (std::size_t j = 0; j < skin["joints"].size(); ++j) {
    glm::dmat4 inv(1.0);
    for (int k = 0; k < 16; ++k) inv[k / 4][k % 4] = ibm[j * 16 + static_cast<std::size_t>(k)];
    const glm::dmat4 id = inv * rest.world(skin["joints"][j].integer());
    for (int k = 0; k < 16; ++k) worst = std::max(worst, std::abs(id[k / 4][k % 4] - (k % 5 == 0)));
  }
  EXPECT_LT(worst, 1e-5);
  // Eyeballs of 24 mm: the sclera's vertices lie 12 mm from their eye's rest centre.
  const test::Json& prims = glb.json["meshes"][0]["primitives"];
  ASSERT_EQ(prims.size(), 3u);
  const std::vector<float> ball =
      test::accessor_floats(glb, prims[1]["attributes"]["POSITION"].integer());
  const dvec3 left = position(rest.world(gp.find("lefteye")));
  const dvec3 right = position(rest.world(gp.find("righteye")));
  ASSERT_FALSE(ball.empty());
  for (std::size_t v = 0; v < ball.size(); v += 3) {
    const dvec3 p(ball[v], ball[v + 1], ball[v + 2]);
    const double d = std::min(glm::length(p - left), glm::length(p - right));
    EXPECT_NEAR(d, 0.012, 1e-6);
  }
}

TEST(GltfWriter, EveryFrameOfTheWalkFollowsForwardKinematicsAndTheGaze) {
  const Exported e = clip("07-walk.asf", "07_05-walk.amc", "tests/pinned/walk-objects.environment");
  expect_follows_fk(read(e.bytes(gltf_character_content, 0)), e, 0, false, 1);
}

TEST(GltfWriter, EveryFrameOfTheMartialArtsClipFollowsForwardKinematicsAndTheGaze) {
  const Exported e = clip("135-martialArts.asf", "135_06-martialArts.amc",
                          "tests/bench/data/five-moving-objects.environment");
  expect_follows_fk(read(e.bytes(gltf_character_content, 0)), e, 0, false, 1);
}

TEST(GltfWriter, TheSceneFilePlacesEveryCharacterAndMovesTheObjects) {
  const Exported e =
      gaze(SceneFiles{"", "", "", std::string(GLANCE_SOURCE_DIR) + "/assets/demo/street.scene"});
  ASSERT_EQ(e.scene.characters.size(), 16u);
  const test::Glb glb = read(e.bytes(gltf_scene_content, -1));
  for (int c = 0; c < 16; ++c) expect_follows_fk(glb, e, c, true, 7);
  expect_objects_follow_the_environment(glb, e);
}

TEST(GltfWriter, AnObjectVanishesOnFramesWhereItDoesNotExist) {
  // The walk's lamp exists only for frames 200-350.
  const Exported e = clip("07-walk.asf", "07_05-walk.amc", "tests/pinned/walk-objects.environment");
  const test::Glb glb = read(e.bytes(gltf_scene_content, -1));
  EXPECT_EQ(expect_objects_follow_the_environment(glb, e), 517 - 151);
  expect_follows_fk(glb, e, 0, true, 3);
}

TEST(GltfWriter, ABoneThatMovesAndStretchesIsAnimatedToo) {
  // A hand-built figure whose spine slides (tx) and stretches (l): its translation and its
  // children's are keyed, and every joint still lands on forward kinematics.
  std::string asf = test::test_asf();
  const std::string spine_dofs =
      "name spine\n    direction 0 1 0\n    length 2\n"
      "    axis 0 0 0 XYZ\n    dof rx ry rz";
  ASSERT_NE(asf.find(spine_dofs), std::string::npos);
  asf.replace(asf.find(spine_dofs), spine_dofs.size(), spine_dofs + " tx l");
  const Skeleton s = test::make_skeleton(asf);
  std::vector<std::vector<double>> frames;
  for (int f = 0; f < 6; ++f) {
    std::vector<double> v(static_cast<std::size_t>(s.channel_count()));
    for (int c = 0; c < s.channel_count(); ++c)
      v[static_cast<std::size_t>(c)] = 8.0 * std::sin(0.7 * f + c);
    frames.push_back(v);
  }
  const auto dir = std::filesystem::temp_directory_path() / "glance_gltf_moving";
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(write_file_atomic((dir / "t.asf").string(), asf));
  ASSERT_TRUE(write_file_atomic((dir / "t.amc").string(), test::amc_text(s, frames)));
  const Exported e =
      gaze(SceneFiles{(dir / "t.asf").string(), (dir / "t.amc").string(), ""}, GazeModel::thesis);
  ASSERT_EQ(e.results.size(), 1u);
  const test::Glb glb = read(e.bytes(gltf_character_content, 0));
  // Rotations of 6 bones and 2 eyes; translations of the root, the spine, its 3 children, eyes.
  EXPECT_EQ(glb.json["animations"][0]["channels"].size(), 8u + 5u + 2u);
  expect_follows_fk(glb, e, 0, false, 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace glance
