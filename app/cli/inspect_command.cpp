// glance-cli inspect: what a skeleton (and optionally a clip) holds.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <utility>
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

// What the command line asks for.
struct Request {
  std::string asf;
  std::optional<std::string> amc;
  bool json = false;
  double fps = 120.0;
};

// The skeleton and the optional motion, loaded.
struct Clip {
  Skeleton skeleton;
  std::optional<Motion> motion;
};

// What both the text and the JSON output report beyond the skeleton's own accessors.
struct Summary {
  std::vector<Range> ranges;  // per channel (left at +-infinity without a motion)
  int dof_bones = 0;
  std::string mass, length, angle;  // units as written, or their numbers
  double duration = 0.0;            // seconds at the requested fps
};

// Parses the command line into `request`; otherwise returns the exit status (0 for --help).
std::optional<int> parse_request(int argc, char** argv, Request& request) {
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
  if (!args.number("fps", 120.0, request.fps) || request.fps <= 0) {
    report("inspect: " +
           (args.error().empty() ? std::string("--fps must be positive") : args.error()));
    return 2;
  }
  request.asf = pos[0];
  if (pos.size() == 2) request.amc = pos[1];
  request.json = args.has("json");
  return std::nullopt;
}

// Loads the request's files, reporting any failure.
std::optional<Clip> load_clip(const Request& request) {
  auto skeleton = load_skeleton_or_report(request.asf);
  if (!skeleton) return std::nullopt;
  Clip clip{std::move(*skeleton), std::nullopt};
  if (request.amc) {
    clip.motion = load_motion_or_report(*request.amc, clip.skeleton);
    if (!clip.motion) return std::nullopt;
  }
  return clip;
}

std::vector<Range> channel_ranges(const Skeleton& sk, const std::optional<Motion>& motion) {
  std::vector<Range> ranges(sk.channel_count());
  if (!motion) return ranges;
  for (int f = 0; f < motion->frame_count(); ++f) {
    const double* v = motion->frame(f);
    for (int c = 0; c < sk.channel_count(); ++c) {
      ranges[c].lo = std::min(ranges[c].lo, v[c]);
      ranges[c].hi = std::max(ranges[c].hi, v[c]);
    }
  }
  return ranges;
}

Summary summarize(const Clip& clip, double fps) {
  const Skeleton& sk = clip.skeleton;
  const AsfUnits& units = sk.desc().units;
  Summary s;
  s.ranges = channel_ranges(sk, clip.motion);
  for (int b = 0; b < sk.bone_count(); ++b) s.dof_bones += sk.channels(b).count > 0 ? 1 : 0;
  s.mass = units.mass_word.empty() ? num(units.mass) : units.mass_word;
  s.length = units.length_word.empty() ? num(units.length) : units.length_word;
  s.angle = units.angle == AngleUnit::degrees ? "deg" : "rad";
  s.duration = clip.motion ? clip.motion->frame_count() / fps : 0.0;
  return s;
}

void append_json_skeleton(std::string& o, const Request& request, const Skeleton& sk,
                          const Summary& s) {
  const SkeletonDesc& d = sk.desc();
  o += "{\n  \"skeleton\": " + json_string(request.asf) + ",\n";
  o += "  \"name\": " + json_string(d.name) + ",\n  \"version\": " + json_string(d.version) + ",\n";
  o += "  \"units\": {\"mass\": " + (d.units.mass_word.empty() ? s.mass : json_string(s.mass)) +
       ", \"length\": " + (d.units.length_word.empty() ? s.length : json_string(s.length)) +
       ", \"angle\": " + json_string(s.angle) + "},\n";
  o += "  \"bone_count\": " + std::to_string(sk.bone_count()) + ",\n";
  o += "  \"bones_with_dofs\": " + std::to_string(s.dof_bones) + ",\n";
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
}

