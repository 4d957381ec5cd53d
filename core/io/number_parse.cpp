#include "core/io/number_parse.h"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace glance {

namespace {

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

bool slow_parse(std::string_view text, double& out) {
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;
  // from_chars accepts "inf"/"nan"; motion data must not.
  for (const char* p = b; p != e; ++p) {
    char c = *p;
    if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E'))
      return false;
  }
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && std::isfinite(out);
}

}  // namespace

bool parse_double(std::string_view text, double& out) {
  const char* p = text.data();
  const char* e = p + text.size();
  if (p == e) return false;
  bool negative = false;
  if (*p == '-' || *p == '+') {
    negative = *p == '-';
    ++p;
  }
  std::uint64_t mantissa = 0;
  int digits = 0;
  int exponent = 0;
  const char* start = p;
  while (p != e && static_cast<unsigned>(*p - '0') < 10u) {
    mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
    ++digits;
    ++p;
  }
  bool any = p != start;
  if (p != e && *p == '.') {
    ++p;
    const char* frac = p;
    while (p != e && static_cast<unsigned>(*p - '0') < 10u) {
      mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
      ++digits;
      ++p;
    }
    exponent -= static_cast<int>(p - frac);
    any = any || p != frac;
  }
  if (!any) return false;
  if (p != e && (*p == 'e' || *p == 'E')) {
    ++p;
    bool eneg = false;
    if (p != e && (*p == '-' || *p == '+')) {
      eneg = *p == '-';
      ++p;
    }
    const char* estart = p;
    int ev = 0;
    while (p != e && static_cast<unsigned>(*p - '0') < 10u) {
      if (ev < 100000) ev = ev * 10 + (*p - '0');
      ++p;
    }
    if (p == estart) return false;
    exponent += eneg ? -ev : ev;
  }
  if (p != e) return false;
  // Exact when the mantissa fits in 53 bits and the power of ten is itself exact.
  if (digits <= 15 && exponent >= -22 && exponent <= 22) {
    double v = static_cast<double>(mantissa);
    v = exponent < 0 ? v / kPow10[-exponent] : v * kPow10[exponent];
    out = negative ? -v : v;
    return true;
  }
  return slow_parse(text, out);
}

bool parse_int(std::string_view text, int& out) {
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && b != e;
}

std::string_view clip_token(std::string_view token, std::size_t max) {
  return token.size() <= max ? token : token.substr(0, max);
}

}  // namespace glance
