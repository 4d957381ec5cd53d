#include "core/io/eye_csv_writer.h"

#include "core/io/number_format.h"
#include "core/util/prefault.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>
#include <string_view>

namespace glance {

const char* const kEyeCsvHeader =
    "frame,state,target,fix_x,fix_y,fix_z,head_yaw,head_pitch,l_yaw,l_pitch,r_yaw,r_pitch,"
    "l_x,l_y,l_z,l_dx,l_dy,l_dz,r_x,r_y,r_z,r_dx,r_dy,r_dz";

namespace {

// Writes ',' and v with 6 decimals at `p` (room for kNumberBytes); returns the end. Fast path:
// v * 1e6 rounded to an integer, printed two digits at a time. For |v| < 1e6 the product is off by
// less than 2.3e-4, so away from a rounding tie it rounds as the exact value does; within 1e-3
// of a tie, for larger |v| or non-finite v, the exactly rounded std::to_chars is used. Either
// way the text equals to_chars' own (minus "-0.000000").
constexpr std::size_t kNumberBytes = 352;  // ',' and the longest fixed text of a double
char* put_number(char* p, double v) {
  *p++ = ',';
  const double scaled = v * 1e6;
  // nearbyint() without the libm call (baseline x86-64 has no rounding instruction): adding and
  // taking away 1.5 * 2^52 rounds to the nearest integer, ties to even, as nearbyint does in
  // the default rounding mode, for |scaled| < 2^51 (and its sign, for a zero).
  constexpr double kRound = 6755399441055744.0;
  const double r = std::copysign((scaled + kRound) - kRound, scaled);
  if (std::abs(scaled) < 1e12 && std::abs(std::abs(scaled - r) - 0.5) > 1e-3) {
    long long n = static_cast<long long>(r);
    if (n < 0) {
      *p++ = '-';
      n = -n;
    }
    // The whole part as to_chars writes an integer (below 1000, as angles and positions in
    // a skeleton's units are, digit by digit), then the six decimals two at a time.
    const long long whole = n / 1000000;
    if (whole < 10) {
      *p++ = static_cast<char>('0' + whole);
    } else if (whole < 100) {
      std::memcpy(p, kDigitPairs + 2 * whole, 2);
      p += 2;
    } else if (whole < 1000) {
      *p++ = static_cast<char>('0' + whole / 100);
      std::memcpy(p, kDigitPairs + 2 * (whole % 100), 2);
      p += 2;
    } else {
      p = std::to_chars(p, p + 20, whole).ptr;
    }
    *p++ = '.';
    const auto frac = static_cast<unsigned>(n - whole * 1000000);
    std::memcpy(p, kDigitPairs + 2 * (frac / 10000), 2);
    std::memcpy(p + 2, kDigitPairs + 2 * (frac / 100 % 100), 2);
    std::memcpy(p + 4, kDigitPairs + 2 * (frac % 100), 2);
    return p + 6;  // a negative v that rounds to 0 gives r = -0, n = 0: "0.000000", no minus
  }
  auto [end, ec] = std::to_chars(p, p + kNumberBytes - 1, v, std::chars_format::fixed, 6);
  if (ec != std::errc()) {
    std::memcpy(p, "nan", 3);
    return p + 3;
  }
  if (std::string_view(p, static_cast<std::size_t>(end - p)) == "-0.000000") {
    std::memcpy(p, "0.000000", 8);
    return p + 8;
  }
  return end;
}

char* put_vec(char* p, const glm::dvec3& v) {
  p = put_number(p, v.x);
  p = put_number(p, v.y);
  return put_number(p, v.z);
}

void put_name(std::string& out, const std::string& name) {
  if (name.find_first_of(",\"\r\n") == std::string::npos) {
    out += name;
    return;
  }
  out.push_back('"');
  for (char c : name) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
}

void append_eye_csv_header(std::string& out, bool with_blink) {
  out += kEyeCsvHeader;
  if (with_blink) out += ",blink,lid_l,lid_r";
  out.push_back('\n');
}

void append_eye_csv_rows(std::string& out, const GazeTrack& t,
                         const std::vector<int>& frame_numbers,
                         const std::vector<std::string>& names, bool with_blink, int first,
                         int last) {
  const double deg = 180.0 / M_PI;
  // Each row's numbers are written into one buffer and appended at once: 30 numbers at most
  // after the name, each within kNumberBytes.
  constexpr std::size_t kNumbers = 30;
  char row[kNumbers * kNumberBytes + 32];
  for (int f = first; f < last; ++f) {
    char* p = row;
    const int number = f < static_cast<int>(frame_numbers.size()) ? frame_numbers[f] : f;
    p = std::to_chars(p, p + 16, number).ptr;
    const bool fixated = t.state[f] == GazeState::fixated;
    const std::string_view state = fixated ? ",fixated," : ",idle,";
    std::memcpy(p, state.data(), state.size());
    p += state.size();
    const int target = t.target[f];
    if (fixated && target >= 0 && target < static_cast<int>(names.size())) {
      out.append(row, p);
      put_name(out, names[target]);
      p = row;
    } else {
      *p++ = '-';
    }
    p = put_vec(p, t.fix[f]);
    p = put_number(p, t.head_yaw[f] * deg);
    p = put_number(p, t.head_pitch[f] * deg);
    for (int e = 0; e < 2; ++e) {
      p = put_number(p, t.eye_yaw[e][f] * deg);
      p = put_number(p, t.eye_pitch[e][f] * deg);
    }
    for (int e = 0; e < 2; ++e) {
      p = put_vec(p, t.eye_centre[e][f]);
      p = put_vec(p, t.eye_dir[e][f]);
    }
    if (with_blink) {
      p = put_number(p, f < static_cast<int>(t.blink.size()) ? t.blink[f] : 0.0);
      for (int e = 0; e < 2; ++e)
        p = put_number(p, f < static_cast<int>(t.lid[e].size()) ? t.lid[e][f] : 0.0);
    }
    *p++ = '\n';
    out.append(row, p);
  }
}

// Room for a row: 27 numbers of up to a dozen characters and a name.
constexpr std::size_t kRowBytes = 330;
// Rows per stretch of eye_csv_content(): a few MB of text.
constexpr int kRowsPerStretch = 8192;
// The same while the frames are still being gazed.
constexpr int kRowsPerStretchFollowing = 256;

}  // namespace

std::string format_eye_csv(const GazeTrack& t, const std::vector<int>& frame_numbers,
                           const std::vector<std::string>& names, bool with_blink) {
  std::string out;
  out.reserve(64 + static_cast<size_t>(t.frame_count) * kRowBytes);
  prefault(out.data(), out.capacity());
  append_eye_csv_header(out, with_blink);
  append_eye_csv_rows(out, t, frame_numbers, names, with_blink, 0, t.frame_count);
  return out;
}

FileContent eye_csv_content(const GazeTrack& track, const std::vector<int>& frame_numbers,
                            const std::vector<std::string>& names, bool with_blink,
                            FramesReady ready) {
  FileContent c;
  c.storage = std::make_unique<std::string>();
  std::string& out = *c.storage;
  const int stretch = ready ? kRowsPerStretchFollowing : kRowsPerStretch;
  const int rows = std::min(stretch, track.frame_count);
  out.reserve(64 + static_cast<size_t>(rows) * kRowBytes);
  prefault(out.data(), out.capacity());
  append_eye_csv_header(out, with_blink);
  if (ready) ready(rows);
  append_eye_csv_rows(out, track, frame_numbers, names, with_blink, 0, rows);
  c.pieces.push_back(out);
  if (rows < track.frame_count)
    c.more = [&track, &frame_numbers, &names, with_blink, stretch, ready = std::move(ready),
              next = rows](FileContent& c) mutable {
      if (next >= track.frame_count) return false;
      const int last = std::min(track.frame_count, next + stretch);
      if (ready) ready(last);
      c.storage->clear();
      append_eye_csv_rows(*c.storage, track, frame_numbers, names, with_blink, next, last);
      next = last;
      c.pieces.assign(1, *c.storage);
      return true;
    };
  return c;
}

}  // namespace glance
