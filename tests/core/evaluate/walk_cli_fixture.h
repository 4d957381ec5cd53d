#pragma once
// glance-cli on the real 07_05 walk with the orbiting test objects (augment_test_support.h)
// written into the test's folder: the set-up the model CLI tests share.

#include <string>

#include "core/gaze/gaze_params.h"
#include "core/gaze/head_frame.h"
#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/file_io.h"
#include "tests/core/evaluate/augment_test_support.h"
#include "tests/core/support/cli_fixture.h"
#include "tests/core/support/shared_data.h"

namespace glance::test {

class WalkCliFixture : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    asf_ = shared_path("mocap/07-walk.asf");
    amc_ = shared_path("mocap/07_05-walk.amc");
    auto s = load_asf(asf_);
    auto m = load_amc(amc_, *s);
    auto h = build_head_frame(*s, GazeParams{});
    env_ = path("scene.environment");
    EXPECT_TRUE(write_file_atomic(env_, orbit_environment(*s, *m, *h)));
  }
  // The clip, its objects and both outputs, named after `tag`, as augment flags.
  std::string clip_args(const std::string& tag) const {
    return "--asf " + asf_ + " --amc " + amc_ + " --env " + env_ + " --out-amc " +
           path(tag + ".amc") + " --out-eyes " + path(tag + ".csv");
  }

  std::string asf_, amc_, env_;
};

}  // namespace glance::test
