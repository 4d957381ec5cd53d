#include "core/io/amc_reader.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <functional>
#include <optional>
#include <string_view>
#include <thread>
#include <unordered_map>

#include "core/io/file_io.h"
#include "core/io/number_parse.h"
#include "core/io/text_lines.h"
#include "core/util/parallel_for.h"
#include "core/util/prefault.h"

namespace glance {

namespace {

[[noreturn]] void fail(int line, std::string message) {
  throw ParseFailure{line, std::move(message)};
}

std::string quoted(std::string_view t) {
  std::string s = "'";
  s += clip_token(t);
  if (t.size() > 40) s += "...";
  return s + "'";
}

bool is_int_token(std::string_view t) {
  std::size_t i = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  if (i == t.size()) return false;
  for (; i < t.size(); ++i)
    if (static_cast<unsigned>(t[i] - '0') >= 10u) return false;
  return true;
}

// A bone's name and the space after it as the first bytes of a line, compared as two words
// (names of up to 15 characters, CMU's longest are 9; a longer one never matches, and its
// lines take the general way).
struct BoneNamePattern {
  explicit BoneNamePattern(std::string_view name) {
    unsigned char bytes[16] = {}, mask[16] = {};
    if (name.size() + 1 > sizeof bytes) return;
    size = name.size() + 1;
    std::memcpy(bytes, name.data(), name.size());
    bytes[name.size()] = ' ';
    std::memset(mask, 0xff, size);
    std::memcpy(word, bytes, sizeof word);
    std::memcpy(word_mask, mask, sizeof word_mask);
  }
  // True when the 16 bytes at `line` begin with the name and a space.
  bool starts(const char* line) const {
    std::uint64_t w[2];
    std::memcpy(w, line, sizeof w);
    return size > 0 && ((w[0] ^ word[0]) & word_mask[0]) == 0 &&
           ((w[1] ^ word[1]) & word_mask[1]) == 0;
  }
  std::uint64_t word[2] = {}, word_mask[2] = {};
  std::size_t size = 0;  // the name's and the space's bytes; 0: too long to compare
};

// Where a text read on two cores is split (parse_amc_beside()): the first core publishes the
// frame it has reached, the second, once free, claims a later frame as the start of its part
// (half of what is left), and the first stops there. One word, changed by compare-and-swap,
// so that the claim and the first core's progress never cross.
class SplitPoint {
 public:
  // The first core at the frame line starting at `begin`: false when the second core's part
  // starts there (this part ends before it).
  bool first_core_goes_on(std::uint64_t begin) {
    std::uint64_t v = word_.load(std::memory_order_acquire);
    while (!(v & kClaimed)) {
      if (word_.compare_exchange_weak(v, begin + 1, std::memory_order_acq_rel)) return true;
    }
    return (v & ~kClaimed) != begin;
  }
  // The first core has read the whole text: nothing is left to claim.
  void first_core_done() { word_.store(kClaimed | kNothing, std::memory_order_release); }
  // The second core: claims the first frame line at least half-way between the first core's
  // frame and the end of `text` (`shortest` bytes or more); npos when there is none to claim.
  std::size_t claim(std::string_view text, std::size_t shortest);

 private:
  static constexpr std::uint64_t kClaimed = std::uint64_t{1} << 63;
  static constexpr std::uint64_t kNothing = (std::uint64_t{1} << 62) - 1;
  std::atomic<std::uint64_t> word_{0};
};

// Reads AMC text into a Motion: the whole text, or (with a SplitPoint) the part before where
// the second core claims the rest, or (with an offset) that rest.
class AmcParser {
 public:
  AmcParser(Motion& m, const Skeleton& s, LoadProgress* progress, SplitPoint* split = nullptr)
      : AmcParser(m, s, progress, m.source.view(), 0, split) {}
  // Reads `part` of the text, which starts `offset` bytes into it (a frame line, the header
  // before it read by another parser: `force_3dof` is what it said).
  AmcParser(Motion& m, const Skeleton& s, std::string_view part, std::size_t offset,
            bool force_3dof)
      : AmcParser(m, s, nullptr, part, offset, nullptr) {
    force_3dof_ = force_3dof;
  }

