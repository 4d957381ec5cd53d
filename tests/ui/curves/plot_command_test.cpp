// glance-cli plot end to end: the PNG has the requested size, each curve's pixels sit where
// its values map (the layout computed here from the same track), each target's bar has its
// object's viewport colour, --frames zooms, --infer-gaze shades each detected shift in its
// columns (and nothing without it), and bad input exits 2 with a message.

#include <gtest/gtest.h>

#include <png.h>

#include <cmath>
#include <fstream>

#include "core/gaze/infer/scene_inference.h"
#include "core/scene/scene_loader.h"
#include "tests/core/support/cli_fixture.h"
#include "tests/core/support/shared_data.h"
#include "tests/ui/curves/martial_arts_scene.h"
#include "ui/curves/curve_layout.h"
#include "ui/curves/curve_panel_draw.h"
#include "ui/curves/curve_track.h"
#include "ui/render/panel_font.h"
#include "ui/scene/scene_draw.h"

namespace glance::curves {
namespace {

const std::string kDemo = std::string(GLANCE_SOURCE_DIR) + "/assets/demo/";
const std::string kDemoArgs = "--asf " + kDemo + "glance-demo.asf --amc " + kDemo +
                              "stick-swing.amc --env " + kDemo + "stick-ball.environment";

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  glm::ivec4 at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

bool read_png(const std::string& path, Image& out) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return false;
  image.format = PNG_FORMAT_RGBA;
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) return false;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  return true;
}

glm::ivec4 bytes(const glm::vec4& c) { return glm::ivec4(glm::round(c * 255.0f)); }

bool close(const glm::ivec4& a, const glm::ivec4& b, int tolerance = 2) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(a[i] - b[i]) > tolerance) return false;
  return true;
}

// Whether a pixel of colour `c` lies within `r` pixels of (x, y).
bool colour_near(const Image& img, float x, float y, const glm::vec4& c, int r = 1) {
  const int cx = static_cast<int>(std::floor(x)), cy = static_cast<int>(std::floor(y));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int px = cx + dx, py = cy + dy;
      if (px >= 0 && py >= 0 && px < img.width && py < img.height &&
          close(img.at(px, py), bytes(c)))
        return true;
    }
  return false;
}

class Plot : public test::CliFixture {
 protected:
  // The track glance-cli plot draws for the demo, computed here through the same code.
  CurveTrack demo_track(GazeModel model) {
    GazeParams p;
    p.model = model;
    auto scene = load_scene(SceneFiles{kDemo + "glance-demo.asf", kDemo + "stick-swing.amc",
                                       kDemo + "stick-ball.environment"},
                            {p});
    EXPECT_TRUE(scene.ok());
    CurveTrack track;
    EXPECT_TRUE(compute_curve_track(*scene, 0, track).ok());
    return track;
  }
  int plot(const std::string& extra, Image& img) {
    const int rc = run_command("plot", kDemoArgs + " --out " + path("curves.png") + " " + extra);
    if (rc == 0) {
      EXPECT_TRUE(read_png(path("curves.png"), img));
    }
    return rc;
  }
};

TEST_F(Plot, ImageHasTheRequestedSizeOrTheDefault) {
  Image img;
  ASSERT_EQ(plot("--width 900 --height 420", img), 0) << err_;
  EXPECT_EQ(img.width, 900);
  EXPECT_EQ(img.height, 420);
  ASSERT_EQ(plot("", img), 0) << err_;
  EXPECT_EQ(img.width, 1600);
  EXPECT_EQ(img.height, 600);
  EXPECT_TRUE(close(img.at(1, 1), bytes(colors::background)));
}

