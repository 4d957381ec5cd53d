#pragma once
// Fast, exact parsing of the decimal numbers motion files are made of. The common case
// ("-12.3456", "7.6e-16") is computed exactly from an integer mantissa and a power of ten
// (Clinger's fast path); anything else falls back to std::from_chars.

#include <string_view>

namespace glance {

// Parses all of `text` as a finite double. False for anything else (including nan, inf,
// an empty token or trailing characters).
bool parse_double(std::string_view text, double& out);
// The common case of parse_double() straight from text, without finding the token first:
// parses the number starting at `p` (no leading space) when it is a plain decimal (optional
// sign, digits, optional '.' and digits, optional exponent) of at most 15 significant digits
// whose power of ten is exact, and it ends at `end` or at a space, tab or CR. Then `out` is
// exactly what parse_double() gives for that token, `p` moves past it, and the result is true.
// Otherwise nothing moves and the result is false: the caller takes the token the slow way.
inline bool parse_plain_double(const char*& p, const char* end, double& out);
// Parses all of `text` as a decimal int (optional sign). False on overflow or junk.
bool parse_int(std::string_view text, int& out);
// Up to `max` characters of `token` for messages, with "..." when cut.
std::string_view clip_token(std::string_view token, std::size_t max = 40);

namespace number_parse_detail {
inline constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                    1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                    1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
}  // namespace number_parse_detail

inline bool parse_plain_double(const char*& p, const char* end, double& out) {
  const char* q = p;
  bool negative = false;
  if (q != end && (*q == '-' || *q == '+')) negative = *q++ == '-';
  unsigned long long mantissa = 0;
  const char* digits = q;
  while (q != end && static_cast<unsigned>(*q - '0') < 10u)
    mantissa = mantissa * 10 + static_cast<unsigned>(*q++ - '0');
  int count = static_cast<int>(q - digits);
  int exponent = 0;
  if (q != end && *q == '.') {
    const char* frac = ++q;
    while (q != end && static_cast<unsigned>(*q - '0') < 10u)
      mantissa = mantissa * 10 + static_cast<unsigned>(*q++ - '0');
    exponent = -static_cast<int>(q - frac);
    count += static_cast<int>(q - frac);
  }
  if (count == 0 || count > 15) return false;
  if (q != end && (*q == 'e' || *q == 'E')) {
    ++q;
    bool eneg = false;
    if (q != end && (*q == '-' || *q == '+')) eneg = *q++ == '-';
    const char* estart = q;
    int ev = 0;
    while (q != end && static_cast<unsigned>(*q - '0') < 10u && ev < 1000)
      ev = ev * 10 + (*q++ - '0');
    if (q == estart) return false;
    exponent += eneg ? -ev : ev;
  }
  if (q != end && *q != ' ' && *q != '\t' && *q != '\r') return false;
  if (exponent < -22 || exponent > 22) return false;
  double v = static_cast<double>(mantissa);
  v = exponent < 0 ? v / number_parse_detail::kPow10[-exponent]
                   : v * number_parse_detail::kPow10[exponent];
  out = negative ? -v : v;
  p = q;
  return true;
}

}  // namespace glance