  AmcParser(Motion& m, const Skeleton& s, LoadProgress* progress, std::string_view text,
            std::size_t offset, SplitPoint* split)
      : m_(m),
        s_(s),
        progress_(progress),
        text_(text),
        offset_(static_cast<std::uint32_t>(offset)),
        split_(split) {
    m_.channel_count = s.channel_count();
    m_.line_stride = s.bone_count();
    for (int b = 0; b < s.bone_count(); ++b) {
      by_name_.emplace(s.name(b), b);
      name_patterns_.emplace_back(s.name(b));
    }
    predicted_next_.assign(s.bone_count(), -1);
    seen_.assign(s.bone_count(), -1);
    missing_.assign(s.bone_count(), 0);
    first_missing_.assign(s.bone_count(), 0);
    first_missing_line_.assign(s.bone_count(), 0);
    m_.angle_unit = s.asf_angle_unit();
  }

  // Reads the text (or part) and closes its last frame; warn_missing_bones() (or absorb())
  // then says what the whole text lacked.
  void run() {
    const std::string_view text = text_;
    if (offset_ == 0) check_text(m_.source.view());
    LineReader reader(text);
    std::string_view line;
    bool first_line = offset_ == 0;
    int prev_bone = -1;
    while (!stopped_) {
      while (predicted_bone_line(reader, text, prev_bone)) {
      }
      if (!reader.next(line)) break;
      if (progress_ && (reader.line_number() & (kProgressLines - 1)) == 0)
        report(reader, text.size());
      if (first_line) {
        first_line = false;
        keep_line_ending(reader, text);
      }
      parse_line(reader, line, prev_bone);
    }
    if (split_ && !stopped_) split_->first_core_done();
    lines_ = stopped_ ? reader.line_number() - 1 : reader.line_number();
    finish(reader, stopped_ ? text.substr(0, reader.line_begin()) : text);
  }

  // After run() of the part before the split (this) and of the rest (`tail`, read into
  // `rest`): the rest's frames appended, as if one parser had read them all, then the
  // warnings of the whole text.
  void absorb(const AmcParser& tail, Motion& rest) {
    auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
    append(m_.values, rest.values);
    append(m_.bone_line, rest.bone_line);
    append(m_.frame_numbers, rest.frame_numbers);
    append(m_.frame_begin, rest.frame_begin);
    append(m_.value_print, rest.value_print);
    for (int b = 0; b < s_.bone_count(); ++b) {
      if (tail.missing_[b] == 0) continue;
      if (missing_[b] == 0) {
        first_missing_[b] = tail.first_missing_[b];
        first_missing_line_[b] = tail.first_missing_line_[b] + lines_;
      }
      missing_[b] += tail.missing_[b];
    }
    missing_total_ += tail.missing_total_;
    warn_missing_bones();
  }

  void warn_missing_bones() {
    for (int b = 0; b < s_.bone_count(); ++b)
      if (missing_[b] > 0) {
        m_.warning_lines.push_back(first_missing_line_[b]);
        m_.warnings.push_back("bone '" + s_.name(b) + "' missing from " +
                              std::to_string(missing_[b]) + " frame(s) (first: frame " +
                              std::to_string(first_missing_[b]) +
                              "); kept at its neutral value there");
      }
  }

  // Whether the text had the header that lets bone lines be padded (read before any frame).
  bool force_3dof() const { return force_3dof_; }

 private:
  // How often the loop reports its progress and looks for a cancel (a power of two): a few
  // hundred times a second at the parse's speed.
  static constexpr int kProgressLines = 1 << 14;

  void report(const LineReader& reader, std::size_t size) {
    if (progress_->cancelled()) fail(reader.line_number(), "loading cancelled");
    progress_->report_part(static_cast<double>(reader.line_begin()) / static_cast<double>(size));
  }

  // Refuses what is not AMC text at all.
  void check_text(std::string_view text) const {
    if (text.size() >= (std::size_t{1} << 32)) fail(0, "file too large (over 4 GiB)");
    if (int ln = binary_data_line(text); ln > 0) fail(ln, "binary data (expected AMC text)");
  }

  // The first line's ending, for the lines the writer adds.
  void keep_line_ending(const LineReader& reader, std::string_view text) {
    if (reader.next_begin() > reader.line_end())
      m_.line_ending =
          std::string(text.substr(reader.line_end(), reader.next_begin() - reader.line_end()));
  }

