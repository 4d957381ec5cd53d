#include "core/motion/motion.h"

#include <algorithm>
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

}  // namespace glance
