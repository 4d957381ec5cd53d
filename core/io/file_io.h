#pragma once
// Whole-file reads and atomic writes (temporary file in the same folder, then rename).

#include <span>
#include <string>
#include <string_view>

#include "core/util/error.h"

namespace glance {

Expected<std::string> read_file(const std::string& path);
// Writes `data` to `path` atomically; an existing file is replaced only by the rename.
Expected<bool> write_file_atomic(const std::string& path, const std::string& data);
// The same for data given in pieces, written one after the other (no copy into one buffer).
Expected<bool> write_file_atomic(const std::string& path, std::span<const std::string_view> pieces);
// True when `a` and `b` name the same existing file (or the same path when neither exists).
bool same_file(const std::string& a, const std::string& b);

}  // namespace glance
