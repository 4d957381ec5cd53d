// glance-cli augment --infer-gaze end to end on the real 07_05 walk: the AMC comes out as the
// input's bytes, the written environment holds gaze1, gaze2, ... and gives the same eye file
// when augment runs on it without --infer-gaze, the same input gives the same bytes, targets
// snap to --env objects, --adjust-head turns the head, bad combinations exit 2, and in a scene
// each character's look lines direct its own gaze alone.

#include <gtest/gtest.h>

#include <string>

#include "core/gaze/infer/scene_inference.h"
#include "core/io/environment_reader.h"
#include "core/io/file_io.h"
#include "tests/core/support/cli_fixture.h"
#include "tests/core/support/shared_data.h"
#include "tests/core/support/text.h"

namespace glance {
namespace {

class InferCli : public test::CliFixture {
 protected:
  std::string clip() const {
    return "--asf " + test::shared_path("mocap/07-walk.asf") + " --amc " + amc_;
  }
  // --infer-gaze with the outputs named after `tag`.
  int infer(const std::string& tag, const std::string& more = "") {
    return run(clip() + " --infer-gaze --out-eyes " + path(tag + ".csv") + " --out-amc " +
               path(tag + ".amc") + " --out-env " + path(tag + ".environment") + " " + more);
  }
  std::string text(const std::string& name) { return read_file(path(name)).value(); }