TEST_F(Plot, CurvePixelsSitWhereTheirValuesMap) {
  for (GazeModel model : {GazeModel::thesis, GazeModel::natural}) {
    SCOPED_TRACE(std::string(gaze_model_name(model)));
    Image img;
    ASSERT_EQ(plot("--model " + std::string(gaze_model_name(model)), img), 0) << err_;
    const CurveTrack track = demo_track(model);
    CurveLayout layout;
    layout_curves(track, {-0.5, track.frame_count - 0.5}, 1600, 600, layout);
    int checked = 0, missing = 0;
    for (const Lane& lane : layout.lanes) {
      const std::vector<double>* yaw = nullptr;
      if (lane.kind == LaneKind::head_added) yaw = &track.added_yaw;
      if (lane.kind == LaneKind::left_eye) yaw = &track.eye_yaw[0];
      if (lane.kind == LaneKind::world_yaw) yaw = &track.world_yaw[1];
      if (!yaw) continue;
      for (int f = 20; f < track.frame_count - 20; f += 23) {
        const float x = layout.x_of_frame(f), y = layout.y_of_value(lane, (*yaw)[f]);
        ++checked;
        missing += !colour_near(img, x, y, colors::yaw, 2);
      }
    }
    if (model == GazeModel::natural) {
      const int l = [&] {
        for (std::size_t i = 0; i < layout.lanes.size(); ++i)
          if (layout.lanes[i].kind == LaneKind::blink) return static_cast<int>(i);
        return -1;
      }();
      ASSERT_GE(l, 0) << "the natural model has a blink lane";
      for (int f = 20; f < track.frame_count - 20; f += 23, ++checked)
        missing +=
            !colour_near(img, layout.x_of_frame(f),
                         layout.y_of_value(layout.lanes[l], track.blink[f]), colors::blink, 2);
    }
    // Another curve drawn over a point may hide it; nearly all must show.
    EXPECT_GT(checked, 60);
    EXPECT_LE(missing, checked / 20) << missing << " of " << checked;
    // And a point away from its curve has none of its colour: the ramp's value 60 degrees off.
    const Lane& added = layout.lanes[0];
    int stray = 0;
    for (int f = 20; f < track.frame_count - 20; f += 23) {
      const double off = track.added_yaw[f] > 0 ? added.lo * 0.9 : added.hi * 0.9;
      const bool pitch_there = std::abs(layout.y_of_value(added, track.added_pitch[f]) -
                                        layout.y_of_value(added, off)) < 4;
      if (!pitch_there)
        stray += colour_near(img, layout.x_of_frame(f), layout.y_of_value(added, off), colors::yaw);
    }
    EXPECT_EQ(stray, 0);
  }
}

TEST_F(Plot, BarsHaveTheirObjectsColours) {
  Image img;
  ASSERT_EQ(plot("--model natural", img), 0) << err_;
  const CurveTrack track = demo_track(GazeModel::natural);
  CurveLayout layout;
  layout_curves(track, {-0.5, track.frame_count - 0.5}, 1600, 600, layout);
  int bars = 0;
  for (std::size_t t = 0; t < track.targets.size(); ++t) {
    const TargetRow& row = track.targets[t];
    EXPECT_EQ(row.color, scene::object_color(static_cast<int>(t))) << "the viewport's colour";
    const Lane& lane = layout.lanes[static_cast<std::size_t>(layout.lane_of_target(t))];
    const int y = static_cast<int>(0.5f * (lane.top + lane.bottom));
    for (const FrameSpan& s : row.fixated) {
      if (s.last - s.first < 12) continue;
      const int x = static_cast<int>(layout.x_of_frame(0.5 * (s.first + s.last)));
      EXPECT_TRUE(close(img.at(x, y), bytes(row.color), 1))
          << row.name << " at " << x << "," << y << ": " << img.at(x, y).x << " " << img.at(x, y).y
          << " " << img.at(x, y).z;
      ++bars;
    }
    // Before its first bar (or anywhere when it has none), the row is the row's background.
    const int before = row.fixated.empty() ? track.frame_count / 2 : row.fixated.front().first - 5;
    if (before > 0) {
      EXPECT_FALSE(
          close(img.at(static_cast<int>(layout.x_of_frame(before)), y), bytes(row.color), 10))
          << row.name;
    }
  }
  EXPECT_GE(bars, 2) << "the demo fixates the lamp and the ball";
}

TEST_F(Plot, TextIsThePanelFontsGlyphs) {
  Image img;
  ASSERT_EQ(plot("--width 900 --height 420", img), 0) << err_;
  const CurveTrack track = demo_track(GazeModel::thesis);
  CurveLayout layout;
  layout_curves(track, {-0.5, track.frame_count - 0.5}, 900, 420, layout);
  // "time (s)" starts at (6, axis_top + 4): each of its first glyphs' pixels is the dim text
  // colour over the background, by the glyph's coverage.
  const int x0 = 6, y0 = static_cast<int>(layout.axis_top) + 4;
  int inked = 0;
  for (int i = 0; i < 4; ++i) {
    const int g = render::PanelFont::glyph_of(static_cast<unsigned char>("time"[i]));
    for (int y = 0; y < render::PanelFont::kCellHeight; ++y)
      for (int x = 0; x < render::PanelFont::kCellWidth; ++x) {
        const float a = render::PanelFont::coverage(g, x, y) / 255.0f;
        const glm::vec4 want = colors::background + (colors::dim_text - colors::background) * a;
        const glm::ivec4 got = img.at(x0 + i * render::PanelFont::kCellWidth + x, y0 + y);
        EXPECT_TRUE(close(got, bytes(want), 2)) << "glyph " << i << " pixel " << x << "," << y;
        inked += a > 0.5f;
      }
  }
  EXPECT_GT(inked, 20);
}

