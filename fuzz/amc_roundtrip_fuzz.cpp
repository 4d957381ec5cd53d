// The exact AMC writer: a clip read against the bundled demo skeleton and written without
// change gives back the input, byte for byte, both as format_amc()'s text and as the pieces an
// export writes (amc_file_content()).

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/amc_reader.h"
#include "core/io/amc_writer.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace glance;
  using namespace glance::fuzz;
  const std::string_view input = as_text(data, size);
  const Skeleton& skeleton = demo_skeleton();
  const Expected<Motion> motion = parse_demo_amc(input, "fuzz.amc");
  if (!motion) return 0;
  GLANCE_FUZZ_CHECK(format_amc(*motion, skeleton) == input);
  FileContent content = amc_file_content(*motion, skeleton);
  std::string joined;
  content.consume([&](std::string_view piece) { joined.append(piece); });
  GLANCE_FUZZ_CHECK(joined == input);
  return 0;
}