  std::string amc_ = test::shared_path("mocap/07_05-walk.amc");
};

TEST_F(InferCli, KeepsTheCapturedMotionAndWritesTheInferredTargets) {
  ASSERT_EQ(infer("a"), 0) << err_;
  EXPECT_EQ(text("a.amc"), read_file(amc_).value());  // the head as captured, byte for byte
  auto env = load_environment(path("a.environment"));
  ASSERT_TRUE(env) << env.error().str();
  ASSERT_GE(env->objects.size(), 2u);
  for (std::size_t i = 0; i < env->objects.size(); ++i) {
    const EnvironmentObject& o = env->objects[i];
    EXPECT_EQ(o.name, "gaze" + std::to_string(i + 1));
    ASSERT_EQ(o.keys.size(), 2u) << o.name;  // static, over its fixation's frames
    EXPECT_EQ(o.keys[0].position, o.keys[1].position);
    EXPECT_LT(o.keys[0].frame, o.keys[1].frame);
    if (i > 0) {
      EXPECT_EQ(o.keys[0].frame, env->objects[i - 1].keys[1].frame + 1);
    }
  }
  // A look over each target's frames, so that the eyes go to it on its first frame.
  ASSERT_EQ(env->directives.size(), env->objects.size());
  for (std::size_t i = 0; i < env->directives.size(); ++i) {
    const GazeDirective& d = env->directives[i];
    EXPECT_EQ(d.kind, DirectiveKind::look);
    EXPECT_EQ(d.name, env->objects[i].name);
    EXPECT_EQ(d.first, env->objects[i].keys[0].frame);
    EXPECT_EQ(d.last, env->objects[i].keys[1].frame);
  }
  EXPECT_NE(env->header.find("--keep-head 1"), std::string::npos) << env->header;
  // The eye file fixates them in turn.
  const std::string csv = text("a.csv");
  EXPECT_NE(csv.find(",fixated,gaze1,"), std::string::npos);
  EXPECT_NE(csv.find(",fixated,gaze2,"), std::string::npos);
}

TEST_F(InferCli, TheWrittenEnvironmentGivesTheSameEyesAndTheSameInputTheSameBytes) {
  ASSERT_EQ(infer("a"), 0) << err_;
  ASSERT_EQ(infer("b"), 0) << err_;
  for (const char* ext : {".csv", ".amc", ".environment"})
    EXPECT_EQ(text(std::string("a") + ext), text(std::string("b") + ext)) << ext;
  ASSERT_EQ(run(clip() + " --env " + path("a.environment") +
                " --model natural --keep-head 1 --out-eyes " + path("again.csv") + " --out-amc " +
                path("again.amc")),
            0)
      << err_;
  EXPECT_EQ(text("again.csv"), text("a.csv"));
  EXPECT_EQ(text("again.amc"), text("a.amc"));
}

TEST_F(InferCli, TargetsSnapToEnvironmentObjectsWithinTheSnapAngle) {
  ASSERT_EQ(infer("a"), 0) << err_;
  auto first = load_environment(path("a.environment"));
  ASSERT_TRUE(first && first->objects.size() >= 2);
  // An object a little off gaze2's place (well within 10 deg from the eyes, which are
  // metres away), present all the time.
  const glm::dvec3 p = first->objects[1].keys[0].position + glm::dvec3(0.3, 0.2, 0.0);
  char line[160];
  std::snprintf(line, sizeof line, "1 lamp %.17g %.17g %.17g 0.5\n", p.x, p.y, p.z);
  ASSERT_TRUE(write_file_atomic(path("lamp.environment"), line));
  ASSERT_EQ(infer("snap", "--env " + path("lamp.environment")), 0) << err_;
  auto snapped = load_environment(path("snap.environment"));
  ASSERT_TRUE(snapped) << snapped.error().str();
  ASSERT_EQ(snapped->objects.size(), first->objects.size() + 1);
  EXPECT_EQ(snapped->objects[0].name, "lamp");  // the --env objects first
  EXPECT_EQ(snapped->objects[2].name, "gaze2");
  EXPECT_EQ(snapped->objects[2].keys[0].position, p);
  // With a zero snap angle it stays where the ray put it.
  ASSERT_EQ(infer("nosnap", "--env " + path("lamp.environment") + " --infer-snap 0"), 0) << err_;
  auto kept = load_environment(path("nosnap.environment"));
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->objects[2].keys[0].position, first->objects[1].keys[0].position);
}

TEST_F(InferCli, AdjustHeadTurnsTheHeadOnTop) {
  ASSERT_EQ(infer("adj", "--adjust-head"), 0) << err_;
  EXPECT_NE(text("adj.amc"), read_file(amc_).value());
  auto env = load_environment(path("adj.environment"));
  ASSERT_TRUE(env);
  EXPECT_NE(env->header.find("--keep-head 0"), std::string::npos) << env->header;
  ASSERT_EQ(run(clip() + " --env " + path("adj.environment") + " --model natural --out-eyes " +
                path("again.csv") + " --out-amc " + path("again.amc")),
            0)
      << err_;
  EXPECT_EQ(text("again.csv"), text("adj.csv"));
  EXPECT_EQ(text("again.amc"), text("adj.amc"));
}

TEST_F(InferCli, BadCombinationsExitTwo) {
  const std::string out = " --out-eyes " + path("x.csv");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {clip() + out + " --adjust-head", "--adjust-head needs --infer-gaze"},
      {clip() + out + " --out-env " + path("x.environment"), "--out-env needs --infer-gaze"},
      {clip() + out + " --infer-gaze --model thesis", "leave out --model thesis"},
      {clip() + out + " --infer-gaze --adjust-head --keep-head 1", "contradict"},
      {clip() + out + " --infer-gaze --keep-head 0", "use --adjust-head"},
      {clip() + out + " --infer-gaze --infer-onset-velocity -1", "--infer-onset-velocity must"},
      {clip() + out + " --infer-gaze --out-env " + amc_, "is an input"},
      {clip() + out + " --infer-gaze --out-env " + path("x.csv"), "are the same file"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(run(c.args), 2) << c.args;
    EXPECT_NE(err_.find(c.message), std::string::npos) << c.args << "\n" << err_;
  }
  // An --env that already names an object gaze1: file:line, nothing written.
  ASSERT_TRUE(write_file_atomic(path("taken.environment"), "# mine\n1 gaze1 0 0 0 1\n"));
  EXPECT_EQ(run(clip() + out + " --infer-gaze --env " + path("taken.environment")), 2);
  EXPECT_NE(err_.find(path("taken.environment") + ":2: object 'gaze1' already exists"),
            std::string::npos)
      << err_;
  EXPECT_FALSE(read_file(path("x.csv")));
}

TEST_F(InferCli, InASceneEachLookLineDirectsItsOwnCharactersGazeAlone) {
  // Two walkers side by side, 60 units apart.
  const std::string asf = test::shared_path("mocap/07-walk.asf");
  const auto scene = [&](const std::string& name, const std::string& env) {
    ASSERT_TRUE(write_file_atomic(path(name), "character a " + asf + " " + amc_ +
                                                  " 0 0 0 0\ncharacter b " + asf + " " + amc_ +
                                                  " 60 0 0 0\nenvironment " + env + "\n"));
  };
  ASSERT_TRUE(write_file_atomic(path("none.environment"), "# nothing\n"));
  scene("pair.scene", "none.environment");
  ASSERT_EQ(run("--scene " + path("pair.scene") + " --infer-gaze --out-dir " + path("inferred") +
                " --out-env " + path("inferred.environment")),
            0)
      << err_;
  auto env = load_environment(path("inferred.environment"));
  ASSERT_TRUE(env) << env.error().str();
  // Every target has its look, naming the character it was inferred for; both have some.
  ASSERT_EQ(env->directives.size(), env->objects.size());
  int of_a = 0, of_b = 0;
  for (const GazeDirective& d : env->directives) {
    EXPECT_EQ(d.kind, DirectiveKind::look);
    EXPECT_TRUE(d.who == "a" || d.who == "b") << d.name << " '" << d.who << "'";
    of_a += d.who == "a";
    of_b += d.who == "b";
  }
  EXPECT_GE(of_a, 2);
  EXPECT_GE(of_b, 2);
  // The written file gives the same eyes; without a's look lines, b's eyes stay the same bytes
  // and a's change.
  const std::string same = " --model natural --keep-head 1 --out-dir ";
  scene("again.scene", "inferred.environment");
  ASSERT_EQ(run("--scene " + path("again.scene") + same + path("again")), 0) << err_;
  EXPECT_EQ(text("again/a-eyes.csv"), text("inferred/a-eyes.csv"));
  EXPECT_EQ(text("again/b-eyes.csv"), text("inferred/b-eyes.csv"));
  std::string without;
  for (const std::string& line : test::split_lines(text("inferred.environment")))
    if (!(line.rfind("look ", 0) == 0 && line.size() > 2 && line.substr(line.size() - 2) == " a"))
      without += line + "\n";
  ASSERT_NE(without, text("inferred.environment"));
  ASSERT_TRUE(write_file_atomic(path("without-a.environment"), without));
  scene("without.scene", "without-a.environment");
  ASSERT_EQ(run("--scene " + path("without.scene") + same + path("without")), 0) << err_;
  EXPECT_EQ(text("without/b-eyes.csv"), text("inferred/b-eyes.csv"));
  EXPECT_NE(text("without/a-eyes.csv"), text("inferred/a-eyes.csv"));
  // A line for a character the scene does not have: file:line.
  ASSERT_TRUE(write_file_atomic(path("zed.environment"), "1 ball 0 60 400 3\nlook 1 9 ball zed\n"));
  scene("zed.scene", "zed.environment");
  EXPECT_EQ(run("--scene " + path("zed.scene") + " --out-dir " + path("zed")), 2);
  EXPECT_NE(err_.find("zed.environment:2: unknown character 'zed' (the scene has"),
            std::string::npos)
      << err_;
}

TEST_F(InferCli, HelpListsTheInferenceFlags) {
  ASSERT_EQ(run("--help"), 0);
  for (const char* flag :
       {"--infer-gaze", "--adjust-head", "--out-env", "--infer-snap", "--infer-onset-velocity",
        "--infer-onset-acceleration", "--infer-settle-velocity", "--infer-min-amplitude",
        "--infer-min-duration", "--infer-min-fixation", "--infer-torso-weight", "--infer-smoothing",
        "--keep-head", "--head-latency"})
    EXPECT_NE(out_.find(flag), std::string::npos) << flag;
}

}  // namespace
}  // namespace glance
