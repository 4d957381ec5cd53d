// glance-cli augment with objects carried by bones (`attach` lines): the points the gaze
// fixates are the carrying bone's end plus the offset in its posed axis frame, for a lone clip
// and for a placed character of a scene; a ranged object is never the target outside its
// frames; every bad attach line exits 2 with file:line: message.

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/matrix.hpp>

#include "core/gaze/head_frame.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/file_io.h"
#include "core/kinematics/pose.h"
#include "core/scene/scene_placement.h"
#include "tests/core/support/cli_fixture.h"
#include "tests/core/support/shared_data.h"
#include "tests/core/support/text.h"

namespace glance {
namespace {

namespace fs = std::filesystem;

// The eye CSV writes 6 decimals: a fixation point is the object's position to half a unit of
// the last one (and the double's own rounding).
constexpr double kCsvRounding = 0.5e-6;

// One row of the eye CSV: frame, state, target, fixation point.
struct EyeRow {
  int frame = 0;
  std::string state, target;
  glm::dvec3 fix{0.0};
};

std::vector<EyeRow> read_eye_rows(const std::string& path) {
  std::vector<EyeRow> rows;
  const auto lines = test::split_lines(read_file(path).value());
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> cells;
    std::size_t b = 0;
    for (int k = 0; k < 6; ++k) {
      const std::size_t e = lines[i].find(',', b);
      cells.push_back(lines[i].substr(b, e - b));
      b = e + 1;
    }
    EyeRow r;
    r.frame = std::stoi(cells[0]);
    r.state = cells[1];
    r.target = cells[2];
    r.fix = {std::stod(cells[3]), std::stod(cells[4]), std::stod(cells[5])};
    rows.push_back(r);
  }
  return rows;
}

// The shortest text that reads back as `v`.
std::string num(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
std::string vec(const glm::dvec3& v) { return num(v.x) + " " + num(v.y) + " " + num(v.z); }

class AttachCli : public test::CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    asf_ = test::shared_path("mocap/07-walk.asf");
    amc_ = test::shared_path("mocap/07_05-walk.amc");
    skeleton_ = load_asf(asf_).value();
    motion_ = load_amc(amc_, skeleton_).value();
    head_ = build_head_frame(skeleton_, GazeParams{}).value();
  }
  // An offset, in the head bone's axis frame R·C, that puts an object `lengths` head lengths
  // ahead of the head's end and a little to its left.
  glm::dvec3 ahead_of_head(double lengths) const {
    const glm::dvec3 local = lengths * head_.length * (head_.forward + 0.2 * head_.left);
    return skeleton_.axis_inverse(head_.bone) * local;
  }
  // An offset, in the axis frame R·C of `bone`, that puts an object `lengths` head lengths
  // ahead of the head's end at the clip's first frame.
  glm::dvec3 ahead_at_start(const std::string& bone, double lengths) const {
    const int b = skeleton_.find(bone);
    Pose pose;
    pose.resize(skeleton_.bone_count());
    compute_pose(skeleton_, motion_.frame(0), motion_.angle_scale(), pose);
    const int h = head_.bone;
    const glm::dvec3 target = pose.end[h] + pose.frame[h] * ahead_of_head(lengths);
    return glm::transpose(pose.frame[b]) * (target - pose.end[b]);
  }
  // Where bone `bone` carries `offset` at every clip frame, by forward kinematics here, placed.
  std::vector<glm::dvec3> carried(const std::string& bone, const glm::dvec3& offset,
                                  const ScenePlacement& placement = {}) const {
    const int b = skeleton_.find(bone);
    Pose pose;
    pose.resize(skeleton_.bone_count());
    std::vector<glm::dvec3> path;
    for (int f = 0; f < motion_.frame_count(); ++f) {
      compute_pose(skeleton_, motion_.frame(f), motion_.angle_scale(), pose);
      path.push_back(placement.to_world(pose.end[b] + pose.frame[b] * offset));
    }
    return path;
  }
  std::string clip_args(const std::string& env) const {
    return "--asf " + asf_ + " --amc " + amc_ + " --env " + env + " --out-eyes " +
           path("eyes.csv") + " --out-amc " + path("out.amc");
  }
  std::string write(const std::string& name, const std::string& text) {
    EXPECT_TRUE(write_file_atomic(path(name), text));
    return path(name);
  }
  // Every row fixating `name` is at `want`; returns how many there are.
  int expect_fixations(const std::vector<EyeRow>& rows, const std::string& name,
                       const std::vector<glm::dvec3>& want) {
    int fixated = 0;
    for (std::size_t f = 0; f < rows.size(); ++f) {
      if (rows[f].target != name) continue;
      ++fixated;
      EXPECT_EQ(rows[f].state, "fixated");
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(rows[f].fix[a], want[f][a], kCsvRounding + 1e-9 * std::abs(want[f][a]))
            << name << " frame " << rows[f].frame << " axis " << a;
    }
    return fixated;
  }

