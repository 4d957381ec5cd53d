#pragma once
// Deterministic, compact number text for the generated demo files.

#include <string>

namespace glance::demo {

// `value` with at most `decimals` decimals, trailing zeros and a bare "-0" removed
// ("12.5", "0", "-3.1416"); the same value always gives the same characters.
std::string number_text(double value, int decimals);

}  // namespace glance::demo