void append_json_motion(std::string& o, const Request& request, const Skeleton& sk,
                        const Motion& motion, const Summary& s) {
  o += ",\n  \"motion\": " + json_string(*request.amc) + ",\n";
  o += "  \"frame_count\": " + std::to_string(motion.frame_count()) + ",\n";
  o += "  \"first_frame\": " + std::to_string(motion.frame_numbers.front()) + ",\n";
  o += "  \"last_frame\": " + std::to_string(motion.frame_numbers.back()) + ",\n";
  o += "  \"fps\": " + num(request.fps) + ",\n  \"duration_s\": " + num(s.duration) + ",\n";
  o += "  \"angle_unit\": " + json_string(motion.angle_unit == AngleUnit::degrees ? "deg" : "rad") +
       ",\n";
  o += "  \"warnings\": [";
  for (size_t i = 0; i < motion.warnings.size(); ++i)
    o += (i ? ", " : "") + json_string(motion.warnings[i]);
  o += "],\n  \"channels\": [\n";
  for (int c = 0; c < sk.channel_count(); ++c) {
    o += "    {\"channel\": " + json_string(sk.channel_label(c)) +
         ", \"min\": " + num(s.ranges[c].lo) + ", \"max\": " + num(s.ranges[c].hi) + "}";
    o += c + 1 < sk.channel_count() ? ",\n" : "\n";
  }
  o += "  ]";
}

std::string json_report(const Request& request, const Clip& clip, const Summary& s) {
  std::string o;
  append_json_skeleton(o, request, clip.skeleton, s);
  if (clip.motion) append_json_motion(o, request, clip.skeleton, *clip.motion, s);
  o += "\n}\n";
  return o;
}

void append_text_skeleton(std::string& o, const Request& request, const Skeleton& sk,
                          const Summary& s) {
  const SkeletonDesc& d = sk.desc();
  char buf[512];
  o += "skeleton   " + request.asf + "\n";
  o += "name       " + d.name + " (version " + d.version + ")\n";
  o += "units      mass " + s.mass + ", length " + s.length + ", angle " + s.angle + "\n";
  std::snprintf(buf, sizeof buf, "bones      %d (%d with dofs), %d channels, hierarchy depth %d\n",
                sk.bone_count(), s.dof_bones, sk.channel_count(), sk.depth());
  o += buf;
  for (int b = 0; b < sk.bone_count(); ++b) {
    std::snprintf(buf, sizeof buf, "  %-14s parent %-14s length %-10.6g dof %s\n",
                  sk.name(b).c_str(), sk.parent(b) < 0 ? "-" : sk.name(sk.parent(b)).c_str(),
                  sk.length(b), sk.dofs(b).empty() ? "-" : dof_list(sk.dofs(b)).c_str());
    o += buf;
  }
}

void append_text_motion(std::string& o, const Request& request, const Skeleton& sk,
                        const Motion& motion, const Summary& s) {
  char buf[512];
  o += "motion     " + *request.amc + "\n";
  std::snprintf(buf, sizeof buf, "frames     %d (%d..%d), %.3f s at %g fps, angles in %s\n",
                motion.frame_count(), motion.frame_numbers.front(), motion.frame_numbers.back(),
                s.duration, request.fps,
                motion.angle_unit == AngleUnit::degrees ? "degrees" : "radians");
  o += buf;
  for (const std::string& w : motion.warnings) o += "warning    " + w + "\n";
  o += "channel ranges\n";
  for (int c = 0; c < sk.channel_count(); ++c) {
    std::snprintf(buf, sizeof buf, "  %-18s %12.6f .. %12.6f\n", sk.channel_label(c).c_str(),
                  s.ranges[c].lo, s.ranges[c].hi);
    o += buf;
  }
}

std::string text_report(const Request& request, const Clip& clip, const Summary& s) {
  std::string o;
  append_text_skeleton(o, request, clip.skeleton, s);
  if (clip.motion) append_text_motion(o, request, clip.skeleton, *clip.motion, s);
  return o;
}

}  // namespace

int run_inspect(int argc, char** argv) {
  Request request;
  if (auto status = parse_request(argc, argv, request)) return *status;
  const std::optional<Clip> clip = load_clip(request);
  if (!clip) return 2;
  const Summary summary = summarize(*clip, request.fps);
  const std::string o =
      request.json ? json_report(request, *clip, summary) : text_report(request, *clip, summary);
  std::fwrite(o.data(), 1, o.size(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

}  // namespace glance::cli
