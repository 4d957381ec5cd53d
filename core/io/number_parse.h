#pragma once
// Fast, exact parsing of the decimal numbers motion files are made of. The common case
// ("-12.3456", "7.6e-16") is computed exactly from an integer mantissa and a power of ten
// (Clinger's fast path); anything else falls back to std::from_chars.

#include <cstring>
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
// parse_plain_double() for a number inside a line of a longer text, read eight digits at a
// time: the number at `p` ends at a space, tab, CR or LF (the line's end), and `limit` is the
// end of the whole text. True, with `p` moved past the number, exactly when
// parse_plain_double() accepts that token, with the same value; otherwise nothing moves.
inline bool parse_plain_double_in_text(const char*& p, const char* limit, double& out);
// Parses all of `text` as a decimal int (optional sign). False on overflow or junk.
bool parse_int(std::string_view text, int& out);
// Up to `max` characters of `token` for messages, with "..." when cut.
std::string_view clip_token(std::string_view token, std::size_t max = 40);

namespace number_parse_detail {
inline constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                    1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                    1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
inline constexpr unsigned long long kPow10Int[] = {1ull,     10ull,     100ull,     1000ull,
                                                   10000ull, 100000ull, 1000000ull, 10000000ull};

// How many of the eight bytes at `p` are leading decimal digits (0-8), with the word of the
// bytes less '0' (the first byte lowest). A byte below '0' borrows from those after it, and
// one above '9' + 0x46 carries into them: neither reaches the digits before it.
inline int digit_run(const char* p, unsigned long long& values) {
  unsigned long long w;
  std::memcpy(&w, p, sizeof w);
  values = w - 0x3030303030303030ull;
  const unsigned long long not_digit =
      ((w + 0x4646464646464646ull) | values) & 0x8080808080808080ull;
  return not_digit ? __builtin_ctzll(not_digit) >> 3 : 8;
}

// The number the first `n` (0-7) digit values of `values` make: moved to the top of the
// word (the bytes below become leading zeros), then combined in pairs, fours and eights.
inline unsigned digits_value(unsigned long long values, int n) {
  if (n == 0) return 0;
  unsigned long long x = values << (8 * (8 - n));
  x = x * 10 + (x >> 8);
  x = ((x & 0x000000FF000000FFull) * 0x000F424000000064ull +
       ((x >> 16) & 0x000000FF000000FFull) * 0x0000271000000001ull) >>
      32;
  return static_cast<unsigned>(x);
}

inline bool ends_number(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// The byte-at-a-time way: the token up to the line's next space or end.
inline bool parse_plain_token(const char*& p, const char* limit, double& out) {
  const char* e = p;
  while (e != limit && !ends_number(*e)) ++e;
  const char* q = p;
  if (!parse_plain_double(q, e, out) || q != e) return false;
  p = q;
  return true;
}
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

inline bool parse_plain_double_in_text(const char*& p, const char* limit, double& out) {
  using namespace number_parse_detail;
  // The two words read (sign, up to seven digits, point, eight bytes) stay inside the text.
  if (limit - p < 24) return parse_plain_token(p, limit, out);
  const char* q = p;
  bool negative = false;
  if (*q == '-' || *q == '+') negative = *q++ == '-';
  unsigned long long values;
  const int whole = digit_run(q, values);
  if (whole == 8) return parse_plain_token(p, limit, out);
  unsigned long long mantissa = digits_value(values, whole);
  q += whole;
  int exponent = 0, count = whole;
  if (*q == '.') {
    ++q;
    const int fraction = digit_run(q, values);
    if (fraction == 8) return parse_plain_token(p, limit, out);
    mantissa = mantissa * kPow10Int[fraction] + digits_value(values, fraction);
    q += fraction;
    exponent = -fraction;
    count += fraction;
  }
  if (count == 0) return false;
  if (*q == 'e' || *q == 'E') {
    // At most four exponent digits are read: the number stays within the 24 bytes.
    ++q;
    bool eneg = false;
    if (*q == '-' || *q == '+') eneg = *q++ == '-';
    const char* estart = q;
    int ev = 0;
    while (static_cast<unsigned>(*q - '0') < 10u && ev < 1000) ev = ev * 10 + (*q++ - '0');
    if (q == estart) return false;
    exponent += eneg ? -ev : ev;
  }
  if (!ends_number(*q) || exponent < -22 || exponent > 22) return false;
  double v = static_cast<double>(mantissa);
  v = exponent < 0 ? v / kPow10[-exponent] : v * kPow10[exponent];
  out = negative ? -v : v;
  p = q;
  return true;
}

}  // namespace glance