  // Reads one line (comment, header keyword, frame number or bone values) and notes where
  // frames and bone lines start; `prev_bone` is the bone of the line before in the same frame
  // (-1: none).
  void parse_line(const LineReader& reader, std::string_view line, int& prev_bone) {
    int ln = reader.line_number();
    const auto begin = static_cast<std::uint32_t>(reader.line_begin()) + offset_;
    std::string_view rest = line;
    std::string_view tok = next_token(rest);
    if (tok.empty() || tok[0] == '#') return;
    if (tok[0] == ':') {
      header(tok, ln);
      return;
    }
    if (is_int_token(tok)) {
      if (split_ && !split_->first_core_goes_on(begin)) {
        stopped_ = true;  // the second core reads from this frame on
        return;
      }
      frame_number(tok, rest, ln, begin);
      prev_bone = -1;
      return;
    }
    int bone = bone_line(tok, rest, ln, prev_bone);
    m_.bone_line[static_cast<std::size_t>(frame_) * m_.line_stride + bone] = begin;
    prev_bone = bone;
  }

  // The usual bone line, read straight from the text without finding its end first: the bone
  // the line before predicts, a space, its values as plain numbers, the line's end. The same
  // as parse_line() gives for it; false, with nothing taken, for any other line (a frame
  // number, another bone, padding, an unusual number, a line that reports progress), which
  // parse_line() then reads.
  [[gnu::always_inline]] bool predicted_bone_line(LineReader& reader, std::string_view text,
                                                  int& prev_bone) {
    const int bone = prev_bone >= 0 ? predicted_next_[prev_bone] : first_bone_;
    // seen_ is -1 for every bone before the first frame (frame_ -1).
    if (bone < 0 || seen_[bone] == frame_) return false;
    if (progress_ && ((reader.line_number() + 1) & (kProgressLines - 1)) == 0) return false;
    const std::size_t begin = reader.next_begin();
    const BoneNamePattern& name = name_patterns_[bone];
    if (text.size() - begin < sizeof name.word || !name.starts(text.data() + begin)) return false;
    const char* p = text.data() + begin + name.size - 1;  // the space
    const char* const limit = text.data() + text.size();
    const BoneChannels& ch = s_.channels(bone);
    double* out = m_.values.data() + static_cast<std::size_t>(frame_) * m_.channel_count + ch.first;
    for (int n = 0; n < ch.count; ++n) {
      // After the name or a number, one space or tab, as a rule; a line's end: too few values.
      if (p == limit || *p == '\r' || *p == '\n') return false;
      ++p;
      while (p != limit && (*p == ' ' || *p == '\t')) ++p;
      if (p == limit || !parse_plain_double_in_text(p, limit, out[n])) return false;
    }
    while (p != limit && *p != '\n' && is_space(*p)) ++p;
    if (p == limit || *p != '\n') return false;
    const auto nl = static_cast<std::size_t>(p - text.data());
    reader.take_line(nl > begin && text[nl - 1] == '\r' ? nl - 1 : nl, nl + 1);
    m_.bone_line[static_cast<std::size_t>(frame_) * m_.line_stride + bone] =
        static_cast<std::uint32_t>(begin) + offset_;
    seen_[bone] = frame_;
    prev_bone = bone;
    return true;
  }

  // frame_number() and bone_line() run once a line in the parser's hot loop: forced inline
  // (the compiler would call them), run() stays the single loop it was.
  [[gnu::always_inline]] void frame_number(std::string_view tok, std::string_view rest, int ln,
                                           std::uint32_t begin) {
    if (!next_token(rest).empty())
      fail(ln, "frame number line has extra values (expected just the frame number)");
    int number;
    if (!parse_int(tok, number)) fail(ln, "frame number " + quoted(tok) + " out of range");
    if (frame_ >= 0) finish_frame();
    start_frame(number, ln, begin);
  }

