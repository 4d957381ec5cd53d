#include "assets/generator/number_text.h"

#include <cstdio>

namespace glance::demo {

std::string number_text(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string text(buffer);
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  // A value that rounds to zero from below prints as "-0"; it is the same number.
  if (text == "-0") text = "0";
  return text;
}

}  // namespace glance::demo