  std::string asf_, amc_;
  Skeleton skeleton_;
  Motion motion_;
  HeadFrame head_;
};

TEST_F(AttachCli, FixationsOnAnAttachedObjectAreTheBoneEndPlusItsOffset) {
  // Carried by the left hand, whose axis frame C is not the identity (an offset taken in R
  // alone would put it elsewhere), 20 head lengths ahead of the head at the start.
  ASSERT_FALSE(skeleton_.axis_is_identity(skeleton_.find("lhand")));
  const glm::dvec3 offset = ahead_at_start("lhand", 20.0);
  const std::string env = write("cup.environment", "attach cup lhand " + vec(offset) + " 0.5\n");
  ASSERT_EQ(run(clip_args(env)), 0) << err_;
  const auto rows = read_eye_rows(path("eyes.csv"));
  ASSERT_EQ(rows.size(), 517u);
  // The hand swings it about, in view and alone: fixated on every frame.
  EXPECT_EQ(expect_fixations(rows, "cup", carried("lhand", offset)), 517);
}

TEST_F(AttachCli, ARangedAttachmentIsNeverTheTargetOutsideItsFrames) {
  const glm::dvec3 offset = ahead_of_head(15.0);
  // The orb exists on AMC frames 200..300 only; a keyed post far ahead is there throughout, so
  // there is always something to look at.
  const std::string env = write("ranged.environment", "attach orb head " + vec(offset) +
                                                          " 1 200 300\n"
                                                          "1 post 0 20 400 4\n"
                                                          "517 post 0 20 400 4\n");
  ASSERT_EQ(run(clip_args(env)), 0) << err_;
  const auto rows = read_eye_rows(path("eyes.csv"));
  ASSERT_EQ(rows.size(), 517u);
  int inside = 0;
  for (const EyeRow& r : rows) {
    if (r.frame < 200 || r.frame > 300)
      EXPECT_NE(r.target, "orb") << "frame " << r.frame;
    else
      inside += r.target == "orb";
  }
  EXPECT_GT(inside, 50);  // it is looked at while it exists
  EXPECT_EQ(expect_fixations(rows, "orb", carried("head", offset)), inside);
}

TEST_F(AttachCli, APlacedCharacterCarriesItsObjectInTheWorld) {
  const glm::dvec3 offset = ahead_of_head(20.0);
  write("orb.environment", "attach orb walker/head " + vec(offset) + " 0.5\n");
  const std::string scene = write("one.scene", "character walker " + asf_ + " " + amc_ +
                                                   " 100 0 -50 90\n"
                                                   "environment orb.environment\n");
  ASSERT_EQ(run("--scene " + scene + " --out-dir " + path("out")), 0) << err_;
  const auto rows = read_eye_rows(path("out/walker-eyes.csv"));
  ASSERT_EQ(rows.size(), 517u);
  const ScenePlacement placed = make_placement({100.0, 0.0, -50.0}, 90.0);
  EXPECT_EQ(expect_fixations(rows, "orb", carried("head", offset, placed)), 517);
}