  // Reads the values of the bone named `tok`; returns the bone.
  [[gnu::always_inline]] int bone_line(std::string_view tok, std::string_view rest, int ln,
                                       int prev_bone) {
    if (frame_ < 0)
      fail(ln,
           "bone line " + quoted(tok) + " before the first frame number (expected a frame number)");
    int bone = lookup(tok, prev_bone);
    if (bone < 0) fail(ln, "unknown bone " + quoted(tok) + " (not in the skeleton)");
    if (seen_[bone] == frame_)
      fail(ln, "bone '" + s_.name(bone) + "' listed twice in frame " + std::to_string(number_));
    seen_[bone] = frame_;
    values(bone, rest, ln);
    return bone;
  }

  // After the last line: the last frame closed, then what the whole file lacked.
  void finish(const LineReader& reader, std::string_view text) {
    if (frame_ < 0) {
      if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        fail(reader.line_number(), "empty file (expected AMC frames)");
      fail(reader.line_number(), "no frames (expected a frame number after the header)");
    }
    bool ends_mid_line = !text.empty() && text.back() != '\n';
    int before = missing_total_;
    finish_frame();
    if (ends_mid_line && missing_total_ > before)
      fail(reader.line_number(),
           "file ends in the middle of frame " + std::to_string(number_) + " (truncated?)");
  }

  void header(std::string_view tok, int ln) {
    if (frame_ >= 0) fail(ln, "header keyword " + quoted(tok) + " after the first frame");
    if (tok == ":FULLY-SPECIFIED")
      m_.fully_specified = true;
    else if (tok == ":DEGREES")
      m_.angle_unit = AngleUnit::degrees;
    else if (tok == ":RADIANS")
      m_.angle_unit = AngleUnit::radians;
    else if (tok == ":FORCE-ALL-JOINTS-BE-3DOF")
      m_.force_3dof = force_3dof_ = true;
    else
      fail(ln, "unknown header keyword " + quoted(tok) +
                   " (expected :FULLY-SPECIFIED :DEGREES :RADIANS :FORCE-ALL-JOINTS-BE-3DOF)");
  }

  void start_frame(int number, int ln, std::uint32_t begin) {
    ++frame_;
    number_ = number;
    frame_line_ = ln;
    if (frame_ == 1 && m_.values.capacity() < 4096) reserve_frames(begin - m_.frame_begin[0]);
    m_.frame_numbers.push_back(number);
    m_.frame_begin.push_back(begin);
    m_.values.resize(m_.values.size() + static_cast<std::size_t>(m_.channel_count), 0.0);
    m_.bone_line.resize(m_.bone_line.size() + static_cast<std::size_t>(m_.line_stride),
                        Motion::kNoLine);
  }

  // Reserves the per-frame arrays for the frame count the first frame's size suggests, so
  // that they do not regrow.
  void reserve_frames(std::size_t per_frame) {
    per_frame = per_frame > 0 ? per_frame : 1;
    // Frames vary in length (comments, number widths): a margin avoids a late regrowth.
    std::size_t guess = text_.size() / per_frame + text_.size() / per_frame / 8 + 16;
    m_.values.reserve(guess * static_cast<std::size_t>(m_.channel_count));
    prefault(m_.values.data(), m_.values.capacity() * sizeof(double));
    m_.bone_line.reserve(guess * static_cast<std::size_t>(m_.line_stride));
    prefault(m_.bone_line.data(), m_.bone_line.capacity() * sizeof(std::uint32_t));
    m_.frame_numbers.reserve(guess);
    m_.frame_begin.reserve(guess);
    m_.value_print.reserve(guess);
  }

  // Closes the frame: its fingerprint, and the bones it lacks.
  void finish_frame() {
    m_.value_print.push_back(frame_print(m_.frame(frame_), m_.channel_count));
    for (int b = 0; b < s_.bone_count(); ++b) {
      if (s_.channels(b).count == 0 || seen_[b] == frame_) continue;
      if (missing_[b]++ == 0) {
        first_missing_[b] = number_;
        first_missing_line_[b] = frame_line_;
      }
      ++missing_total_;
    }
  }

  int lookup(std::string_view tok, int prev) {
    if (prev >= 0) {
      int guess = predicted_next_[prev];
      if (guess >= 0 && s_.name(guess) == tok) return guess;
    } else if (first_bone_ >= 0 && s_.name(first_bone_) == tok) {
      return first_bone_;
    }
    auto it = by_name_.find(tok);
    int bone = it == by_name_.end() ? -1 : it->second;
    if (prev >= 0)
      predicted_next_[prev] = bone;
    else
      first_bone_ = bone;
    return bone;
  }

