// random.hpp: SplitMix64, the project's one random generator: fixed and portable, so samples and
// the virtual rig's noise are the same on every platform and standard library (std::
// distributions are implementation-defined).
//
//   SplitMix64 rng(seed);  rng.Next();  rng.Uniform();  rng.Normal();
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace magpend {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform on (0, 1), 53 bits.
  double Uniform() { return (static_cast<double>(Next() >> 11) + 0.5) / 9007199254740992.0; }
  // Standard normal (Box–Muller, one of the pair).
  double Normal() {
    const double u = Uniform(), v = Uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
  }
  [[nodiscard]] std::uint64_t state() const { return state_; }

 private:
  std::uint64_t state_;
};

}  // namespace magpend
