#include "core/io/amc_writer.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

#include "core/io/amc_source.h"
#include "core/io/file_io.h"
#include "core/io/text_lines.h"
#include "core/util/parallel_for.h"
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

// The pieces of a clip read from AMC text, made a stretch of frames at a time (each stretch's
// text does not depend on how the frames were split), from frame `first` to the end; `end()`
// may be moved earlier while it makes them (another maker then makes the rest). Allocates on
// construction only, beyond the growth of the caller's `generated`.
class AmcPieceMaker {
 public:
  AmcPieceMaker(const Motion& m, const Skeleton& s, AmcFrameLines extra, int frames_per_stretch,
                FramesReady ready = {}, int first = 0)
      : m_(m),
        s_(s),
        extra_(std::move(extra)),
        ready_(std::move(ready)),
        src_(m.source.view()),
        bones_(std::min(s.bone_count(), m.line_stride)),
        stretch_(frames_per_stretch),
        as_read_(m, s),
        was_(static_cast<std::size_t>(m.channel_count)),
        copied_(first > 0 ? m.frame_begin[static_cast<std::size_t>(first)] : 0),
        next_frame_(first),
        end_(m.frame_count()) {
    changed_.reserve(static_cast<std::size_t>(bones_));
    // A run of the source and a stretch of generated text a frame, usually.
    parts_.reserve(2 * static_cast<std::size_t>(std::min(stretch_, m.frame_count())) + 16);
  }

  bool done() const { return next_frame_ >= end_; }
  int next_frame() const { return next_frame_; }
  // The frame this maker stops before (the clip's end unless moved).
  int& end() { return end_; }
  // The frames of the next stretch: [next_frame(), returned).
  int stretch_end() const { return std::min(end_, next_frame_ + stretch_); }