TEST_F(Plot, FramesZoomOntoARange) {
  Image img;
  ASSERT_EQ(plot("--frames 201:300 --model thesis", img), 0) << err_;
  const CurveTrack track = demo_track(GazeModel::thesis);
  CurveLayout layout;
  layout_curves(track, {199.5, 299.5}, 1600, 600, layout);  // AMC 201..300 = frames 200..299
  const Lane& lane = layout.lanes[0];
  int missing = 0;
  for (int f = 202; f < 298; f += 4)
    missing += !colour_near(img, layout.x_of_frame(f), layout.y_of_value(lane, track.added_yaw[f]),
                            colors::yaw, 2);
  EXPECT_LE(missing, 1);
}

TEST_F(Plot, BadInputExitsTwoWithAMessage) {
  Image img;
  EXPECT_EQ(run_command("plot", kDemoArgs), 2);
  EXPECT_NE(err_.find("needs --out"), std::string::npos) << err_;
  EXPECT_EQ(plot("--frames 300:200", img), 2);
  EXPECT_NE(err_.find("--frames: expected A:B"), std::string::npos) << err_;
  EXPECT_EQ(plot("--frames 1:9999", img), 2);
  EXPECT_NE(err_.find("no frame numbered 9999"), std::string::npos) << err_;
  EXPECT_EQ(plot("--width 10", img), 2);
  EXPECT_EQ(plot("--character bob", img), 2);
  EXPECT_NE(err_.find("--character needs --scene"), std::string::npos) << err_;
  EXPECT_EQ(plot("--k 7", img), 2);
  // The output may not be an input.
  EXPECT_EQ(run_command("plot", kDemoArgs + " --out " + kDemo + "stick-ball.environment"), 2);
  EXPECT_NE(err_.find("is an input"), std::string::npos) << err_;
  // A bad environment line names its file and line.
  std::ofstream(path("bad.environment")) << "1 cup 1 2 3 4\n1 cup 1 2\n";
  EXPECT_EQ(run_command("plot", "--asf " + kDemo + "glance-demo.asf --amc " + kDemo +
                                    "stick-swing.amc --env " + path("bad.environment") + " --out " +
                                    path("x.png")),
            2);
  EXPECT_NE(err_.find("bad.environment:2:"), std::string::npos) << err_;
  EXPECT_FALSE(std::filesystem::exists(path("x.png")));
  EXPECT_EQ(run_command("plot", "--help"), 0);
  EXPECT_NE(out_.find("--frames A:B"), std::string::npos);
}

TEST_F(Plot, SceneCharactersByName) {
  Image img;
  const std::string scene = kDemo + "street.scene";
  ASSERT_EQ(run_command("plot", "--scene " + scene + " --out " + path("s.png") +
                                    " --width 800 --height 500"),
            0)
      << err_;
  ASSERT_TRUE(read_png(path("s.png"), img));
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(
      run_command("plot", "--scene " + scene + " --out " + path("s.png") + " --character nobody"),
      2);
  EXPECT_NE(err_.find("no character 'nobody'"), std::string::npos) << err_;
}

// `src` blended over opaque `dst`, as the panel renderer blends.
glm::vec4 over(const glm::vec4& dst, const glm::vec4& src) {
  return glm::vec4(glm::vec3(dst) * (1.0f - src.w) + glm::vec3(src) * src.w, 1.0f);
}

// Whether column x or one of its neighbours has colour `c` at row y (a vertical time grid
// line may cross one column).
bool colour_in_columns(const Image& img, float x, int y, const glm::vec4& c) {
  const int cx = static_cast<int>(std::floor(x));
  for (int px : {cx - 1, cx, cx + 1})
    if (px >= 0 && px < img.width && close(img.at(px, y), bytes(c), 3)) return true;
  return false;
}

