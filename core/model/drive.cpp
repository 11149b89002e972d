#include "core/model/drive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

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

SteppedSineDrive::SteppedSineDrive(std::vector<Step> steps, double phase_rad)
    : steps_(std::move(steps)), phase_rad_(phase_rad) {
  bool ok = !steps_.empty() && steps_.front().start_s == 0.0 && std::isfinite(phase_rad);
  for (std::size_t k = 0; ok && k < steps_.size(); ++k) {
    const Step& s = steps_[k];
    ok = std::isfinite(s.frequency_hz) && s.frequency_hz > 0 && std::isfinite(s.amplitude_1_a) &&
         std::isfinite(s.amplitude_2_a) && (k == 0 || s.start_s > steps_[k - 1].start_s);
  }
  if (!ok)
    throw std::invalid_argument(
        "stepped sine: the steps must start at t = 0, at increasing times, each with a frequency "
        "> 0 and finite amplitudes");
  start_phase_rad_.assign(steps_.size(), 0.0);
  for (std::size_t k = 1; k < steps_.size(); ++k)
    start_phase_rad_[k] = start_phase_rad_[k - 1] + 2.0 * std::numbers::pi *
                                                        steps_[k - 1].frequency_hz *
                                                        (steps_[k].start_s - steps_[k - 1].start_s);
}

std::size_t SteppedSineDrive::StepAt(double t) const {
  const auto it = std::upper_bound(steps_.begin(), steps_.end(), t,
                                   [](double v, const Step& s) { return v < s.start_s; });
  return it == steps_.begin() ? 0 : static_cast<std::size_t>(it - steps_.begin()) - 1;
}

double SteppedSineDrive::Phase(double t) const {
  const std::size_t k = StepAt(t);
  return start_phase_rad_[k] +
         2.0 * std::numbers::pi * steps_[k].frequency_hz * (t - steps_[k].start_s);
}

Currents SteppedSineDrive::At(double t) const {
  const Step& s = steps_[StepAt(t)];
  const double ph = Phase(t);
  return {s.amplitude_1_a * std::sin(ph), s.amplitude_2_a * std::sin(ph - phase_rad_)};
}

Currents SteppedSineDrive::Slope(double t) const {
  const Step& s = steps_[StepAt(t)];
  const double ph = Phase(t), w = 2.0 * std::numbers::pi * s.frequency_hz;
  return {s.amplitude_1_a * w * std::cos(ph), s.amplitude_2_a * w * std::cos(ph - phase_rad_)};
}

nlohmann::json SteppedSineDrive::Describe() const {
  nlohmann::json steps = nlohmann::json::array();
  for (const Step& s : steps_)
    steps.push_back({{"start_s", s.start_s},
                     {"frequency_hz", s.frequency_hz},
                     {"amplitude_1_a", s.amplitude_1_a},
                     {"amplitude_2_a", s.amplitude_2_a}});
  return {{"kind", "stepped_sine"}, {"phase_rad", phase_rad_}, {"steps", steps}};
}

}  // namespace magpend