  void values(int bone, std::string_view rest, int ln) {
    const BoneChannels& ch = s_.channels(bone);
    double* out = m_.values.data() + static_cast<std::size_t>(frame_) * m_.channel_count + ch.first;
    // The usual line, read in one pass: plain numbers, as many as the bone has values.
    const char* p = rest.data();
    const char* const e = p + rest.size();
    int n = 0;
    for (; n < ch.count; ++n) {
      while (p != e && is_space(*p)) ++p;
      if (p == e || !parse_plain_double(p, e, out[n])) break;
    }
    while (p != e && is_space(*p)) ++p;
    if (n == ch.count && p == e) return;
    // Anything else (padding, a bad or an unusual number, a wrong count) the general way.
    rest = std::string_view(p, static_cast<std::size_t>(e - p));
    int padded = ch.count < 3 ? 3 : ch.count;
    for (std::string_view t = next_token(rest); !t.empty(); t = next_token(rest)) {
      if (n < ch.count) {
        if (!parse_double(t, out[n]))
          fail(ln, "bad value " + quoted(t) + " for " + s_.channel_label(ch.first + n) +
                       " (expected a finite number)");
      } else {
        double pad;
        if (!force_3dof_ || n >= padded || !parse_double(t, pad)) {
          // Count the rest for the message.
          int total = n + 1;
          while (!next_token(rest).empty()) ++total;
          fail(ln, count_message(bone, total));
        }
      }
      ++n;
    }
    if (n != ch.count && !(force_3dof_ && n == padded)) fail(ln, count_message(bone, n));
  }

  std::string count_message(int bone, int got) const {
    const BoneChannels& ch = s_.channels(bone);
    std::string dofs;
    for (Dof d : s_.dofs(bone)) dofs += (dofs.empty() ? "" : " ") + std::string(dof_name(d));
    std::string expected = std::to_string(ch.count);
    if (force_3dof_ && ch.count < 3) expected += " or 3 (padded)";
    return "bone '" + s_.name(bone) + "' has " + std::to_string(got) + " value(s), expected " +
           expected + (dofs.empty() ? " (no dofs)" : " (dof " + dofs + ")");
  }

