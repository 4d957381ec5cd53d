#include "core/io/file_io.h"

#include "core/util/parallel_for.h"
#include "core/util/prefault.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <random>
#include <set>
#include <system_error>

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <vector>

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

FileContent FileContent::of_text(std::string text) {
  FileContent c;
  c.storage = std::make_unique<std::string>(std::move(text));
  c.pieces.push_back(*c.storage);
  return c;
}

namespace {

namespace fs = std::filesystem;

// A temporary file beside its target, open for writing. Where the filesystem has O_TMPFILE it
// has no name while it is written (a killed run leaves nothing behind); it gets one only just
// before it is renamed over its target.
struct Temporary {
  fs::path target, dir, path;  // path: its name, empty while it has none
  int fd = -1;
  bool replaces = false;  // the target exists (a file the rename replaces)
};

// ".<target name>.glance-tmp.<pid>." : the start of every temporary's name, so that those of
// killed runs can be recognised and swept.
std::string temporary_prefix(const fs::path& target) {
  return "." + target.filename().string() + ".glance-tmp.";
}

// Gives the temporary a fresh name beside its target: links the unnamed file there, or (when
// `create`) creates a named file.
bool name_temporary(Temporary& t, bool create) {
  std::random_device rd;
  const std::string base = temporary_prefix(t.target) + std::to_string(::getpid()) + ".";
  for (int attempt = 0; attempt < 16; ++attempt) {
    const fs::path name = t.dir / (base + std::to_string(rd() % 1000000));
    int rc;
    if (create) {
      t.fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
      rc = t.fd;
    } else {
      const std::string self = "/proc/self/fd/" + std::to_string(t.fd);
      rc = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW);
    }
    if (rc >= 0) {
      t.path = name;
      return true;
    }
    if (errno != EEXIST) return false;
  }
  return false;
}

Expected<void> open_temporary(const std::string& target_path, Temporary& t) {
  t.target = fs::path(target_path);
  t.dir = t.target.has_parent_path() ? t.target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(t.dir, ec))
    return Error{target_path, 0, "folder does not exist: " + t.dir.string()};
  const fs::file_status target = fs::status(t.target, ec);
  if (fs::is_directory(target)) return Error{target_path, 0, "is a directory"};
  t.replaces = fs::is_regular_file(target);
#ifdef O_TMPFILE
  // GLANCE_NO_TMPFILE=1 takes the named path, as on a filesystem without O_TMPFILE (tests).
  static const bool unnamed = std::getenv("GLANCE_NO_TMPFILE") == nullptr;
  // The mode goes through the umask as for any new file.
  if (unnamed) t.fd = ::open(t.dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (t.fd >= 0) return {};
#endif
  if (!name_temporary(t, true))
    return Error{target_path, 0, std::string("cannot write: ") + std::strerror(errno)};
  return {};
}

// Removes the temporaries that runs killed before they finished left in `dir`: named ones of
// processes that are gone. Each folder is looked through once per process (a batch writes
// thousands of files into one), before this process's first write there.
void sweep_stale_temporaries(const fs::path& dir) {
  static std::mutex mutex;
  static std::set<std::string> swept;
  std::error_code ec;
  const std::string key = fs::weakly_canonical(dir, ec).string();
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!swept.insert(key).second) return;
  }
  const std::string marker = ".glance-tmp.";
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t at = name.rfind(marker);
    if (name.empty() || name[0] != '.' || at == std::string::npos) continue;
    char* after = nullptr;
    const long pid = std::strtol(name.c_str() + at + marker.size(), &after, 10);
    if (pid <= 0 || pid == ::getpid() || !after || *after != '.') continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // still running
    std::error_code rm;
    fs::remove(it->path(), rm);
  }
}

// writev in batches of up to IOV_MAX pieces, resuming after partial writes.
bool write_pieces(int fd, std::span<const std::string_view> pieces) {
  std::vector<iovec> iov;
  iov.reserve(std::min<std::size_t>(pieces.size(), IOV_MAX));
  std::size_t next = 0;
  while (next < pieces.size()) {
    iov.clear();
    for (; next < pieces.size() && iov.size() < IOV_MAX; ++next)
      if (!pieces[next].empty())
        iov.push_back({const_cast<char*>(pieces[next].data()), pieces[next].size()});
    std::size_t at = 0;
    while (at < iov.size()) {
      ssize_t w = ::writev(fd, iov.data() + at, static_cast<int>(iov.size() - at));
      if (w < 0) {
        if (errno == EINTR) continue;
        return false;
      }
      auto left = static_cast<std::size_t>(w);
      while (at < iov.size() && left >= iov[at].iov_len) left -= iov[at++].iov_len;
      if (at < iov.size()) {
        iov[at].iov_base = static_cast<char*>(iov[at].iov_base) + left;
        iov[at].iov_len -= left;
      }
    }
  }
  return true;
}

