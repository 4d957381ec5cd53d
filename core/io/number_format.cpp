#include "core/io/number_format.h"

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace glance {

namespace {

typedef unsigned __int128 U128;

// The fast path's range of Ryu's binary exponent e2 (value = m2 * 2^e2 with the significand
// scaled by 4): e2 < 0 keeps every product a fraction of 5^i / 2^q, and e2 >= kLowestE2 keeps
// 5^(-e2 - q) * (4 m2 + 2) below 2^128 (i <= 29: 5^29 < 2^67.3, 4 m2 + 2 < 2^55).
constexpr int kLowestE2 = -90;
// And e2 <= -3 keeps |v| below 2^52, where a whole value's shortest digits, padded with zeros,
// are its exact digits (to_chars writes a larger whole value's exact digits in fixed notation).
constexpr int kHighestE2 = -3;

// floor(log10(5^e)) for 0 <= e <= 2620 (Ryu's log10Pow5).
inline int log10_pow5(int e) {
  return static_cast<int>((static_cast<std::uint32_t>(e) * 732923) >> 20);
}

// 5^i for i <= 27 (5^27 < 2^63).
constexpr auto kPow5 = [] {
  struct Table {
    std::uint64_t v[28];
  } t{};
  t.v[0] = 1;
  for (int i = 1; i < 28; ++i) t.v[i] = t.v[i - 1] * 5;
  return t;
}();

// 5^i for i <= 29 (28 and 29 as a product in 128 bits).
inline U128 pow5_wide(int i) {
  return i <= 27 ? U128{kPow5.v[i]} : U128{kPow5.v[27]} * kPow5.v[i - 27];
}

// Digits of v < 10^17 (the shortest digits of a double are at most 17), largest first: most
// values need 15 to 17.
int decimal_length(std::uint64_t v) {
  std::uint64_t p = 10000000000000000ull;  // 10^16
  for (int n = 17; n > 1; --n, p /= 10)
    if (v >= p) return n;
  return 1;
}

inline void put_pair(char* q, unsigned r) {
  q[0] = kDigitPairs[2 * r];
  q[1] = kDigitPairs[2 * r + 1];
}

// The eight digits of x < 10^8 at q, leading zeros included (32-bit arithmetic only).
inline void put_eight(char* q, std::uint32_t x) {
  const std::uint32_t hi = x / 10000, lo = x % 10000;
  put_pair(q, hi / 100);
  put_pair(q + 2, hi % 100);
  put_pair(q + 4, lo / 100);
  put_pair(q + 6, lo % 100);
}

// Exactly n digits of v < 10^n at p, leading zeros included.
void put_digits(char* p, std::uint64_t v, int n) {
  char* q = p + n;
  while (q - p >= 8) {
    q -= 8;
    put_eight(q, static_cast<std::uint32_t>(v % 100000000));
    v /= 100000000;
  }
  auto rest = static_cast<std::uint32_t>(v);
  while (q - p >= 2) {
    put_pair(q -= 2, rest % 100);
    rest /= 100;
  }
  if (q > p) *p = static_cast<char>('0' + rest);
}

// digits * 10^exponent as to_chars writes it: the shorter of fixed and scientific notation,
// fixed when both are as long.
char* put_decimal(char* p, std::uint64_t digits, int exponent) {
  const int n = decimal_length(digits);
  const int sci_exp = exponent + n - 1;  // of the first digit
  const int abs_sci = sci_exp < 0 ? -sci_exp : sci_exp;
  const int sci_len = n + (n > 1 ? 1 : 0) + 2 + (abs_sci >= 100 ? 3 : 2);
  int fixed_len;
  if (exponent >= 0)
    fixed_len = n + exponent;
  else if (sci_exp >= 0)
    fixed_len = n + 1;
  else
    fixed_len = n + 1 - sci_exp;  // "0." then -sci_exp - 1 zeros
  if (fixed_len <= sci_len) {
    if (exponent >= 0) {
      put_digits(p, digits, n);
      std::memset(p + n, '0', static_cast<std::size_t>(exponent));
      return p + n + exponent;
    }
    if (sci_exp >= 0) {
      // The usual case (a value with a whole part and decimals): all seventeen digit places
      // at once, then the whole part and the decimals each moved in one fixed-size copy (the
      // bytes after the end are scratch, within kShortestDoubleChars).
      char t[17 + 16];
      std::memset(t + 17, '0', 16);  // read past the digits by the second copy
      t[0] = static_cast<char>('0' + digits / 10000000000000000ull);
      const std::uint64_t low = digits % 10000000000000000ull;
      put_eight(t + 1, static_cast<std::uint32_t>(low / 100000000));
      put_eight(t + 9, static_cast<std::uint32_t>(low % 100000000));
      const char* d = t + 17 - n;
      const int whole = sci_exp + 1;
      std::memcpy(p, d, 16);
      p[whole] = '.';
      std::memcpy(p + whole + 1, d + whole, 16);
      return p + n + 1;
    }
    p[0] = '0';
    p[1] = '.';
    const int zeros = -sci_exp - 1;
    std::memset(p + 2, '0', static_cast<std::size_t>(zeros));
    put_digits(p + 2 + zeros, digits, n);
    return p + 2 + zeros + n;
  }
  put_digits(p + 1, digits, n);
  p[0] = p[1];
  if (n > 1) {
    p[1] = '.';
    p += n + 1;
  } else {
    p += 1;
  }
  *p++ = 'e';
  *p++ = sci_exp < 0 ? '-' : '+';
  if (abs_sci >= 100) {
    *p++ = static_cast<char>('0' + abs_sci / 100);
    put_pair(p, static_cast<unsigned>(abs_sci % 100));
  } else {
    put_pair(p, static_cast<unsigned>(abs_sci));
  }
  return p + 2;
}

}  // namespace

char* format_shortest(char* p, double v) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
  const std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const int e2 = biased - 1023 - 52 - 2;
  if (biased == 0 || e2 > kHighestE2 || e2 < kLowestE2)
    return std::to_chars(p, p + kShortestDoubleChars, v).ptr;
  if (bits >> 63) *p++ = '-';
  const std::uint64_t m2 = mantissa | (std::uint64_t{1} << 52);
  const bool accept_bounds = (m2 & 1) == 0;  // round-half-even reads an even one's bounds back
  // The value and the halfway points to its neighbours, scaled by 4: mm is nearer below a
  // power of two, where the next value down is half as far.
  const std::uint64_t mv = 4 * m2, mp = mv + 2;
  const std::uint64_t mm = mv - 1 - ((mantissa != 0 || biased <= 1) ? 1 : 0);
  // Ryu's decimal exponent e10 for e2 < 0, and the exact floors of m * 2^e2 / 10^e10 =
  // m * 5^i / 2^q.
  const int q = log10_pow5(-e2) - (-e2 > 1 ? 1 : 0);
  const int e10 = q + e2;
  const int i = -e2 - q;
  const U128 five = pow5_wide(i);
  const U128 wr = U128{mv} * five, wp = U128{mp} * five, wm = U128{mm} * five;
  std::uint64_t vr = static_cast<std::uint64_t>(wr >> q);
  std::uint64_t vp = static_cast<std::uint64_t>(wp >> q);
  std::uint64_t vm = static_cast<std::uint64_t>(wm >> q);
  // Whether each floor is exact (the digits below it are zeros), as Ryu decides it: mv = 4 m2
  // has two factors of 2, mp and mm at most one, and 5^i none.
  bool vr_trailing_zeros = false, vm_trailing_zeros = false;
  if (q <= 1) {
    vr_trailing_zeros = true;
    if (accept_bounds)
      vm_trailing_zeros = mm % 2 == 0;  // the lower bound itself reads back as v
    else
      --vp;  // the upper bound itself does not
  } else {
    vr_trailing_zeros = (wr & ((U128{1} << q) - 1)) == 0;  // q <= 61 here
  }
  int removed = 0;
  std::uint64_t digits;
  if (!vr_trailing_zeros && !vm_trailing_zeros) {
    // Ryu's common case: drop digits (two at a time while it can) while the bounds still
    // differ above them, then round to nearest.
    bool round_up = false;
    while (vp / 100 > vm / 100) {
      round_up = vr % 100 >= 50;
      vr /= 100;
      vp /= 100;
      vm /= 100;
      removed += 2;
    }
    if (vp / 10 > vm / 10) {  // at most one more, or the pairs would have gone on
      round_up = vr % 10 >= 5;
      vr /= 10;
      vm /= 10;
      ++removed;
    }
    digits = vr + ((vr == vm || round_up) ? 1 : 0);
  } else {
    // Its general loop, which also tracks whether the dropped digits were all zeros (an
    // exact tie rounds to even; an exact lower bound may be kept).
    unsigned last_removed = 0;
    auto drop_digit = [&] {
      vr_trailing_zeros &= last_removed == 0;
      last_removed = static_cast<unsigned>(vr % 10);
      vr /= 10;
      vp /= 10;
      vm /= 10;
      ++removed;
    };
    while (vp / 10 > vm / 10) {
      vm_trailing_zeros &= vm % 10 == 0;
      drop_digit();
    }
    if (vm_trailing_zeros)
      while (vm % 10 == 0) drop_digit();
    if (vr_trailing_zeros && last_removed == 5 && vr % 2 == 0) last_removed = 4;  // even
    digits =
        vr + (((vr == vm && (!accept_bounds || !vm_trailing_zeros)) || last_removed >= 5) ? 1 : 0);
  }
  return put_decimal(p, digits, e10 + removed);
}

}  // namespace glance
