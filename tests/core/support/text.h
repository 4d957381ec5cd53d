#pragma once
// Small text helpers shared by the tests.

#include <string>
#include <vector>

namespace glance::test {

// `s` cut at '\n' (line endings other than the '\n' are kept, so CRLF lines end in '\r').
inline std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  size_t b = 0;
  while (b < s.size()) {
    size_t e = s.find('\n', b);
    if (e == std::string::npos) e = s.size();
    out.push_back(s.substr(b, e - b));
    b = e + 1;
  }
  return out;
}

}  // namespace glance::test