TEST_F(Plot, InferredShiftsAreBandsInTheirColumns) {
  const std::string clip = "--asf " + test::shared_path("mocap/135-martialArts.asf") + " --amc " +
                           test::shared_path("mocap/135_06-martialArts.amc");
  Image inferred, plain;
  ASSERT_EQ(run_command("plot", clip + " --infer-gaze --out " + path("i.png")), 0) << err_;
  ASSERT_TRUE(read_png(path("i.png"), inferred));
  ASSERT_EQ(run_command("plot", clip + " --model natural --keep-head 1 --out " + path("p.png")), 0)
      << err_;
  ASSERT_TRUE(read_png(path("p.png"), plain));
  // The track plot draws, computed here: the clip as --infer-gaze loads it, inferred.
  Scene scene = test_clips::martial_arts_for_inference();
  CurveTrack before;  // what the plain plot draws
  ASSERT_TRUE(compute_curve_track(scene, 0, before).ok());
  ASSERT_TRUE(add_inferred_gaze(scene).ok());
  CurveTrack track;
  ASSERT_TRUE(compute_curve_track(scene, 0, track).ok());
  ASSERT_TRUE(track.inferred);
  ASSERT_GE(track.shifts.size(), 10u);
  CurveLayout layout, plain_layout;
  layout_curves(track, {-0.5, track.frame_count - 0.5}, 1600, 600, layout);
  layout_curves(before, {-0.5, before.frame_count - 0.5}, 1600, 600, plain_layout);
  // The gap under the first lane: the band over the background, or the background alone.
  const int gap = static_cast<int>(layout.lanes[0].bottom) + 1;
  const int plain_gap = static_cast<int>(plain_layout.lanes[0].bottom) + 1;
  const glm::vec4 band = over(colors::background, colors::shift_band);
  int inside = 0, outside = 0;
  for (std::size_t k = 0; k < track.shifts.size(); ++k) {
    const FrameSpan& s = track.shifts[k].frames;
    const float x0 = layout.x_of_frame(s.first - 0.5), x1 = layout.x_of_frame(s.last + 0.5);
    if (x1 - x0 >= 4) {
      EXPECT_TRUE(colour_in_columns(inferred, 0.5f * (x0 + x1), gap, band)) << "shift " << k;
      EXPECT_TRUE(colour_in_columns(plain, 0.5f * (x0 + x1), plain_gap, colors::background))
          << "no band without the inference, shift " << k;
      ++inside;
    }
    // Halfway to the next shift there is none.
    if (k + 1 < track.shifts.size()) {
      const float next = layout.x_of_frame(track.shifts[k + 1].frames.first - 0.5);
      if (next - x1 >= 4) {
        EXPECT_TRUE(colour_in_columns(inferred, 0.5f * (x1 + next), gap, colors::background))
            << "after shift " << k;
        ++outside;
      }
    }
  }
  EXPECT_GE(inside, 10);
  EXPECT_GE(outside, 5);
  // The speed lane: the detector's speed where its values map, the onset threshold across.
  const Lane& lane = layout.lanes[static_cast<std::size_t>(layout.lane_of(LaneKind::head_speed))];
  int checked = 0, missing = 0;
  for (int f = 10; f < track.frame_count - 10; f += 17, ++checked)
    missing += !colour_near(inferred, layout.x_of_frame(f),
                            layout.y_of_value(lane, track.shift_speed[f]), colors::shift_speed, 2);
  EXPECT_GT(checked, 100);
  EXPECT_LE(missing, checked / 20) << missing << " of " << checked;
  const float threshold = std::round(layout.y_of_value(lane, track.onset_velocity)) + 0.5f;
  int on_line = 0, columns = 0;
  for (int f = 10; f < track.frame_count - 10; f += 17) {
    if (std::abs(layout.y_of_value(lane, track.shift_speed[f]) - threshold) < 6) continue;
    const glm::vec4 under =
        shift_at(track, f) >= 0 ? over(colors::lane, colors::shift_band) : colors::lane;
    ++columns;
    on_line += colour_in_columns(inferred, layout.x_of_frame(f), static_cast<int>(threshold),
                                 over(under, colors::onset_threshold));
  }
  EXPECT_GT(columns, 50);
  EXPECT_GE(on_line, columns * 9 / 10) << on_line << " of " << columns;
}

TEST_F(Plot, InferGazeFlagsAreChecked) {
  Image img;
  EXPECT_EQ(plot("--adjust-head", img), 2);
  EXPECT_NE(err_.find("--adjust-head needs --infer-gaze"), std::string::npos) << err_;
  EXPECT_EQ(plot("--infer-gaze --model thesis", img), 2);
  EXPECT_NE(err_.find("--infer-gaze gazes with the natural model"), std::string::npos) << err_;
  EXPECT_EQ(run_command("plot", "--help"), 0);
  EXPECT_NE(out_.find("--infer-gaze"), std::string::npos);
}

}  // namespace
}  // namespace glance::curves
