#pragma once
// Scratch folders and whole-file reads for tests that write files.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/io/file_io.h"

namespace glance::test {

// An empty folder under the system's temporary folder, named after `name`.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("glance_test_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// The file's bytes; a failed test and "" when it cannot be read.
inline std::string slurp(const std::filesystem::path& p) {
  auto text = read_file(p.string());
  EXPECT_TRUE(text) << p;
  return text ? *text : std::string();
}

}  // namespace glance::test
