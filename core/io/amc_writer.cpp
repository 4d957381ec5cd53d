#include "core/io/amc_writer.h"

#include <charconv>
#include <cstring>
#include <vector>

#include "core/io/file_io.h"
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

void format_fresh(const Motion& m, const Skeleton& s, const AmcFrameLines& extra,
                  std::string& out) {
  out.append(":FULLY-SPECIFIED\n");
  out.append(m.angle_unit == AngleUnit::degrees ? ":DEGREES\n" : ":RADIANS\n");
  for (int f = 0; f < m.frame_count(); ++f) {
    out.append(std::to_string(m.frame_numbers[f])).append("\n");
    for (int b = 0; b < s.bone_count(); ++b)
      if (s.channels(b).count > 0) generated_line(out, s, b, m.frame(f), false, "\n");
    if (extra) extra(f, "\n", out);
  }
}

}  // namespace

void format_amc_pieces(const Motion& m, const Skeleton& s, std::string& generated,
                       std::vector<std::string_view>& pieces, const AmcFrameLines& extra) {
  generated.clear();
  pieces.clear();
  std::string_view src = m.source.view();
  if (m.lines.empty()) {
    format_fresh(m, s, extra, generated);
    pieces.push_back(generated);
    return;
  }
  const int cc = m.channel_count;
  std::vector<int> has_line(s.bone_count(), -1);
  int frame = -1;

  // A piece is a run of the source (copied as it is) or a stretch of `generated` (rewritten
  // and added lines); offsets first, views at the end, as `generated` may still grow.
  struct Piece {
    bool from_source;
    std::size_t begin, end;
  };
  std::vector<Piece> parts;
  std::size_t copied = 0;  // how far the source has been taken
  auto take_source = [&](std::size_t upto) {
    if (upto > copied) parts.push_back({true, copied, upto});
    copied = upto > copied ? upto : copied;
  };
  auto take_generated = [&](std::size_t from) {
    if (generated.size() > from) parts.push_back({false, from, generated.size()});
  };
  auto ends_with_newline = [&] {
    if (parts.empty()) return true;
    const Piece& last = parts.back();
    return (last.from_source ? src[last.end - 1] : generated[last.end - 1]) == '\n';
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
      take_source(at);
      const std::size_t from = generated.size();
      // A source that ended without a line ending needs one before the added line.
      if (!ends_with_newline()) generated.append(m.line_ending);
      generated_line(generated, s, b, now, m.force_3dof, m.line_ending);
      take_generated(from);
    }
  };
  // Frame `f`'s caller lines, before source offset `at`, after any line added above.
  auto add_extra = [&](int f, std::size_t at) {
    if (f < 0 || !extra) return;
    take_source(at);
    const std::size_t from = generated.size();
    if (!ends_with_newline()) generated.append(m.line_ending);
    extra(f, m.line_ending, generated);
    take_generated(from);
  };
  if (extra) parts.reserve(2 * static_cast<std::size_t>(m.frame_count()) + 16);

  for (const AmcLine& l : m.lines) {
    if (l.bone < 0 && l.frame >= 0 && l.frame != frame) {
      add_missing(frame, l.begin);
      add_extra(frame, l.begin);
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
    take_source(l.begin);
    const std::size_t from = generated.size();
    rewrite_line(generated, src.substr(l.begin, l.end - l.begin), now, was, ch.count);
    generated.append(src.substr(l.end, l.next - l.end));
    if (l.next == l.end) generated.append(m.line_ending);
    take_generated(from);
    copied = l.next;
  }
  take_source(src.size());
  add_missing(frame, src.size());
  add_extra(frame, src.size());

  pieces.reserve(parts.size());
  for (const Piece& p : parts)
    pieces.push_back(p.from_source ? src.substr(p.begin, p.end - p.begin)
                                   : std::string_view(generated).substr(p.begin, p.end - p.begin));
}

std::string format_amc(const Motion& m, const Skeleton& s) {
  std::string generated;
  std::vector<std::string_view> pieces;
  format_amc_pieces(m, s, generated, pieces);
  std::size_t total = 0;
  for (std::string_view p : pieces) total += p.size();
  std::string out;
  out.reserve(total);
  prefault(out.data(), out.capacity());
  for (std::string_view p : pieces) out.append(p);
  return out;
}

FileContent amc_file_content(const Motion& m, const Skeleton& s, const AmcFrameLines& extra,
                             std::size_t reserve) {
  FileContent c;
  c.storage = std::make_unique<std::string>();
  c.storage->reserve(reserve);
  format_amc_pieces(m, s, *c.storage, c.pieces, extra);
  return c;
}

Expected<void> write_amc_file(const std::string& path, const Motion& m, const Skeleton& s) {
  FileWrite file{path, amc_file_content(m, s)};
  return write_files_atomic(std::span<FileWrite>(&file, 1));
}

}  // namespace glance
