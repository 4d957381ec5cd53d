#pragma once
// A clip: one flat array of channel values per frame (frames x channels), values as the AMC
// wrote them (degrees or radians). It also keeps the text it was read from, so that writing
// it back reproduces every unchanged value with its original characters; what it keeps for
// that costs a small share of the text's size (long clips: README, Long clips).

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "core/kinematics/skeleton_desc.h"
#include "core/util/text_buffer.h"

namespace glance {

struct Motion {
  int channel_count = 0;
  std::vector<double> values;      // frame-major: values[f * channel_count + c]
  std::vector<int> frame_numbers;  // as written in the file, one per frame
  AngleUnit angle_unit = AngleUnit::degrees;
  bool fully_specified = false;
  bool force_3dof = false;  // :FORCE-ALL-JOINTS-BE-3DOF: bone lines padded to 3 values

  // Kept for byte-exact writing (core/io/amc_source.h reads them): the text and where its
  // frames and bone lines are, a fingerprint of each frame's values as read, and the values as
  // read only of the channels that are expected to change (keep_values_as_read()); any other
  // value that changed is found by its frame's fingerprint and read back from the text.
  TextBuffer source;                       // the AMC text as read (shared by copies)
  std::vector<std::uint32_t> frame_begin;  // per frame: offset of its frame-number line
  int line_stride = 0;                     // bones per row of bone_line (the skeleton's)
  std::vector<std::uint32_t> bone_line;    // frames x bones: offset of the bone's line, kNoLine
  std::vector<std::uint64_t> value_print;  // per frame: frame_print() of its values as read
  std::vector<int> kept_channels;          // increasing channel indices
  std::vector<double> kept_values;         // frames x kept_channels: those values as read
  std::string line_ending = "\n";          // of the first line, for lines the writer adds
  static constexpr std::uint32_t kNoLine = 0xffffffffu;  // a bone without a line in a frame

  std::vector<std::string> warnings;  // e.g. a bone missing from a frame
  std::vector<int> warning_lines;     // the AMC line each warning is about (0: the whole file)

  int frame_count() const { return static_cast<int>(frame_numbers.size()); }
  const double* frame(int f) const {
    return values.data() + static_cast<size_t>(f) * channel_count;
  }
  double* frame(int f) { return values.data() + static_cast<size_t>(f) * channel_count; }
  // Radians per stored angle unit.
  double angle_scale() const;
  // Index of the frame whose AMC number is `number`, or -1.
  int find_frame(int number) const;
  // Whether the clip was read from AMC text (else the writer writes every value afresh).
  bool has_source() const { return !frame_begin.empty(); }
};

// A fingerprint of a frame's values: the XOR over its channels of channel_print(c, value), so
// that a share of channels can be taken out of it again. Each term is a bijection of the
// value's bits, so a change of one value always changes the fingerprint, and a change of
// several leaves it the same with a chance of 2^-64.
// Both are inline: they run on every value of every frame as a clip is read and written.
inline std::uint64_t channel_print(int channel, double value) {
  // The murmur3 finaliser (a bijection) of the bits, salted by the channel.
  std::uint64_t x = std::bit_cast<std::uint64_t>(value) ^
                    (static_cast<std::uint64_t>(channel) + 1) * 0x9e3779b97f4a7c15ull;
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ull;
  x ^= x >> 33;
  return x;
}
inline std::uint64_t frame_print(const double* values, int count) {
  std::uint64_t print = 0;
  for (int c = 0; c < count; ++c) print ^= channel_print(c, values[c]);
  return print;
}

}  // namespace glance