void remove_temporaries(std::vector<Temporary>& temps) {
  std::error_code ec;
  for (Temporary& t : temps) {
    if (t.fd >= 0) ::close(t.fd);
    t.fd = -1;
    if (!t.path.empty()) fs::remove(t.path, ec);
  }
}

}  // namespace

Expected<void> write_files_atomic(std::span<FileWrite> files) {
  // Every temporary is written first, each file on its own core; then all get their names and
  // are renamed over their targets in one short sequence.
  std::vector<Temporary> temps(files.size());
  std::vector<Error> errors(files.size());
  std::vector<char> failed(files.size(), 0);
  parallel_for(files.size(), [&](std::size_t i) {
    if (auto opened = open_temporary(files[i].path, temps[i]); !opened) {
      errors[i] = opened.error();
      failed[i] = 1;
      return;
    }
    sweep_stale_temporaries(temps[i].dir);
    FileContent& content = files[i].content;
    bool written = true;
    do written = write_pieces(temps[i].fd, content.pieces);
    while (written && content.more && content.more(content));
    if (!written) {
      errors[i] = Error{files[i].path, 0, "write failed (disk full?)"};
      failed[i] = 1;
      return;
    }
#ifdef SYNC_FILE_RANGE_WRITE
    // Renamed over an existing file, a new file is first handed to writeback (ext4's
    // auto_da_alloc, so that a crash soon after cannot leave it empty), in the rename itself:
    // one file after another, after all are written. Starting that same writeback here, on
    // this file's own core as soon as it is written, leaves the renames nothing to wait for.
    // Only for a file that replaces one: a new name is written back later by the system.
    if (temps[i].replaces) ::sync_file_range(temps[i].fd, 0, 0, SYNC_FILE_RANGE_WRITE);
#endif
  });
  for (std::size_t i = 0; i < files.size(); ++i)
    if (failed[i]) {
      remove_temporaries(temps);
      return errors[i];
    }
  for (std::size_t i = 0; i < temps.size(); ++i) {
    Temporary& t = temps[i];
    const bool named = !t.path.empty() || name_temporary(t, false);
    const bool closed = ::close(t.fd) == 0;
    t.fd = -1;
    if (!named || !closed) {
      const std::string why = !named ? std::strerror(errno) : "write failed (disk full?)";
      remove_temporaries(temps);
      return Error{files[i].path, 0, "cannot write: " + why};
    }
  }
  for (std::size_t i = 0; i < temps.size(); ++i) {
    std::error_code ec;
    fs::rename(temps[i].path, temps[i].target, ec);
    if (ec) {
      std::vector<Temporary> rest(temps.begin() + static_cast<std::ptrdiff_t>(i), temps.end());
      remove_temporaries(rest);
      return Error{files[i].path, 0, "cannot replace file: " + ec.message()};
    }
  }
  return {};
}

Expected<void> write_file_atomic(const std::string& path, const std::string& data) {
  const std::string_view one[] = {data};
  return write_file_atomic(path, one);
}

Expected<void> write_file_atomic(const std::string& path,
                                 std::span<const std::string_view> pieces) {
  FileWrite file{path, {}};
  file.content.pieces.assign(pieces.begin(), pieces.end());
  return write_files_atomic(std::span<FileWrite>(&file, 1));
}

bool same_file(const std::string& a, const std::string& b) {
  return same_file(file_identity(a), file_identity(b));
}

FileIdentity file_identity(const std::string& path) {
  FileIdentity id;
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.device = static_cast<std::uint64_t>(st.st_dev);
    id.inode = static_cast<std::uint64_t>(st.st_ino);
    return id;
  }
  std::error_code ec;
  id.canonical = std::filesystem::weakly_canonical(path, ec).string();
  return id;
}

bool same_file(const FileIdentity& a, const FileIdentity& b) {
  if (a.exists && b.exists) return a.device == b.device && a.inode == b.inode;
  if (a.exists != b.exists) return false;  // one is there and the other not: two paths
  return a.canonical == b.canonical;
}

}  // namespace glance
