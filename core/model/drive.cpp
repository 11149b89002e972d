#include "core/model/drive.hpp"

#include <cmath>
#include <numbers>

namespace magpend {

nlohmann::json ConstantDrive::Describe() const {
  return {{"kind", "constant"}, {"current_1_a", c_.i1_a}, {"current_2_a", c_.i2_a}};
}

SineDrive::SineDrive(double amplitude_1_a, double amplitude_2_a, double frequency_hz,
                     double phase_rad)
    : amplitude_1_a_(amplitude_1_a),
      amplitude_2_a_(amplitude_2_a),
      frequency_hz_(frequency_hz),
      phase_rad_(phase_rad),
      omega_rad_per_s_(2.0 * std::numbers::pi * frequency_hz) {}

Currents SineDrive::At(double t) const {
  const double wt = omega_rad_per_s_ * t;
  return {amplitude_1_a_ * std::sin(wt), amplitude_2_a_ * std::sin(wt - phase_rad_)};
}

nlohmann::json SineDrive::Describe() const {
  return {{"kind", "sine"},
          {"amplitude_1_a", amplitude_1_a_},
          {"amplitude_2_a", amplitude_2_a_},
          {"frequency_hz", frequency_hz_},
          {"phase_rad", phase_rad_}};
}

}  // namespace magpend
