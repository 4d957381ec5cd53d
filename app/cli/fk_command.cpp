// glance-cli fk: world end position of every bone (the root: its position) as CSV.

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "args.h"
#include "clip_loader.h"
#include "commands.h"
#include "core/io/number_parse.h"
#include "core/kinematics/batch_pose.h"
#include "core/kinematics/pose.h"

namespace glance::cli {

namespace {

const char* kHelp =
    "usage: glance-cli fk --asf A.asf --amc M.amc [--frames 1,25,100]\n"
    "\n"
    "Prints the world position of the end of every bone (the root: its position) in the\n"
    "ASF's own length units, as CSV on stdout: header 'frame,bone,x,y,z', 6 decimals, rows\n"
    "sorted by frame then bone name. Frames are AMC frame numbers; default: all frames.\n"
    "Ranges such as 10-20 are accepted in --frames.\n";

void append_fixed6(std::string& out, double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
  // -0.000000 reads as 0 to a user; print it as the reference tools do.
  std::string_view s(buf, r.ptr - buf);
  if (s == "-0.000000") s = "0.000000";
  out.append(s);
}

bool parse_frames(const std::string& text, std::vector<int>& out, std::string& error) {
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t comma = text.find(',', pos);
    std::string item =
        text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    std::size_t dash = item.find('-', 1);
    int a, b;
    if (dash != std::string::npos) {
      if (!parse_int(item.substr(0, dash), a) || !parse_int(item.substr(dash + 1), b) || b < a) {
        error = "--frames: bad range '" + item + "' (expected A-B with A <= B)";
        return false;
      }
      for (int f = a; f <= b; ++f) out.push_back(f);
    } else {
      if (!parse_int(item, a)) {
        error = "--frames: bad frame number '" + item + "' (expected a list such as 1,25,100)";
        return false;
      }
      out.push_back(a);
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return true;
}

}  // namespace

int run_fk(int argc, char** argv) {
  Args args({"asf", "amc", "frames"}, {"help"});
  if (!args.parse(argc, argv, 2)) {
    report("fk: " + args.error());
    std::fputs(kHelp, stderr);
    return 2;
  }
  if (args.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (!args.get("asf") || !args.get("amc") || !args.positional().empty()) {
    report("fk: needs --asf and --amc");
    std::fputs(kHelp, stderr);
    return 2;
  }
  auto skeleton = load_skeleton_or_report(*args.get("asf"));
  if (!skeleton) return 2;
  auto motion = load_motion_or_report(*args.get("amc"), *skeleton);
  if (!motion) return 2;

  std::vector<int> frames;  // frame indices
  if (auto list = args.get("frames")) {
    std::vector<int> numbers;
    std::string error;
    if (!parse_frames(*list, numbers, error)) {
      report("fk: " + error);
      return 2;
    }
    for (int n : numbers) {
      int f = motion->find_frame(n);
      if (f < 0) {
        report("fk: frame " + std::to_string(n) + " is not in " + *args.get("amc") + " (frames " +
               std::to_string(motion->frame_numbers.front()) + ".." +
               std::to_string(motion->frame_numbers.back()) + ")");
        return 2;
      }
      frames.push_back(f);
    }
    // Rows are sorted by frame whatever order --frames lists them in; a frame listed twice
    // is printed once.
    std::sort(frames.begin(), frames.end(),
              [&](int a, int b) { return motion->frame_numbers[a] < motion->frame_numbers[b]; });
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  } else {
    frames.resize(motion->frame_count());
    std::iota(frames.begin(), frames.end(), 0);
  }

  const Skeleton& sk = *skeleton;
  std::vector<int> by_name(sk.bone_count());
  std::iota(by_name.begin(), by_name.end(), 0);
  std::sort(by_name.begin(), by_name.end(), [&](int a, int b) { return sk.name(a) < sk.name(b); });

  // Whole runs of consecutive frames go through the batch poser, 64 frames at a time.
  constexpr int kChunk = 64;
  std::vector<Pose> poses(kChunk);
  for (Pose& p : poses) p.resize(sk.bone_count());
  BatchPoser batch(sk);
  const double scale = motion->angle_scale();
  std::string out = "frame,bone,x,y,z\n";
  out.reserve(std::size_t{64} * sk.bone_count() * std::min<std::size_t>(frames.size(), 4096));
  const bool progress = stderr_is_terminal() && frames.size() > 2000;
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t run = 1;
    while (run < kChunk && i + run < frames.size() &&
           frames[i + run] == frames[i] + static_cast<int>(run))
      ++run;
    if (run > 1) {
      batch.run(*motion, frames[i], static_cast<int>(run), poses.data());
    } else {
      compute_pose(sk, motion->frame(frames[i]), scale, poses[0]);
    }
    for (std::size_t j = 0; j < run; ++j) {
      const Pose& pose = poses[j];
      std::string number = std::to_string(motion->frame_numbers[frames[i + j]]);
      for (int b : by_name) {
        out.append(number).push_back(',');
        out.append(sk.name(b)).push_back(',');
        const glm::dvec3& p = pose.end[b];
        append_fixed6(out, p.x);
        out.push_back(',');
        append_fixed6(out, p.y);
        out.push_back(',');
        append_fixed6(out, p.z);
        out.push_back('\n');
      }
    }
    if (out.size() > (1u << 20)) {
      std::fwrite(out.data(), 1, out.size(), stdout);
      out.clear();
    }
    if (progress && (i / kChunk) % 8 == 0)
      std::fprintf(stderr, "\rfk: frame %zu / %zu", i + 1, frames.size());
    i += run;
  }
  if (progress) std::fprintf(stderr, "\rfk: %zu frames done        \n", frames.size());
  std::fwrite(out.data(), 1, out.size(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

}  // namespace glance::cli
