#pragma once
// Where the real motion capture and reference positions live (../shared, never copied),
// and which skeleton each clip plays on (../shared/mocap/README.md).

#include <cctype>
#include <ostream>
#include <string>
#include <vector>

namespace glance::test {

inline std::string shared_path(const std::string& rel) {
  return std::string(GLANCE_SHARED_DIR) + "/" + rel;
}

struct Clip {
  std::string amc;  // file name in mocap/
  std::string asf;
  int frames;
};

// gtest prints parameters with this (test names and failure messages), not as raw bytes.
inline void PrintTo(const Clip& c, std::ostream* os) { *os << c.amc << " on " << c.asf; }

// A clip parameter's test name (INSTANTIATE_TEST_SUITE_P's name generator): the AMC file
// name without ".amc", every other character than a letter or digit as '_'.
struct ClipTestName {
  template <class ParamInfo>
  std::string operator()(const ParamInfo& info) const {
    std::string n = info.param.amc.substr(0, info.param.amc.size() - 4);
    for (char& c : n)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return n;
  }
};

inline const std::vector<Clip>& shared_clips() {
  static const std::vector<Clip> clips = {
      {"07_05-walk.amc", "07-walk.asf", 517},
      {"09_06-run.amc", "09-run.asf", 141},
      {"131_04-dance.amc", "131-dance.asf", 1086},
      {"135_06-martialArts.amc", "135-martialArts.asf", 3261},
      {"08_04.amc", "08.asf", 484},
      {"02_01-crlf.amc", "12-crlf.asf", 343},
      {"Dance_LinearEuler_15.amc", "131-dance.asf", 1086},
      {"nonCMU-tabs.amc", "nonCMU-tabs.asf", 300},
  };
  return clips;
}

}  // namespace glance::test