  Motion& m_;
  const Skeleton& s_;
  LoadProgress* progress_;
  std::string_view text_;
  std::uint32_t offset_;
  SplitPoint* split_;
  bool stopped_ = false;  // at the split
  bool force_3dof_ = false;
  int lines_ = 0;  // the lines read (before the split)
  std::unordered_map<std::string_view, int> by_name_;
  std::vector<BoneNamePattern> name_patterns_;
  std::vector<int> predicted_next_, seen_, missing_, first_missing_, first_missing_line_;
  int first_bone_ = -1;
  int frame_ = -1, number_ = 0, missing_total_ = 0, frame_line_ = 0;
};

// m.source read whole by one parser into `m`.
Expected<Motion> read_whole(Motion m, const Skeleton& skeleton, const std::string& file,
                            LoadProgress* progress) {
  auto parsed = parse_reporting(file, [&] {
    AmcParser parser(m, skeleton, progress);
    parser.run();
    parser.warn_missing_bones();
  });
  if (!parsed) return parsed.error();
  return m;
}

}  // namespace

Expected<Motion> parse_amc(std::string text, const Skeleton& skeleton, const std::string& file) {
  return parse_amc(TextBuffer(std::move(text)), skeleton, file);
}

Expected<Motion> parse_amc(TextBuffer text, const Skeleton& skeleton, const std::string& file,
                           LoadProgress* progress) {
  Motion m;
  m.source = std::move(text);
  return read_whole(std::move(m), skeleton, file, progress);
}

namespace {

// Where a frame-number line starts at or after `from` (the line holding `from` excluded);
// npos when none does.
std::size_t frame_line_after(std::string_view text, std::size_t from) {
  std::size_t at = text.find('\n', from);
  while (at != std::string_view::npos) {
    const std::size_t begin = at + 1;
    at = text.find('\n', begin);
    std::string_view rest =
        text.substr(begin, (at == std::string_view::npos ? text.size() : at) - begin);
    if (is_int_token(next_token(rest))) return begin;
  }
  return std::string_view::npos;
}

// A second part shorter than this costs about as much to set up and join as it saves.
constexpr std::size_t kShortestPart = std::size_t{128} << 10;

}  // namespace

std::size_t SplitPoint::claim(std::string_view text, std::size_t shortest) {
  std::uint64_t v = word_.load(std::memory_order_acquire);
  while (!(v & kClaimed)) {
    if (v == 0) {  // the first core has not reached a frame: the header is still being read
      std::this_thread::yield();
      v = word_.load(std::memory_order_acquire);
      continue;
    }
    const std::size_t at = static_cast<std::size_t>(v - 1);
    const std::size_t half = at + (text.size() - at) / 2;
    if (text.size() - half < shortest) return std::string_view::npos;
    const std::size_t split = frame_line_after(text, half);
    if (split == std::string_view::npos) return split;
    if (word_.compare_exchange_weak(v, kClaimed | split, std::memory_order_acq_rel)) return split;
  }
  return std::string_view::npos;
}

Expected<Motion> parse_amc_beside(TextBuffer text, const Skeleton& skeleton,
                                  const std::string& file, const std::function<void()>& beside,
                                  std::size_t* second_part) {
  if (second_part) *second_part = std::string_view::npos;
  Motion m;
  m.source = std::move(text);
  const std::string_view all = m.source.view();
  if (parallel_for_threads() >= 2 && all.size() >= 2 * kShortestPart &&
      all.size() < (std::size_t{1} << 32)) {
    SplitPoint split;
    Motion rest;
    std::optional<AmcParser> head, tail;
    std::atomic<bool> failed{false};
    std::size_t tail_at = std::string_view::npos;
    parallel_for(2, [&](std::size_t task) {
      if (task == 0) {
        try {
          head.emplace(m, skeleton, nullptr, &split);
          head->run();
        } catch (...) {
          failed = true;
          split.first_core_done();
        }
        return;
      }
      if (beside) beside();
      const std::size_t at = tail_at = split.claim(all, kShortestPart);
      if (at == std::string_view::npos) return;
      try {
        // The claim saw the first core past the header: what it said about padding is read.
        tail.emplace(rest, skeleton, all.substr(at), at, head->force_3dof());
        tail->run();
      } catch (...) {
        failed = true;
      }
    });
    if (!failed) {
      if (second_part && tail) *second_part = tail_at;
      if (tail)
        head->absorb(*tail, rest);
      else
        head->warn_missing_bones();
      return m;
    }
    // Read again at once, for the very error (or result) one parser gives.
    Motion fresh;
    fresh.source = std::move(m.source);
    return read_whole(std::move(fresh), skeleton, file, nullptr);
  }
  // Too short to split (or one core): read whole while `beside`, if any, runs on the other core.
  if (!beside) return read_whole(std::move(m), skeleton, file, nullptr);
  std::optional<Expected<Motion>> whole;
  parallel_for(2, [&](std::size_t task) {
    if (task == 0)
      whole.emplace(read_whole(std::move(m), skeleton, file, nullptr));
    else
      beside();
  });
  return std::move(*whole);
}

Expected<Motion> load_amc_beside(const std::string& path, const Skeleton& skeleton,
                                 FileAccess access, const std::function<void()>& beside) {
  auto read = [&]() -> Expected<TextBuffer> {
    if (access == FileAccess::map) return TextBuffer::map_file(path);
    auto copy = read_file(path);
    if (!copy) return copy.error();
    return TextBuffer(std::move(*copy));
  };
  Expected<TextBuffer> text = read();
  if (!text) {
    if (beside) beside();
    return text.error();
  }
  return parse_amc_beside(std::move(*text), skeleton, path, beside);
}

Expected<Motion> load_amc(const std::string& path, const Skeleton& skeleton, FileAccess access,
                          LoadProgress* progress) {
  if (access == FileAccess::map) {
    auto text = TextBuffer::map_file(path);
    if (!text) return text.error();
    return parse_amc(std::move(*text), skeleton, path, progress);
  }
  auto text = read_file(path);
  if (!text) return text.error();
  return parse_amc(TextBuffer(std::move(*text)), skeleton, path, progress);
}

}  // namespace glance
