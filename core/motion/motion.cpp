#include "core/motion/motion.h"

#include <algorithm>
#include <bit>
#include <numbers>

namespace glance {

double Motion::angle_scale() const {
  return angle_unit == AngleUnit::degrees ? std::numbers::pi / 180.0 : 1.0;
}

int Motion::find_frame(int number) const {
  // Frame numbers normally rise by one; try the direct guess first.
  if (!frame_numbers.empty()) {
    long guess = static_cast<long>(number) - frame_numbers.front();
    if (guess >= 0 && guess < frame_count() && frame_numbers[guess] == number)
      return static_cast<int>(guess);
  }
  auto it = std::find(frame_numbers.begin(), frame_numbers.end(), number);
  return it == frame_numbers.end() ? -1 : static_cast<int>(it - frame_numbers.begin());
}

std::uint64_t channel_print(int channel, double value) {
  // The murmur3 finaliser (a bijection) of the bits, salted by the channel.
  std::uint64_t x = std::bit_cast<std::uint64_t>(value) ^
                    (static_cast<std::uint64_t>(channel) + 1) * 0x9e3779b97f4a7c15ull;
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ull;
  x ^= x >> 33;
  return x;
}

std::uint64_t frame_print(const double* values, int count) {
  std::uint64_t print = 0;
  for (int c = 0; c < count; ++c) print ^= channel_print(c, values[c]);
  return print;
}

}  // namespace glance
