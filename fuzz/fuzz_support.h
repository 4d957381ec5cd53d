#pragma once
// What the fuzz targets share. Each target is one LLVMFuzzerTestOneInput: libFuzzer drives it
// in the clang build (GLANCE_FUZZ=ON), replay_main.cpp feeds it the saved inputs in the normal
// build. A broken invariant aborts, so that libFuzzer keeps the input as a crash and the replay
// test fails on it; readers refusing an input is no finding, only a message that breaks the
// promises of Error::str() is.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/kinematics/skeleton.h"
#include "core/motion/motion.h"
#include "core/util/error.h"

// Aborts with the file, the line and the condition when `cond` is false.
#define GLANCE_FUZZ_CHECK(cond) \
  ((cond) ? (void)0 : ::glance::fuzz::invariant_broken(#cond, __FILE__, __LINE__))

namespace glance::fuzz {

[[noreturn]] inline void invariant_broken(const char* what, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: invariant broken: %s\n", file, line, what);
  std::abort();
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A refusal names the file it was given and reads as one printable line: every control byte
// and DEL of the input written as \xNN.
inline void check_error(const Error& error, std::string_view file) {
  GLANCE_FUZZ_CHECK(error.file == file);
  GLANCE_FUZZ_CHECK(!error.message.empty());
  GLANCE_FUZZ_CHECK(error.line >= 0);
  for (const char c : error.str())
    GLANCE_FUZZ_CHECK(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f);
}

// The value `result` holds, or null once its refusal has passed check_error().
template <class T>
const T* accepted(const Expected<T>& result, std::string_view file) {
  if (result) return &result.value();
  check_error(result.error(), file);
  return nullptr;
}

// The bundled demo skeleton (assets/demo/glance-demo.asf, its path compiled in), read once
// (demo_skeleton.cpp: at start-up, through libFuzzer's LLVMFuzzerInitialize); the AMC targets
// read their inputs against it.
const Skeleton& demo_skeleton();
// `text` read as an AMC of the demo skeleton, `file` naming it.
Expected<Motion> parse_demo_amc(std::string_view text, std::string_view file);

}  // namespace glance::fuzz
