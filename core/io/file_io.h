#pragma once
// Whole-file reads and atomic writes. Every file Glance writes goes through
// write_files_atomic(): each file is written to a temporary beside it and only then renamed
// over its name, so a reader (or a crash) sees the old file or the new one, never a part.
// The temporary has no name while it is written where the filesystem has O_TMPFILE (a killed
// run leaves nothing); elsewhere (or with GLANCE_NO_TMPFILE set) it is
// ".<name>.glance-tmp.<pid>.<n>", and those of runs that were killed are removed by the next
// write into the same folder.

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/util/error.h"

namespace glance {

Expected<std::string> read_file(const std::string& path);

// What to write into one file: `pieces`, one after the other (no copy into one buffer).
// Pieces may point into `storage`, which the content owns (a heap string, so moving the
// content keeps them valid), or into data that outlives the write (a motion's source text).
// A long file can be made while it is written, in memory of a bounded size: after `pieces`,
// `more` (when set) is called for the next ones until it returns false; each call replaces
// `pieces` and may refill `storage`.
struct FileContent {
  std::unique_ptr<std::string> storage;
  std::vector<std::string_view> pieces;
  std::function<bool(FileContent&)> more;

  // A content that is just `text`.
  static FileContent of_text(std::string text);
  // Calls `f` with every piece of the content in order, making it as it goes (a content can
  // be read so once).
  template <class F>
  void consume(F&& f) {
    do
      for (std::string_view p : pieces) f(p);
    while (more && more(*this));
  }
};

// Blocks until the first `frames` frames of what a content is made from are final: a content
// made while its clip is still being gazed waits so for each stretch of frames. Empty: all
// frames are final already.
using FramesReady = std::function<void(int frames)>;

// One file to write.
struct FileWrite {
  std::string path;
  FileContent content;
};

// Writes every file to a temporary beside it, then renames all of them in one short sequence
// (so outputs of one command are replaced together). Fails, removing every temporary and
// leaving every target as it was, when a folder is missing, a target is a folder, or a write
// fails; a rename that fails after others succeeded is reported, the renamed files stay new.
Expected<void> write_files_atomic(std::span<FileWrite> files);
// One file: `data`, or data given in pieces.
Expected<void> write_file_atomic(const std::string& path, const std::string& data);
Expected<void> write_file_atomic(const std::string& path, std::span<const std::string_view> pieces);
// True when `a` and `b` name the same existing file (or the same path when neither exists).
bool same_file(const std::string& a, const std::string& b);

// What same_file() compares of one path, found once (a guard that compares every output with
// every input asks the file system once a path, not once a pair): the file's device and inode
// when it exists, else the path made canonical as far as it exists.
struct FileIdentity {
  bool exists = false;
  std::uint64_t device = 0, inode = 0;
  std::string canonical;  // when it does not exist
};
FileIdentity file_identity(const std::string& path);
// same_file() of the two paths these were found for.
bool same_file(const FileIdentity& a, const FileIdentity& b);

}  // namespace glance
