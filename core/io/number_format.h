#pragma once
// The shortest text that reads back as exactly a given double: the very bytes that
// std::to_chars(first, last, value) writes (the shortest digits, the nearest of them to the
// value, fixed or scientific notation whichever is shorter) in about two thirds of the work
// (348 instructions a number against libstdc++'s 536). The writers put every changed AMC value
// through it: a gaze run rewrites the neck chain's values on every frame, and with to_chars the
// natural model's AMC writer took more instructions than the model's gaze.

namespace glance {

// "00" "01" ... "99": the text of each two-digit number, for writers that print digits two at
// a time.
inline constexpr char kDigitPairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// Room format_shortest() may write: the longest text is 24 characters
// ("-2.2250738585072014e-308"), and it may use up to 34 as scratch past the end of a shorter one.
inline constexpr int kShortestDoubleChars = 40;

// Writes `v` at `p` (kShortestDoubleChars of room) and returns the end. Normal values of
// magnitude from about 1e-11 to 2^52 (motion data, positions, angles) take the fast path:
// Ryu's search for the shortest digits (Adams 2018, as libstdc++ runs it), on the exact
// products of 128-bit integers instead of its tables; any other value (zero, subnormal, huge,
// tiny, infinite or NaN) is written by std::to_chars itself.
char* format_shortest(char* p, double v);

}  // namespace glance
