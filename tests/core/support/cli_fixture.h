#pragma once
// A test fixture for running the built glance-cli: a fresh temporary folder per test, and
// run() capturing the exit status, stdout and stderr.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "core/io/file_io.h"

namespace glance::test {

class CliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("glance_cli_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A path inside this test's temporary folder.
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Runs `glance-cli <command> <args>`; the exit status (-1 when killed), stdout in out_ and
  // stderr in err_.
  int run_command(const std::string& command, const std::string& args) {
    const std::string cmd = std::string(GLANCE_CLI) + " " + command + " " + args + " >" +
                            path("stdout.txt") + " 2>" + path("stderr.txt");
    const int status = std::system(cmd.c_str());
    out_ = read_file(path("stdout.txt")).value();
    err_ = read_file(path("stderr.txt")).value();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  int run(const std::string& args) { return run_command("augment", args); }

  std::filesystem::path dir_;
  std::string out_, err_;
};

}  // namespace glance::test
