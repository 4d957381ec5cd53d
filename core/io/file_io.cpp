#include "core/io/file_io.h"

#include "core/util/prefault.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <system_error>

#include <sys/stat.h>

namespace glance {

Expected<std::string> read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Error{path, 0, "is a directory, expected a file"};
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return Error{path, 0, std::string("cannot open: ") + std::strerror(errno)};
  // Read in one go into a buffer of the file's size: growing a string chunk by chunk touches
  // (and page-faults) about twice the memory, which costs more than the parse on a VM.
  std::string data;
  struct stat st {};
  if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    data.reserve(static_cast<std::size_t>(st.st_size));
    prefault(data.data(), data.capacity());
    data.resize(static_cast<std::size_t>(st.st_size));
  }
  std::size_t got = data.empty() ? 0 : std::fread(data.data(), 1, data.size(), f);
  data.resize(got);
  char buf[1 << 16];
  std::size_t n;
  // Files that grew meanwhile, pipes and the like: the rest chunk by chunk.
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
  bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) return Error{path, 0, "read error"};
  return data;
}

Expected<bool> write_file_atomic(const std::string& path, const std::string& data) {
  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Error{path, 0, "folder does not exist: " + dir.string()};
  if (fs::is_directory(target, ec)) return Error{path, 0, "is a directory"};
  std::random_device rd;
  fs::path tmp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd() % 1000000));
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return Error{path, 0, std::string("cannot write: ") + std::strerror(errno)};
  bool ok = std::fwrite(data.data(), 1, data.size(), f) == data.size();
  ok = (std::fflush(f) == 0) && ok;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    fs::remove(tmp, ec);
    return Error{path, 0, "write failed (disk full?)"};
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return Error{path, 0, "cannot replace file: " + ec.message()};
  }
  return true;
}

bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

}  // namespace glance
