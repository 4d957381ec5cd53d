#include "core/io/text_lines.h"

#include <cstring>

namespace glance {

bool LineReader::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  begin_ = pos_;
  const void* nl = std::memchr(text_.data() + pos_, '\n', text_.size() - pos_);
  std::size_t stop =
      nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - text_.data()) : text_.size();
  end_ = stop;
  if (end_ > begin_ && text_[end_ - 1] == '\r') --end_;
  pos_ = nl ? stop + 1 : stop;
  ++line_;
  line = text_.substr(begin_, end_ - begin_);
  return true;
}

std::string_view strip_comment(std::string_view line) {
  std::size_t h = line.find('#');
  return h == std::string_view::npos ? line : line.substr(0, h);
}

bool is_blank(std::string_view line) {
  for (char c : line)
    if (!is_space(c)) return false;
  return true;
}

int binary_data_line(std::string_view text) {
  auto line_of = [&](std::size_t at) {
    int line = 1;
    for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
    return line;
  };
  const std::size_t nul = text.find('\0');
  if (nul != std::string_view::npos) return line_of(nul);
  const std::size_t sample = text.size() < 4096 ? text.size() : 4096;
  std::size_t control = 0, first = 0;
  for (std::size_t i = 0; i < sample; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') || c == 0x7f) {
      if (control++ == 0) first = i;
    }
  }
  if (control >= 4 && control * 100 > sample) return line_of(first);
  return 0;
}

}  // namespace glance
