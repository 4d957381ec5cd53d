#pragma once
// Fast, exact parsing of the decimal numbers motion files are made of. The common case
// ("-12.3456", "7.6e-16") is computed exactly from an integer mantissa and a power of ten
// (Clinger's fast path); anything else falls back to std::from_chars.

#include <string_view>

namespace glance {

// Parses all of `text` as a finite double. False for anything else (including nan, inf,
// an empty token or trailing characters).
bool parse_double(std::string_view text, double& out);
// Parses all of `text` as a decimal int (optional sign). False on overflow or junk.
bool parse_int(std::string_view text, int& out);
// Up to `max` characters of `token` for messages, with "..." when cut.
std::string_view clip_token(std::string_view token, std::size_t max = 40);

}  // namespace glance
