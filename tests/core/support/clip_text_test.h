#pragma once
// A test over every real clip of ../shared (shared_clips()) with the clip's skeleton and AMC
// text read before it.

#include <string>

#include <gtest/gtest.h>

#include "core/io/asf_reader.h"
#include "core/io/file_io.h"
#include "core/kinematics/skeleton.h"
#include "tests/core/support/shared_data.h"

namespace glance::test {

class ClipTextTest : public ::testing::TestWithParam<Clip> {
 protected:
  void SetUp() override {
    auto skeleton = load_asf(shared_path("mocap/" + GetParam().asf));
    ASSERT_TRUE(skeleton) << skeleton.error().str();
    skeleton_ = std::move(*skeleton);
    auto text = read_file(shared_path("mocap/" + GetParam().amc));
    ASSERT_TRUE(text);
    text_ = std::move(*text);
  }
  Skeleton skeleton_;
  std::string text_;
};

}  // namespace glance::test
