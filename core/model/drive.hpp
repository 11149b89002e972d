// drive.hpp: the coil currents as functions of time.
//
// A Drive is an interface so square waves or recorded currents can be added without touching the
// models: constant currents (section 3 of the paper) and sinusoids with a phase (section 4),
// i1 = Im1 sin(ωt), i2 = Im2 sin(ωt − φ), ω = 2πf; and a stepped sine (a sweep of frequency or
// amplitude held step by step, the phase continuous across steps), as a rig's stepped-sine run
// commands it.
//
//   SineDrive d(1.0, 1.0, 1.8, 0.0);   Currents c = d.At(0.1);   // c.i1_a, c.i2_a
#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace magpend {

struct Currents {
  double i1_a = 0.0;  // coil 1 (at +α), A
  double i2_a = 0.0;  // coil 2 (at −α), A
};

class Drive {
 public:
  virtual ~Drive() = default;
  [[nodiscard]] virtual Currents At(double t_s) const = 0;
  // True when At() does not depend on time.
  [[nodiscard]] virtual bool IsConstant() const = 0;
  // {"kind": …, fields with units} for result files.
  [[nodiscard]] virtual nlohmann::json Describe() const = 0;
};

class ConstantDrive final : public Drive {
 public:
  explicit ConstantDrive(Currents c) : c_(c) {}
  [[nodiscard]] Currents At(double) const override { return c_; }
  [[nodiscard]] bool IsConstant() const override { return true; }
  [[nodiscard]] nlohmann::json Describe() const override;

 private:
  Currents c_;
};

class SineDrive final : public Drive {
 public:
  SineDrive(double amplitude_1_a, double amplitude_2_a, double frequency_hz, double phase_rad);
  [[nodiscard]] Currents At(double t_s) const override;
  [[nodiscard]] bool IsConstant() const override { return false; }
  [[nodiscard]] nlohmann::json Describe() const override;
  [[nodiscard]] double frequency_hz() const { return frequency_hz_; }
  [[nodiscard]] double amplitude_1_a() const { return amplitude_1_a_; }
  [[nodiscard]] double amplitude_2_a() const { return amplitude_2_a_; }
  [[nodiscard]] double phase_rad() const { return phase_rad_; }

 private:
  double amplitude_1_a_, amplitude_2_a_, frequency_hz_, phase_rad_, omega_rad_per_s_;
};

// From starts_s[k] on (starts_s[0] = 0, increasing), the sine has frequency frequencies_hz[k] and
// amplitudes amplitudes_a[k] (coils 1, 2; coil 2 lags by phase_rad); the phase Φ(t) runs on
// continuously: Φ(starts_s[k]) is where step k − 1 left it. i1 = a1 sin Φ, i2 = a2 sin(Φ − φ).
class SteppedSineDrive final : public Drive {
 public:
  struct Step {
    double start_s = 0.0, frequency_hz = 1.0, amplitude_1_a = 0.0, amplitude_2_a = 0.0;
  };
  // Throws std::invalid_argument unless the steps start at 0, at increasing times, with
  // frequencies > 0 and finite amplitudes.
  SteppedSineDrive(std::vector<Step> steps, double phase_rad);
  [[nodiscard]] Currents At(double t_s) const override;
  // dI/dt of both coils at t (within a step; the steps' edges are amplitude jumps).
  [[nodiscard]] Currents Slope(double t_s) const;
  // Φ(t), rad (not reduced).
  [[nodiscard]] double Phase(double t_s) const;
  // The step that holds at t (the last one that started at or before t).
  [[nodiscard]] std::size_t StepAt(double t_s) const;
  [[nodiscard]] const std::vector<Step>& steps() const { return steps_; }
  [[nodiscard]] bool IsConstant() const override { return false; }
  [[nodiscard]] nlohmann::json Describe() const override;

 private:
  std::vector<Step> steps_;
  std::vector<double> start_phase_rad_;
  double phase_rad_;
};

}  // namespace magpend