TEST_F(AttachCli, HelpShowsTheAttachLine) {
  ASSERT_EQ(run("--help"), 0);
  EXPECT_NE(out_.find("'attach <name> <bone> <dx> <dy> <dz> <size> [<first> <last>]'"),
            std::string::npos)
      << out_;
}

TEST_F(AttachCli, BadAttachLinesExitTwoWithFileLineAndMessage) {
  struct Bad {
    std::string text;
    int line;
    std::string message;
  };
  const Bad cases[] = {
      {"1 ball 0 0 0 1\nattach ball lhand 0 0 0 1\n", 2,
       "object 'ball' is keyed (line 1), so it cannot also be attached"},
      {"attach ball lhand 0 0 0 1\n2 ball 0 0 0 1\n", 2,
       "object 'ball' is attached (line 1), so it cannot also have keys"},
      {"attach ball lhand 0 0 0 1\nattach ball rhand 0 0 0 1\n", 2,
       "object 'ball' attached twice (also on line 1)"},
      {"# header\n\nattach ball rhandx 0 0 0 1\n", 3,
       "unknown bone 'rhandx' (skeleton '" + asf_ + "' has no such bone)"},
      {"attach ball bob/rhand 0 0 0 1\n", 1,
       "unknown character 'bob' (the clip's character is '07_05-walk'"},
      {"attach ball lhand 0 0 1\n", 1, "expected 7 fields 'attach <name> <bone> <dx> <dy> <dz>"},
      {"attach ball lhand 0 0 0 1 5\n", 1,
       "or 9 fields 'attach <name> <bone> <dx> <dy> <dz> "
       "<size> <first> <last>', got 8"},
      {"attach ball lhand 0 nan 0 1\n", 1, "expected a finite number for dy, got 'nan'"},
      {"attach ball lhand 0 0 0 1 30 20\n", 1, "first frame 30 is after last frame 20"},
      {"attach ball lhand 0 0 0 -1\n", 1, "size must be >= 0"},
  };
  for (const Bad& c : cases) {
    const std::string env = write("bad.environment", c.text);
    EXPECT_EQ(run(clip_args(env)), 2) << c.text;
    const std::string where = "glance-cli: " + env + ":" + std::to_string(c.line) + ": ";
    EXPECT_EQ(err_.rfind(where, 0), 0u) << c.text << "\n" << err_;
    EXPECT_NE(err_.find(c.message), std::string::npos) << c.text << "\n" << err_;
    EXPECT_FALSE(fs::exists(path("eyes.csv")));
  }
}

TEST_F(AttachCli, BadSceneBonesExitTwoNamingSceneEnvironmentAndLines) {
  const std::string scene = write("s.scene", "# a walker\ncharacter walker " + asf_ + " " + amc_ +
                                                 " 0 0 0 0\nenvironment bad.environment\n");
  const std::string env = path("bad.environment");
  const std::pair<std::string, std::string> cases[] = {
      {"attach ball lhand 0 0 0 1\n",
       "1: expected <character>/<bone> in a scene's environment, got 'lhand'"},
      {"attach ball bob/lhand 0 0 0 1\n", "1: unknown character 'bob' (the scene has walker)"},
      {"\nattach ball walker/lhandx 0 0 0 1\n",
       "2: unknown bone 'lhandx' of character 'walker' (skeleton '" + asf_ + "' has no such bone)"},
  };
  for (const auto& [text, message] : cases) {
    write("bad.environment", text);
    EXPECT_EQ(run("--scene " + scene + " --out-dir " + path("out")), 2) << text;
    EXPECT_EQ(err_, "glance-cli: " + scene + ":3: environment: " + env + ":" + message + "\n")
        << text;
    EXPECT_FALSE(fs::exists(path("out")));
  }
}

}  // namespace
}  // namespace glance
