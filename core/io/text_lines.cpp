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

}  // namespace glance
