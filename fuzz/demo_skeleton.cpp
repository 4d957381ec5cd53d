// The demo skeleton of the AMC targets, read when the fuzzer (or the replay) starts.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "fuzz/fuzz_support.h"

namespace glance::fuzz {

const Skeleton& demo_skeleton() {
  static const Skeleton skeleton = [] {
    Expected<Skeleton> s = load_asf(GLANCE_DEMO_ASF);
    if (!s) {
      std::fprintf(stderr, "%s\n", s.error().str().c_str());
      std::abort();
    }
    return std::move(s).value();
  }();
  return skeleton;
}

Expected<Motion> parse_demo_amc(std::string_view text, std::string_view file) {
  return parse_amc(std::string(text), demo_skeleton(), std::string(file));
}

}  // namespace glance::fuzz

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  glance::fuzz::demo_skeleton();
  return 0;
}
