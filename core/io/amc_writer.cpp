#include "core/io/amc_writer.h"

#include <charconv>
#include <cstring>
#include <vector>

#include "core/io/text_lines.h"
#include "core/util/prefault.h"

namespace glance {

namespace {

// Shortest text that reads back as exactly `v`.
void append_number(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

bool bit_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A bone line whose values changed: the original separators and unchanged tokens are kept,
// changed values are written in their shortest exact form.
void rewrite_line(std::string& out, std::string_view line, const double* now, const double* was,
                  int count) {
  std::size_t i = 0, n = line.size();
  auto copy_space = [&] {
    std::size_t b = i;
    while (i < n && is_space(line[i])) ++i;
    out.append(line.substr(b, i - b));
  };
  auto token = [&] {
    std::size_t b = i;
    while (i < n && !is_space(line[i])) ++i;
    return line.substr(b, i - b);
  };
  copy_space();
  out.append(token());  // bone name
  int v = 0;
  while (i < n) {
    std::size_t space_begin = i;
    copy_space();
    if (i >= n) break;
    std::string_view t = token();
    if (v < count && !bit_equal(now[v], was[v])) {
      if (i - space_begin == 0) out.push_back(' ');
      append_number(out, now[v]);
    } else {
      out.append(t);
    }
    ++v;
  }
}

void generated_line(std::string& out, const Skeleton& s, int bone, const double* values, bool pad,
                    const std::string& eol) {
  const BoneChannels& ch = s.channels(bone);
  out.append(s.name(bone));
  for (int d = 0; d < ch.count; ++d) {
    out.push_back(' ');
    append_number(out, values[ch.first + d]);
  }
  if (pad)
    for (int d = ch.count; d < 3; ++d) out.append(" 0");
  out.append(eol);
}

std::string format_fresh(const Motion& m, const Skeleton& s) {
  std::string out;
  out.append(":FULLY-SPECIFIED\n");
  out.append(m.angle_unit == AngleUnit::degrees ? ":DEGREES\n" : ":RADIANS\n");
  for (int f = 0; f < m.frame_count(); ++f) {
    out.append(std::to_string(m.frame_numbers[f])).append("\n");
    for (int b = 0; b < s.bone_count(); ++b)
      if (s.channels(b).count > 0) generated_line(out, s, b, m.frame(f), false, "\n");
  }
  return out;
}

}  // namespace

std::string format_amc(const Motion& m, const Skeleton& s) {
  if (m.lines.empty()) return format_fresh(m, s);
  std::string out;
  out.reserve(m.source.size() + m.source.size() / 16);
  prefault(out.data(), out.capacity());
  std::string_view src = m.source.view();
  const int cc = m.channel_count;
  std::vector<int> has_line(s.bone_count(), -1);
  int frame = -1;

  // Unchanged lines are copied in runs: `copied` is how far the source has been written.
  std::size_t copied = 0;
  auto flush = [&](std::size_t upto) {
    if (upto > copied) out.append(src.substr(copied, upto - copied));
    copied = upto > copied ? upto : copied;
  };
  // Bones that had no line in frame `f` but whose values now differ get a line of their own,
  // written before source offset `at`.
  auto add_missing = [&](int f, std::size_t at) {
    if (f < 0) return;
    const double* now = m.frame(f);
    const double* was = m.original_values.data() + static_cast<std::size_t>(f) * cc;
    for (int b = 0; b < s.bone_count(); ++b) {
      const BoneChannels& ch = s.channels(b);
      if (ch.count == 0 || has_line[b] == f) continue;
      bool changed = false;
      for (int d = 0; d < ch.count; ++d)
        changed |= !bit_equal(now[ch.first + d], was[ch.first + d]);
      if (!changed) continue;
      flush(at);
      // A source that ended without a line ending needs one before the added line.
      if (!out.empty() && out.back() != '\n') out.append(m.line_ending);
      generated_line(out, s, b, now, m.force_3dof, m.line_ending);
    }
  };

  for (const AmcLine& l : m.lines) {
    if (l.bone < 0 && l.frame >= 0 && l.frame != frame) {
      add_missing(frame, l.begin);
      frame = l.frame;
    }
    if (l.bone < 0) continue;
    has_line[l.bone] = l.frame;
    const BoneChannels& ch = s.channels(l.bone);
    std::size_t off = static_cast<std::size_t>(l.frame) * cc + ch.first;
    const double* now = m.values.data() + off;
    const double* was = m.original_values.data() + off;
    bool changed = false;
    for (int d = 0; d < ch.count; ++d) changed |= !bit_equal(now[d], was[d]);
    if (!changed) continue;
    flush(l.begin);
    rewrite_line(out, src.substr(l.begin, l.end - l.begin), now, was, ch.count);
    out.append(src.substr(l.end, l.next - l.end));
    if (l.next == l.end) out.append(m.line_ending);
    copied = l.next;
  }
  flush(src.size());
  add_missing(frame, src.size());
  return out;
}

}  // namespace glance
