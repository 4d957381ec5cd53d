#include "core/io/amc_writer.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

#include "core/io/amc_source.h"
#include "core/io/file_io.h"
#include "core/io/number_format.h"
#include "core/io/text_lines.h"
#include "core/util/prefault.h"

namespace glance {

namespace {

// Shortest text that reads back as exactly `v`.
void append_number(std::string& out, double v) {
  char buf[kShortestDoubleChars];
  out.append(buf, format_shortest(buf, v));
}

bool bit_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A bone line whose values changed: the original separators and unchanged tokens are kept,
// changed values are written in their shortest exact form; then `ending`, the line's own
// ending. Built in a buffer on the stack and appended once (every changed line of every frame
// of a gaze run comes here).
void rewrite_line(std::string& out, std::string_view line, std::string_view ending,
                  const double* now, const double* was, int count) {
  const std::size_t room =
      line.size() + ending.size() + static_cast<std::size_t>(count) * (kShortestDoubleChars + 1);
  char stack[512];
  std::unique_ptr<char[]> heap;  // a line far longer than a bone line ever is
  if (room > sizeof stack) heap = std::make_unique<char[]>(room);
  char* const buf = heap ? heap.get() : stack;
  char* o = buf;
  const char* p = line.data();
  const char* const e = p + line.size();
  auto copy_space = [&] {
    while (p < e && is_space(*p)) *o++ = *p++;
  };
  auto copy_token = [&] {
    while (p < e && !is_space(*p)) *o++ = *p++;
  };
  copy_space();
  copy_token();  // bone name
  int v = 0;
  while (p < e) {
    copy_space();  // a token always follows its separator: tokens end at spaces
    if (p >= e) break;
    if (v < count && !bit_equal(now[v], was[v])) {
      while (p < e && !is_space(*p)) ++p;  // the old token
      o = format_shortest(o, now[v]);
    } else {
      copy_token();
    }
    ++v;
  }
  std::memcpy(o, ending.data(), ending.size());
  o += ending.size();
  out.append(buf, o);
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

// The pieces of a clip read from AMC text, made a stretch of frames at a time (each stretch's
// text does not depend on how the frames were split). Allocates on construction only, beyond
// the growth of the caller's `generated`.
class AmcPieceMaker {
 public:
  AmcPieceMaker(const Motion& m, const Skeleton& s, AmcFrameLines extra, int frames_per_stretch,
                FramesReady ready = {})
      : m_(m),
        s_(s),
        extra_(std::move(extra)),
        ready_(std::move(ready)),
        src_(m.source.view()),
        bones_(std::min(s.bone_count(), m.line_stride)),
        stretch_(frames_per_stretch),
        as_read_(m, s),
        was_(static_cast<std::size_t>(m.channel_count)) {
    find_kept_bones();
    changed_.reserve(static_cast<std::size_t>(bones_));
    added_.reserve(static_cast<std::size_t>(bones_));
    // A run of the source and a stretch of generated text a frame, usually.
    parts_.reserve(2 * static_cast<std::size_t>(std::min(stretch_, m.frame_count())) + 16);
  }

  bool done() const { return next_frame_ >= m_.frame_count(); }

  // The pieces of the next stretch of frames (the last one ends the text) in place of
  // `pieces`; `generated` is cleared and refilled.
  void make(std::string& generated, std::vector<std::string_view>& pieces) {
    generated.clear();
    pieces.clear();
    parts_.clear();
    const int last = std::min(m_.frame_count(), next_frame_ + stretch_);
    if (ready_) ready_(last);
    bool reserved = false;
    for (; next_frame_ < last; ++next_frame_) {
      frame(next_frame_, generated);
      // The stretch's rewritten text, guessed from the first frame that rewrites any (a gaze
      // run rewrites the same lines every frame once it turns the head), is reserved at once:
      // no regrowth copying it over and over.
      if (!reserved && !generated.empty()) {
        reserved = true;
        const auto left = static_cast<std::size_t>(last - next_frame_);
        generated.reserve(generated.size() + generated.size() * left / 8 * 9 + 256);
      }
    }
    if (done()) take_source(src_.size());
    pieces.reserve(parts_.size());
    for (const Piece& p : parts_)
      pieces.push_back(p.from_source
                           ? src_.substr(p.begin, p.end - p.begin)
                           : std::string_view(generated).substr(p.begin, p.end - p.begin));
  }

 private:
  // A piece is a run of the source (copied as it is) or a stretch of `generated` (rewritten
  // and added lines, one stretch for lines that follow each other); offsets first, views at
  // the end, as `generated` may still grow.
  struct Piece {
    bool from_source;
    std::size_t begin, end;
  };
  // A bone of the frame whose line changes, and its values as read.
  struct Changed {
    std::uint32_t begin;
    int bone;
    const double* was;
  };
  // A bone whose channels are all kept (Motion::kept_channels), and where they start there.
  struct KeptBone {
    int bone;
    std::size_t at;
  };

  // The kept bones, for frames where only kept channels can differ from what was read (a
  // gaze run's every frame): only their values are then compared. None when a bone is kept in
  // part (every frame then takes the general way).
  void find_kept_bones() {
    const std::vector<int>& kept = m_.kept_channels;
    kept_bones_.reserve(static_cast<std::size_t>(std::max(bones_, 0)));
    for (int b = 0; b < bones_; ++b) {
      const BoneChannels& ch = s_.channels(b);
      if (ch.count == 0) continue;
      const auto first = std::lower_bound(kept.begin(), kept.end(), ch.first);
      int in = 0;
      for (auto it = first; it != kept.end() && *it < ch.first + ch.count; ++it) ++in;
      if (in == 0) continue;
      if (in != ch.count) {
        kept_bones_.clear();
        kept_only_ = false;
        return;
      }
      kept_bones_.push_back({b, static_cast<std::size_t>(first - kept.begin())});
    }
    kept_only_ = true;
  }

  void take_source(std::size_t upto) {
    if (upto > copied_) parts_.push_back({true, copied_, upto});
    copied_ = upto > copied_ ? upto : copied_;
  }
  void take_generated(const std::string& generated, std::size_t from) {
    if (generated.size() <= from) return;
    if (!parts_.empty() && !parts_.back().from_source && parts_.back().end == from)
      parts_.back().end = generated.size();
    else
      parts_.push_back({false, from, generated.size()});
  }
  // Whether the text so far ends a line. Every stretch starts after a frame's lines (or at the
  // text's start), so only a part of this stretch can leave a line open.
  bool ends_with_newline(const std::string& generated) const {
    if (parts_.empty()) return true;
    const Piece& last = parts_.back();
    return (last.from_source ? src_[last.end - 1] : generated[last.end - 1]) == '\n';
  }
  static bool differs(const double* now, const double* was, int count) {
    bool d = false;
    for (int i = 0; i < count; ++i) d |= !bit_equal(now[i], was[i]);
    return d;
  }

  // Calls fn(bone, its channels, its values as read) for each bone of frame f whose values
  // may differ from those read: the kept bones alone while the other channels are as read,
  // else every bone with channels (its values as read read back).
  template <class Fn>
  void for_each_candidate(int f, Fn&& fn) {
    if (kept_only_ && as_read_.only_kept_may_differ(f)) {
      const double* kept = as_read_.kept(f);
      for (const KeptBone& k : kept_bones_) fn(k.bone, s_.channels(k.bone), kept + k.at);
      return;
    }
    as_read_.frame(f, was_.data());
    for (int b = 0; b < bones_; ++b) {
      const BoneChannels& ch = s_.channels(b);
      if (ch.count > 0) fn(b, ch, was_.data() + ch.first);
    }
  }

  void frame(int f, std::string& generated) {
    const double* now = m_.frame(f);
    const std::uint32_t* lines = m_.bone_line.data() + static_cast<std::size_t>(f) *
                                                           static_cast<std::size_t>(m_.line_stride);
    // The lines whose values changed, rewritten in the order they come in; the bones without
    // a line in this frame whose values now differ from the neutral ones they were read with.
    changed_.clear();
    added_.clear();
    for_each_candidate(f, [&](int b, const BoneChannels& ch, const double* was) {
      if (!differs(now + ch.first, was, ch.count)) return;
      if (lines[b] != Motion::kNoLine)
        changed_.push_back({lines[b], b, was});
      else
        added_.push_back(b);
    });
    std::sort(changed_.begin(), changed_.end(),
              [](const Changed& a, const Changed& b) { return a.begin < b.begin; });
    for (const Changed& c : changed_) {
      const AmcLineSpan l = amc_line_at(src_, c.begin);
      const BoneChannels& ch = s_.channels(c.bone);
      take_source(l.begin);
      const std::size_t from = generated.size();
      // The line's own ending, or the clip's for a last line that had none.
      const std::string_view ending =
          l.next == l.end ? std::string_view(m_.line_ending) : src_.substr(l.end, l.next - l.end);
      rewrite_line(generated, src_.substr(l.begin, l.end - l.begin), ending, now + ch.first, c.was,
                   ch.count);
      take_generated(generated, from);
      copied_ = l.next;
    }
    // Before the next frame's number line (or the end): a line of its own for each bone that
    // had none in this frame but whose values now differ from the neutral ones it was read
    // with, then the caller's lines.
    const std::size_t at =
        f + 1 < m_.frame_count() ? m_.frame_begin[static_cast<std::size_t>(f) + 1] : src_.size();
    for (int b : added_) {  // in bone order: both ways visit the bones in order
      take_source(at);
      const std::size_t from = generated.size();
      // A source that ended without a line ending needs one before the added line.
      if (!ends_with_newline(generated)) generated.append(m_.line_ending);
      generated_line(generated, s_, b, now, m_.force_3dof, m_.line_ending);
      take_generated(generated, from);
    }
    if (extra_) {
      take_source(at);
      const std::size_t from = generated.size();
      if (!ends_with_newline(generated)) generated.append(m_.line_ending);
      extra_(f, m_.line_ending, generated);
      take_generated(generated, from);
    }
  }

  const Motion& m_;
  const Skeleton& s_;
  AmcFrameLines extra_;
  FramesReady ready_;
  std::string_view src_;
  int bones_;
  int stretch_;
  AmcValuesAsRead as_read_;
  std::vector<double> was_;  // the frame's values as read
  std::vector<Changed> changed_;
  std::vector<int> added_;  // bones that get a line of their own in the frame
  std::vector<KeptBone> kept_bones_;
  bool kept_only_ = false;  // whether kept_bones_ holds every kept channel
  std::vector<Piece> parts_;
  std::size_t copied_ = 0;  // how far the source has been taken
  int next_frame_ = 0;
};

// Frames per stretch of a written file's pieces: a few MB of text, so that writing a long clip
// holds little of it in memory at once.
constexpr int kFramesPerStretch = 4096;
// The same while the frames are still being gazed: the file follows the gaze closely.
constexpr int kFramesPerStretchFollowing = 256;

}  // namespace

void format_amc_pieces(const Motion& m, const Skeleton& s, std::string& generated,
                       std::vector<std::string_view>& pieces, const AmcFrameLines& extra) {
  generated.clear();
  pieces.clear();
  if (!m.has_source()) {
    format_fresh(m, s, extra, generated);
    pieces.push_back(generated);
    return;
  }
  AmcPieceMaker(m, s, extra, std::max(1, m.frame_count())).make(generated, pieces);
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
                             std::size_t reserve_per_frame, FramesReady ready) {
  FileContent c;
  c.storage = std::make_unique<std::string>();
  if (!m.has_source()) {
    if (ready) ready(m.frame_count());
    format_amc_pieces(m, s, *c.storage, c.pieces, extra);
    return c;
  }
  const int stretch = ready ? kFramesPerStretchFollowing : kFramesPerStretch;
  c.storage->reserve(reserve_per_frame *
                     static_cast<std::size_t>(std::min(stretch, m.frame_count())));
  auto maker = std::make_shared<AmcPieceMaker>(m, s, extra, stretch, std::move(ready));
  maker->make(*c.storage, c.pieces);
  if (!maker->done())
    c.more = [maker](FileContent& next) {
      if (maker->done()) return false;
      maker->make(*next.storage, next.pieces);
      return true;
    };
  return c;
}

Expected<void> write_amc_file(const std::string& path, const Motion& m, const Skeleton& s) {
  FileWrite file{path, amc_file_content(m, s)};
  return write_files_atomic(std::span<FileWrite>(&file, 1));
}

}  // namespace glance