  // The pieces of the next stretch of frames (the last one ends the text, or the source up to
  // end()'s frame) in place of `pieces`; `generated` is cleared and refilled.
  void make(std::string& generated, std::vector<std::string_view>& pieces) {
    generated.clear();
    pieces.clear();
    parts_.clear();
    const int last = stretch_end();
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
    if (done())
      take_source(end_ < m_.frame_count() ? m_.frame_begin[static_cast<std::size_t>(end_)]
                                          : src_.size());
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
  // A bone of the frame whose line changes.
  struct Changed {
    std::uint32_t begin;
    int bone;
  };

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
  bool differs(const double* now, const BoneChannels& ch) const {
    bool d = false;
    for (int i = 0; i < ch.count; ++i) d |= !bit_equal(now[ch.first + i], was_[ch.first + i]);
    return d;
  }

  void frame(int f, std::string& generated) {
    const double* now = m_.frame(f);
    as_read_.frame(f, was_.data());
    const std::uint32_t* lines = m_.bone_line.data() + static_cast<std::size_t>(f) *
                                                           static_cast<std::size_t>(m_.line_stride);
    // The lines whose values changed, rewritten in the order they come in.
    changed_.clear();
    for (int b = 0; b < bones_; ++b) {
      const BoneChannels& ch = s_.channels(b);
      if (ch.count > 0 && lines[b] != Motion::kNoLine && differs(now, ch))
        changed_.push_back({lines[b], b});
    }
    std::sort(changed_.begin(), changed_.end(),
              [](const Changed& a, const Changed& b) { return a.begin < b.begin; });
    for (const Changed& c : changed_) {
      const AmcLineSpan l = amc_line_at(src_, c.begin);
      const BoneChannels& ch = s_.channels(c.bone);
      take_source(l.begin);
      const std::size_t from = generated.size();
      rewrite_line(generated, src_.substr(l.begin, l.end - l.begin), now + ch.first,
                   was_.data() + ch.first, ch.count);
      generated.append(src_.substr(l.end, l.next - l.end));
      if (l.next == l.end) generated.append(m_.line_ending);
      take_generated(generated, from);
      copied_ = l.next;
    }
    // Before the next frame's number line (or the end): a line of its own for each bone that
    // had none in this frame but whose values now differ from the neutral ones it was read
    // with, then the caller's lines.
    const std::size_t at =
        f + 1 < m_.frame_count() ? m_.frame_begin[static_cast<std::size_t>(f) + 1] : src_.size();
    for (int b = 0; b < bones_; ++b) {
      const BoneChannels& ch = s_.channels(b);
      if (ch.count == 0 || lines[b] != Motion::kNoLine || !differs(now, ch)) continue;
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
  std::vector<Piece> parts_;
  std::size_t copied_;  // how far the source has been taken
  int next_frame_;
  int end_;
};

// Frames per stretch of a written file's pieces: a few MB of text, so that writing a long clip
// holds little of it in memory at once.
constexpr int kFramesPerStretch = 4096;
// The same while the frames are still being gazed: the file follows the gaze closely.
constexpr int kFramesPerStretchFollowing = 256;
// The fewest frames a second core takes over (fewer cost about as much to hand over as they
// take to make).
constexpr int kFewestFramesForASecondCore = 512;

// A clip's AMC text made on two cores while it is written: the writing thread makes stretches
// from the start as their frames become final, and a helper, once every frame is final, claims
// the frames from half-way between where the first has got to and the end and makes them,
// which the writing thread then writes after its own. One word, changed by compare-and-swap,
// holds the frame the writing thread's stretch ends before, or the frame claimed.
class TwoCoreAmc {
 public:
  TwoCoreAmc(const Motion& m, const Skeleton& s, FramesReady ready, int* helper_first)
      : m_(m),
        s_(s),
        ready_(ready),
        front_(m, s, {}, kFramesPerStretchFollowing, ready),
        helper_first_(helper_first) {
    helper_ = std::thread([this] { help(); });
  }
  ~TwoCoreAmc() {
    if (helper_.joinable()) helper_.join();
  }
  TwoCoreAmc(const TwoCoreAmc&) = delete;
  TwoCoreAmc& operator=(const TwoCoreAmc&) = delete;

  // The next pieces of the text in place of `c`'s; false after the last.
  bool next(FileContent& c) {
    if (!front_done_) {
      if (take_stretch()) {
        front_.make(*c.storage, c.pieces);
        return true;
      }
      front_done_ = true;
      helper_.join();
    }
    if (chunk_ >= chunks_.size()) return false;
    c.storage = std::move(chunks_[chunk_].storage);
    c.pieces = std::move(chunks_[chunk_].pieces);
    ++chunk_;
    return true;
  }

 private:
  static constexpr std::uint64_t kClaimed = std::uint64_t{1} << 63;

  // Before the writing thread's next stretch: says where it ends, or ends it at the claimed
  // frame; false when the writing thread has no frame left.
  bool take_stretch() {
    std::uint64_t v = word_.load(std::memory_order_acquire);
    while (!(v & kClaimed)) {
      if (front_.done()) return false;
      const auto end = static_cast<std::uint64_t>(front_.stretch_end());
      if (word_.compare_exchange_weak(v, end, std::memory_order_acq_rel)) return true;
    }
    front_.end() = std::min(front_.end(), static_cast<int>(v & ~kClaimed));
    return !front_.done();
  }

  void help() {
    if (ready_) ready_(m_.frame_count());
    const int n = m_.frame_count();
    std::uint64_t v = word_.load(std::memory_order_acquire);
    int first;
    do {
      const int taken = static_cast<int>(v);  // the writing thread's frames end before it
      first = taken + (n - taken) / 2;
      if (n - first < kFewestFramesForASecondCore) return;
    } while (!word_.compare_exchange_weak(v, kClaimed | static_cast<std::uint64_t>(first),
                                          std::memory_order_acq_rel));
    if (helper_first_) *helper_first_ = first;
    AmcPieceMaker back(m_, s_, {}, kFramesPerStretch, {}, first);
    while (!back.done()) {
      Chunk chunk{std::make_unique<std::string>(), {}};
      back.make(*chunk.storage, chunk.pieces);
      chunks_.push_back(std::move(chunk));
    }
  }

  // Text the helper made: its own generated lines and pieces.
  struct Chunk {
    std::unique_ptr<std::string> storage;
    std::vector<std::string_view> pieces;
  };

  const Motion& m_;
  const Skeleton& s_;
  FramesReady ready_;
  AmcPieceMaker front_;
  std::atomic<std::uint64_t> word_{0};
  std::thread helper_;
  bool front_done_ = false;
  std::vector<Chunk> chunks_;
  std::size_t chunk_ = 0;
  int* helper_first_;  // where to say the helper's first frame (may be null)
};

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
                             std::size_t reserve_per_frame, FramesReady ready,
                             int* second_core_first) {
  if (second_core_first) *second_core_first = -1;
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
  if (ready && !extra && m.frame_count() >= 2 * kFewestFramesForASecondCore &&
      parallel_for_threads() >= 2) {
    auto two = std::make_shared<TwoCoreAmc>(m, s, std::move(ready), second_core_first);
    two->next(c);
    c.more = [two](FileContent& next) { return two->next(next); };
    return c;
  }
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
