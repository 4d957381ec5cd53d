#pragma once
// A clip: one flat array of channel values per frame (frames x channels), values as the AMC
// wrote them (degrees or radians). It also keeps the text it was read from, so that writing
// it back reproduces every unchanged value with its original characters.

#include <cstdint>
#include <string>
#include <vector>

#include "core/kinematics/skeleton_desc.h"
#include "core/util/text_buffer.h"

namespace glance {

// One line of the source AMC text, as the writer needs it.
struct AmcLine {
  std::uint32_t begin = 0;  // byte offset of the line in `source`
  std::uint32_t end = 0;    // one past its last byte, line ending excluded
  std::uint32_t next = 0;   // start of the following line (after its line ending)
  std::int32_t frame = -1;  // frame index for frame-number and bone lines, else -1
  std::int32_t bone = -1;   // skeleton bone index for bone lines, else -1
};

struct Motion {
  int channel_count = 0;
  std::vector<double> values;      // frame-major: values[f * channel_count + c]
  std::vector<int> frame_numbers;  // as written in the file, one per frame
  AngleUnit angle_unit = AngleUnit::degrees;
  bool fully_specified = false;
  bool force_3dof = false;  // :FORCE-ALL-JOINTS-BE-3DOF: bone lines padded to 3 values

  // Kept for byte-exact writing.
  TextBuffer source;  // the AMC text as read (shared by copies of the Motion)
  std::vector<AmcLine> lines;
  std::vector<double> original_values;  // `values` as read
  std::string line_ending = "\n";       // of the first line, for lines the writer adds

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
};

}  // namespace glance
