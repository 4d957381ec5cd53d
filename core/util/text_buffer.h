#pragma once
// Immutable text shared by copies: a string's bytes, or a file mapped straight from the page
// cache (no read() copy, no zero-filled buffer, pages mapped in one go). A clip keeps its
// source text for exact writing; mapping it makes loading a 2.5 MB AMC cost little more
// than parsing it.

#include <memory>
#include <string>
#include <string_view>

#include "core/util/error.h"

namespace glance {

class TextBuffer {
 public:
  TextBuffer() = default;
  explicit TextBuffer(std::string text);
  // Maps the file at `path` read-only (copy-on-write private mapping); fails like read_file.
  static Expected<TextBuffer> map_file(const std::string& path);

  std::string_view view() const { return view_; }
  const char* data() const { return view_.data(); }
  std::size_t size() const { return view_.size(); }
  bool empty() const { return view_.empty(); }

 private:
  std::shared_ptr<const void> owner_;  // the string or the mapping
  std::string_view view_;
};

}  // namespace glance
