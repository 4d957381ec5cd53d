// glance-cli inspect: what a skeleton (and optionally a clip) holds.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "args.h"
#include "clip_loader.h"
#include "commands.h"

namespace glance::cli {

namespace {

const char* kHelp =
    "usage: glance-cli inspect FILE.asf [FILE.amc] [--json] [--fps 120]\n"
    "\n"
    "Lists the skeleton's bones (parent, dofs, length), units, hierarchy depth and, with a\n"
    "motion, its frame count, duration at --fps frames per second (default 120) and the\n"
    "range of every channel. --json prints the same as one JSON object.\n";

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out.push_back('\\');
      out.push_back(static_cast<char>(c));
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out.push_back(static_cast<char>(c));
    }
  }
  return out + "\"";
}

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "\"inf\"" : "\"-inf\"";
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string dof_list(const std::vector<Dof>& dofs) {
  std::string s;
  for (Dof d : dofs) s += (s.empty() ? "" : " ") + std::string(dof_name(d));
  return s;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
};

}  // namespace

int run_inspect(int argc, char** argv) {
  Args args({"fps"}, {"json", "help"});
  if (!args.parse(argc, argv, 2)) {
    report("inspect: " + args.error());
    std::fputs(kHelp, stderr);
    return 2;
  }
  if (args.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const auto& pos = args.positional();
  if (pos.empty() || pos.size() > 2) {
    report("inspect: expected FILE.asf [FILE.amc]");
    std::fputs(kHelp, stderr);
    return 2;
  }
  double fps;
  if (!args.number("fps", 120.0, fps) || fps <= 0) {
    report("inspect: " +
           (args.error().empty() ? std::string("--fps must be positive") : args.error()));
    return 2;
  }
  auto skeleton = load_skeleton_or_report(pos[0]);
  if (!skeleton) return 2;
  std::optional<Motion> motion;
  if (pos.size() == 2) {
    motion = load_motion_or_report(pos[1], *skeleton);
    if (!motion) return 2;
  }
  const Skeleton& sk = *skeleton;
  const SkeletonDesc& d = sk.desc();
  std::vector<Range> ranges(sk.channel_count());
  if (motion) {
    for (int f = 0; f < motion->frame_count(); ++f) {
      const double* v = motion->frame(f);
      for (int c = 0; c < sk.channel_count(); ++c) {
        ranges[c].lo = std::min(ranges[c].lo, v[c]);
        ranges[c].hi = std::max(ranges[c].hi, v[c]);
      }
    }
  }
  int dof_bones = 0;
  for (int b = 0; b < sk.bone_count(); ++b) dof_bones += sk.channels(b).count > 0 ? 1 : 0;
  std::string mass = d.units.mass_word.empty() ? num(d.units.mass) : d.units.mass_word;
  std::string length = d.units.length_word.empty() ? num(d.units.length) : d.units.length_word;
  std::string angle = d.units.angle == AngleUnit::degrees ? "deg" : "rad";
  double duration = motion ? motion->frame_count() / fps : 0.0;

  std::string o;
  if (args.has("json")) {
    o += "{\n  \"skeleton\": " + json_string(pos[0]) + ",\n";
    o += "  \"name\": " + json_string(d.name) + ",\n  \"version\": " + json_string(d.version) +
         ",\n";
    o += "  \"units\": {\"mass\": " + (d.units.mass_word.empty() ? mass : json_string(mass)) +
         ", \"length\": " + (d.units.length_word.empty() ? length : json_string(length)) +
         ", \"angle\": " + json_string(angle) + "},\n";
    o += "  \"bone_count\": " + std::to_string(sk.bone_count()) + ",\n";
    o += "  \"bones_with_dofs\": " + std::to_string(dof_bones) + ",\n";
    o += "  \"channel_count\": " + std::to_string(sk.channel_count()) + ",\n";
    o += "  \"hierarchy_depth\": " + std::to_string(sk.depth()) + ",\n  \"bones\": [\n";
    for (int b = 0; b < sk.bone_count(); ++b) {
      o += "    {\"name\": " + json_string(sk.name(b)) + ", \"parent\": " +
           (sk.parent(b) < 0 ? std::string("null") : json_string(sk.name(sk.parent(b)))) +
           ", \"length\": " + num(sk.length(b)) + ", \"dofs\": [";
      for (size_t i = 0; i < sk.dofs(b).size(); ++i)
        o += (i ? ", " : "") + json_string(std::string(dof_name(sk.dofs(b)[i])));
      o += "]}";
      o += b + 1 < sk.bone_count() ? ",\n" : "\n";
    }
    o += "  ]";
    if (motion) {
      o += ",\n  \"motion\": " + json_string(pos[1]) + ",\n";
      o += "  \"frame_count\": " + std::to_string(motion->frame_count()) + ",\n";
      o += "  \"first_frame\": " + std::to_string(motion->frame_numbers.front()) + ",\n";
      o += "  \"last_frame\": " + std::to_string(motion->frame_numbers.back()) + ",\n";
      o += "  \"fps\": " + num(fps) + ",\n  \"duration_s\": " + num(duration) + ",\n";
      o += "  \"angle_unit\": " +
           json_string(motion->angle_unit == AngleUnit::degrees ? "deg" : "rad") + ",\n";
      o += "  \"warnings\": [";
      for (size_t i = 0; i < motion->warnings.size(); ++i)
        o += (i ? ", " : "") + json_string(motion->warnings[i]);
      o += "],\n  \"channels\": [\n";
      for (int c = 0; c < sk.channel_count(); ++c) {
        o += "    {\"channel\": " + json_string(sk.channel_label(c)) +
             ", \"min\": " + num(ranges[c].lo) + ", \"max\": " + num(ranges[c].hi) + "}";
        o += c + 1 < sk.channel_count() ? ",\n" : "\n";
      }
      o += "  ]";
    }
    o += "\n}\n";
  } else {
    char buf[512];
    o += "skeleton   " + pos[0] + "\n";
    o += "name       " + d.name + " (version " + d.version + ")\n";
    o += "units      mass " + mass + ", length " + length + ", angle " + angle + "\n";
    std::snprintf(buf, sizeof buf,
                  "bones      %d (%d with dofs), %d channels, hierarchy depth %d\n",
                  sk.bone_count(), dof_bones, sk.channel_count(), sk.depth());
    o += buf;
    for (int b = 0; b < sk.bone_count(); ++b) {
      std::snprintf(buf, sizeof buf, "  %-14s parent %-14s length %-10.6g dof %s\n",
                    sk.name(b).c_str(), sk.parent(b) < 0 ? "-" : sk.name(sk.parent(b)).c_str(),
                    sk.length(b), sk.dofs(b).empty() ? "-" : dof_list(sk.dofs(b)).c_str());
      o += buf;
    }
    if (motion) {
      o += "motion     " + pos[1] + "\n";
      std::snprintf(buf, sizeof buf, "frames     %d (%d..%d), %.3f s at %g fps, angles in %s\n",
                    motion->frame_count(), motion->frame_numbers.front(),
                    motion->frame_numbers.back(), duration, fps,
                    motion->angle_unit == AngleUnit::degrees ? "degrees" : "radians");
      o += buf;
      for (const std::string& w : motion->warnings) o += "warning    " + w + "\n";
      o += "channel ranges\n";
      for (int c = 0; c < sk.channel_count(); ++c) {
        std::snprintf(buf, sizeof buf, "  %-18s %12.6f .. %12.6f\n", sk.channel_label(c).c_str(),
                      ranges[c].lo, ranges[c].hi);
        o += buf;
      }
    }
  }
  std::fwrite(o.data(), 1, o.size(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

}  // namespace glance::cli
