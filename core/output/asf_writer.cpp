#include "core/output/asf_writer.h"

#include <charconv>
#include <memory>
#include <string>
#include <utility>

#include "core/io/amc_writer.h"
#include "core/io/asf_writer.h"
#include "core/output/eye_bones.h"

namespace glance {

namespace {

Expected<EyeBones> eye_bones_of(const OutputContext& c) {
  return make_eye_bones(c.who().skeleton, c.who().params, c.metres_per_unit(c.character));
}

void append_number(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

FileContent write_asf_with_eyes(const OutputContext& c) {
  auto bones = eye_bones_of(c);
  // The gaze already ran on this skeleton, so its head frame exists; only a bone already
  // called like an eye bone stops the export, and the file then says why.
  if (!bones) return FileContent::of_text("# no eye bones: " + bones.error().str() + "\n");
  return FileContent::of_text(format_asf(bones->desc));
}

FileContent write_amc_with_eyes(const OutputContext& c) {
  const Motion& motion = c.motion();
  const Skeleton& skeleton = c.who().skeleton;
  auto bones = eye_bones_of(c);
  if (!bones) return amc_file_content(motion, skeleton, {}, 0, c.ready());
  // The eye lines are made while the file is written: what they need lives with them.
  struct EyeLines {
    EyeBones bones;
    EyeAngles angles;
    EyeLines(EyeBones b, const Skeleton& s, double scale)
        : bones(std::move(b)), angles(bones, s, scale) {}
  };
  auto eyes = std::make_shared<EyeLines>(std::move(*bones), skeleton, motion.angle_scale());
  const CharacterGaze& gaze = c.gaze();
  const ScenePlacement& placement = c.who().placement;
  const AmcFrameLines eye_lines = [eyes, &gaze, &placement, &motion](int f, std::string_view eol,
                                                                     std::string& out) {
    glm::dvec3 dir[2] = {glm::dvec3(0.0, 0.0, 0.0), glm::dvec3(0.0, 0.0, 0.0)};
    if (f < gaze.track.frame_count)
      for (int e = 0; e < 2; ++e)
        dir[e] = placement.dir_to_local(gaze.track.eye_dir[e][static_cast<std::size_t>(f)]);
    double values[2][3];
    eyes->angles.solve(motion.frame(f), dir, values);
    for (int e = 0; e < 2; ++e) {
      out.append(kEyeBoneNames[e]);
      for (double v : values[e]) {
        out.push_back(' ');
        append_number(out, v);
      }
      out.append(eol);
    }
  };
  // Room for the clip's own rewritten lines and two eye lines a frame.
  return amc_file_content(motion, skeleton, eye_lines, 512, c.ready());
}

}  // namespace glance
