#pragma once
// The natural model's random numbers: SplitMix64, written out here rather than taken from
// <random>, whose distributions differ between standard libraries -- the same seed must give
// the same bytes on every build.

#include <cstdint>

namespace glance {

class Random {
 public:
  // Starts the sequence of `seed`.
  explicit Random(std::uint64_t seed = 1) { reseed(seed); }
  // Restarts the sequence of `seed`.
  void reseed(std::uint64_t seed) { state_ = seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E5ull; }
  // The next 64 random bits.
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1), 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in (0, 1]: never 0, so logarithms stay finite.
  double uniform_open0() { return 1.0 - uniform(); }

 private:
  std::uint64_t state_ = 0;
};

}  // namespace glance
