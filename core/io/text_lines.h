#pragma once
// Line-by-line, token-by-token reading of the plain-text formats (ASF, AMC, environment,
// scene): LF or CRLF, spaces or tabs, '#' comments.

#include <cstddef>
#include <string_view>

namespace glance {

// Walks `text` one line at a time; line numbers are 1-based.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  // The next line without its line ending; false at the end of the text.
  bool next(std::string_view& line);
  int line_number() const { return line_; }
  // Byte offsets of the line last returned and of the one after it.
  std::size_t line_begin() const { return begin_; }
  std::size_t line_end() const { return end_; }
  std::size_t next_begin() const { return pos_; }
  // Moves past a line the caller has read itself: the one at next_begin(), whose text ends at
  // `end` (before its line ending) and after which the next line begins at `next`.
  void take_line(std::size_t end, std::size_t next) {
    begin_ = pos_;
    end_ = end;
    pos_ = next;
    ++line_;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0, begin_ = 0, end_ = 0;
  int line_ = 0;
};

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// The next whitespace-separated token of `rest` (which it consumes); empty at the end.
inline std::string_view next_token(std::string_view& rest) {
  std::size_t i = 0, n = rest.size();
  while (i < n && is_space(rest[i])) ++i;
  std::size_t b = i;
  while (i < n && !is_space(rest[i])) ++i;
  std::string_view tok = rest.substr(b, i - b);
  rest = rest.substr(i);
  return tok;
}

// `line` without a trailing '#' comment.
std::string_view strip_comment(std::string_view line);
// True when `line` has only whitespace.
bool is_blank(std::string_view line);

// Where `text` shows it is not text at all, for the "binary data" message every reader gives:
// the 1-based line of its first NUL byte, or, when control bytes other than white space make
// up more than 1% of its first 4 KiB (at least 4 of them), the line of the first one. 0 for
// text (bytes >= 0x80 count as text: UTF-8 or Latin-1 comments).
int binary_data_line(std::string_view text);

}  // namespace glance
