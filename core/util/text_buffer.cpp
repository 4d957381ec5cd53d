#include "core/util/text_buffer.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/io/file_io.h"

namespace glance {

TextBuffer::TextBuffer(std::string text) {
  auto owned = std::make_shared<const std::string>(std::move(text));
  view_ = *owned;
  owner_ = std::move(owned);
}

Expected<TextBuffer> TextBuffer::map_file(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return read_file(path).error();  // the same messages as read_file
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size == 0) {
    // Not a plain non-empty file (a pipe, /dev/stdin, an empty file): read it instead.
    ::close(fd);
    auto text = read_file(path);
    if (!text) return text.error();
    return TextBuffer(std::move(*text));
  }
  const std::size_t size = static_cast<std::size_t>(st.st_size);
  void* p = mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (p == MAP_FAILED) {
    auto text = read_file(path);
    if (!text) return text.error();
    return TextBuffer(std::move(*text));
  }
  TextBuffer b;
  b.owner_ =
      std::shared_ptr<const void>(p, [size](const void* q) { munmap(const_cast<void*>(q), size); });
  b.view_ = std::string_view(static_cast<const char*>(p), size);
  return b;
}

}  // namespace glance
