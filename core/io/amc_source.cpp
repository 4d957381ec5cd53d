#include "core/io/amc_source.h"

#include <algorithm>
#include <cstring>

#include "core/io/number_parse.h"
#include "core/io/text_lines.h"

namespace glance {

AmcLineSpan amc_line_at(std::string_view text, std::size_t begin) {
  // As LineReader splits lines: at '\n', the line without a '\r' before it.
  const void* nl = std::memchr(text.data() + begin, '\n', text.size() - begin);
  AmcLineSpan line{begin, text.size(), text.size()};
  if (nl) {
    line.end = static_cast<std::size_t>(static_cast<const char*>(nl) - text.data());
    line.next = line.end + 1;
  }
  if (line.end > begin && text[line.end - 1] == '\r') --line.end;
  return line;
}

AmcValuesAsRead::AmcValuesAsRead(const Motion& motion, const Skeleton& skeleton)
    : m_(motion), s_(skeleton), kept_(static_cast<std::size_t>(motion.channel_count), 0) {
  for (int c : m_.kept_channels)
    if (c < m_.channel_count) kept_[static_cast<std::size_t>(c)] = 1;
  others_.reserve(static_cast<std::size_t>(std::max(m_.channel_count, 0)));
  for (int c = 0; c < m_.channel_count; ++c)
    if (!kept_[static_cast<std::size_t>(c)]) others_.push_back(c);
  // A fingerprint is the XOR of its channels' terms: the kept channels' share is taken out.
  const std::size_t k = m_.kept_channels.size();
  const int frames = std::min(m_.frame_count(), static_cast<int>(m_.value_print.size()));
  print_of_others_.resize(static_cast<std::size_t>(std::max(frames, 0)));
  for (int f = 0; f < frames; ++f) {
    std::uint64_t print = m_.value_print[static_cast<std::size_t>(f)];
    const double* kept = m_.kept_values.data() + static_cast<std::size_t>(f) * k;
    for (std::size_t i = 0; i < k; ++i)
      if (const int c = m_.kept_channels[i]; c < m_.channel_count)
        print ^= channel_print(c, kept[i]);
    print_of_others_[static_cast<std::size_t>(f)] = print;
  }
}

bool AmcValuesAsRead::only_kept_may_differ(int f) const {
  if (f < 0 || static_cast<std::size_t>(f) >= print_of_others_.size()) return false;
  const double* now = m_.frame(f);
  std::uint64_t print = 0;
  for (int c : others_) print ^= channel_print(c, now[c]);
  return print == print_of_others_[static_cast<std::size_t>(f)];
}

void AmcValuesAsRead::frame(int f, double* was) const {
  const int cc = m_.channel_count;
  const double* now = m_.frame(f);
  const std::size_t k = m_.kept_channels.size();
  const double* kept = m_.kept_values.data() + static_cast<std::size_t>(f) * k;
  // The frame as read if only kept channels changed, and its fingerprint.
  std::memcpy(was, now, static_cast<std::size_t>(cc) * sizeof(double));
  for (std::size_t i = 0; i < k; ++i)
    if (const int c = m_.kept_channels[i]; c < cc) was[c] = kept[i];
  if (frame_print(was, cc) == m_.value_print[static_cast<std::size_t>(f)]) return;
  // Another value changed: every channel not kept as its line has it (each value parses to
  // the same bits as when the clip was read: number_parse.h), or the neutral 0 without one.
  const std::string_view text = m_.source.view();
  const std::uint32_t* lines =
      m_.bone_line.data() + static_cast<std::size_t>(f) * static_cast<std::size_t>(m_.line_stride);
  const int bones = std::min(s_.bone_count(), m_.line_stride);
  for (int b = 0; b < bones; ++b) {
    const BoneChannels& ch = s_.channels(b);
    if (ch.count == 0 || ch.first + ch.count > cc) continue;
    std::string_view rest;
    if (lines[b] != Motion::kNoLine) {
      const AmcLineSpan span = amc_line_at(text, lines[b]);
      rest = text.substr(span.begin, span.end - span.begin);
      next_token(rest);  // the bone's name
    }
    for (int d = 0; d < ch.count; ++d) {
      const std::string_view token = next_token(rest);
      const int c = ch.first + d;
      if (kept_[static_cast<std::size_t>(c)]) continue;
      was[c] = 0.0;
      if (!token.empty()) parse_double(token, was[c]);
    }
  }
}

namespace {

// The channels of `bones`, increasing, each once.
std::vector<int> channels_of(const Skeleton& skeleton, std::span<const int> bones) {
  std::vector<int> channels;
  for (int b : bones) {
    if (b < 0 || b >= skeleton.bone_count()) continue;
    const BoneChannels& ch = skeleton.channels(b);
    for (int d = 0; d < ch.count; ++d) channels.push_back(ch.first + d);
  }
  std::sort(channels.begin(), channels.end());
  channels.erase(std::unique(channels.begin(), channels.end()), channels.end());
  return channels;
}

}  // namespace

void keep_values_as_read_just_read(Motion& motion, const Skeleton& skeleton,
                                   std::span<const int> bones) {
  if (!motion.has_source()) return;
  std::vector<int> channels = channels_of(skeleton, bones);
  const std::size_t k = channels.size(), cc = static_cast<std::size_t>(motion.channel_count);
  std::vector<double> kept(static_cast<std::size_t>(motion.frame_count()) * k);
  for (std::size_t f = 0; f < static_cast<std::size_t>(motion.frame_count()); ++f)
    for (std::size_t i = 0; i < k; ++i)
      kept[f * k + i] = motion.values[f * cc + static_cast<std::size_t>(channels[i])];
  motion.kept_channels = std::move(channels);
  motion.kept_values = std::move(kept);
}

void keep_values_as_read(Motion& motion, const Skeleton& skeleton, std::span<const int> bones) {
  if (!motion.has_source()) return;  // a clip made in memory is written afresh anyway
  std::vector<int> channels = channels_of(skeleton, bones);
  if (std::includes(motion.kept_channels.begin(), motion.kept_channels.end(), channels.begin(),
                    channels.end()))
    return;
  const std::size_t k = channels.size();
  std::vector<double> kept(static_cast<std::size_t>(motion.frame_count()) * k);
  std::vector<double> was(static_cast<std::size_t>(motion.channel_count));
  const AmcValuesAsRead as_read(motion, skeleton);
  for (int f = 0; f < motion.frame_count(); ++f) {
    as_read.frame(f, was.data());
    for (std::size_t i = 0; i < k; ++i)
      kept[static_cast<std::size_t>(f) * k + i] = was[static_cast<std::size_t>(channels[i])];
  }
  motion.kept_channels = std::move(channels);
  motion.kept_values = std::move(kept);
}

}  // namespace glance
