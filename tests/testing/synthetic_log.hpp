// synthetic_log.hpp: encoder logs of model 1 or 2 with known truth, for the fit tests and the
// coverage study (bench/bench_coverage.cpp): the coil angles α₁ ≠ α₂ allowed, an encoder of N
// counts that floors or rounds, its zero at an arbitrary offset (whole revolutions included),
// sample times jittered (and logged as taken), currents logged with noise.
//
//   SyntheticRun run;  run.model = ModelKind::kFitted;  run.truth = PaperParameters();
//   run.offset_rad = 12.3;  run.rounding = true;
//   EncoderLog log = MakeSyntheticLog(run);
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include "core/io/encoder_log.hpp"
#include "core/model/equation_of_motion.hpp"
#include "core/model/pendulum.hpp"
#include "core/model/random.hpp"
#include "core/solve/integrator.hpp"
#include "core/solve/ode.hpp"

namespace magpend::test {

struct SyntheticRun {
  ModelKind model = ModelKind::kFitted;
  PendulumParameters truth = PaperParameters();  // σ set for model 1
  double alpha_1_rad = NAN, alpha_2_rad = NAN;   // NaN: truth.alpha_rad
  bool sine = false;                             // a sine drive, or none (a free decay)
  double amplitude_1_a = 0.0, amplitude_2_a = 0.0, frequency_hz = 1.0, phase_rad = 0.0;
  std::array<double, 2> initial_state = {0.8, 0.0};
  double duration_s = 6.0;
  double counts_per_rev = 4000.0;
  bool rounding = false;          // counts = round(·) instead of floor(·)
  double offset_rad = 0.0;        // θ_measured − θ (the counter's zero), any size
  double jitter_s = 2e-5;         // standard deviation of the sample times (logged as taken)
  double current_noise_a = 2e-3;  // of the logged currents
  std::uint64_t seed = 1;
};

class SyntheticPendulum final : public OdeSystem {
 public:
  explicit SyntheticPendulum(const SyntheticRun& r) : r_(r) {
    m_ = ModelCoefficientsFor(r.model, r.truth);
    if (std::isfinite(r.alpha_1_rad)) m_.alpha_1 = r.alpha_1_rad;
    if (std::isfinite(r.alpha_2_rad)) m_.alpha_2 = r.alpha_2_rad;
  }
  [[nodiscard]] std::size_t Dimension() const override { return 2; }
  [[nodiscard]] std::array<double, 2> Currents(double t) const {
    if (!r_.sine) return {0.0, 0.0};
    const double w = 2 * std::numbers::pi * r_.frequency_hz;
    return {r_.amplitude_1_a * std::sin(w * t), r_.amplitude_2_a * std::sin(w * t - r_.phase_rad)};
  }
  void Rhs(double t, const double* y, double* dy) const override {
    const auto c = Currents(t);
    dy[0] = y[1];
    dy[1] = eom::Acceleration(r_.model, m_, y[0], y[1], c[0], c[1]);
  }

 private:
  const SyntheticRun& r_;
  ModelCoefficients<double> m_;
};

inline EncoderLog MakeSyntheticLog(const SyntheticRun& r) {
  const SyntheticPendulum sys(r);
  SplitMix64 rng(r.seed);
  const int n = static_cast<int>(r.duration_s * 1000.0) + 1;
  TrajectoryRequest req;
  req.y0 = {r.initial_state[0], r.initial_state[1]};
  for (int k = 1; k < n; ++k)
    req.output_times.push_back(k * 1e-3 + r.jitter_s * std::clamp(rng.Normal(), -4.0, 4.0));
  req.t_end = req.output_times.back();
  IntegratorOptions o;
  o.rtol = 1e-11;
  o.atol = 1e-13;
  o.max_step = 2.5e-4;
  const TrajectoryResult tr = Integrate(sys, req, o);
  if (!tr.ok()) throw std::runtime_error("synthetic log: " + tr.message);
  EncoderLog log;
  log.source = "synthetic.csv";
  log.counts_per_rev = r.counts_per_rev;
  log.sample_rate_hz = 1000.0;
  log.drive = r.sine ? "sine" : "none";
  if (r.sine) {
    log.drive_frequency_hz = r.frequency_hz;
    log.drive_amplitude_1_a = r.amplitude_1_a;
    log.drive_amplitude_2_a = r.amplitude_2_a;
    log.drive_phase_rad = r.phase_rad;
  }
  const double q = 2 * std::numbers::pi / r.counts_per_rev;
  auto push = [&](double t, double th) {
    const auto c = sys.Currents(t);
    const double x = (th + r.offset_rad) / q;
    log.t_s.push_back(t);
    log.counts.push_back(r.rounding ? std::round(x) : std::floor(x));
    log.i1_a.push_back(c[0] + r.current_noise_a * rng.Normal());
    log.i2_a.push_back(c[1] + r.current_noise_a * rng.Normal());
  };
  push(0.0, r.initial_state[0]);
  for (std::size_t k = 0; k < tr.times.size(); ++k) push(tr.times[k], tr.states[k][0]);
  return log;
}

// The offset a fit should find for the run: offset_rad modulo a revolution in (−π, π], less
// half a count for a flooring encoder (its mean error).
inline double ExpectedOffset(const SyntheticRun& r) {
  const double q = 2 * std::numbers::pi / r.counts_per_rev;
  double w = std::remainder(r.offset_rad - (r.rounding ? 0.0 : 0.5 * q), 2 * std::numbers::pi);
  if (w <= -std::numbers::pi) w += 2 * std::numbers::pi;
  return w;
}

}  // namespace magpend::test
