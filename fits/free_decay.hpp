// free_decay.hpp: identify any pendulum from its free decay, with the friction law the data
// supports (`magpend identify`, docs/identify.md).
//
// The model is the pendulum alone, per unit of inertia, since a free decay sees only ratios:
//   θ̈ = −ω₀² sin θ − f(θ̇),   θ_measured = θ + offset,
// with ω₀² = γ/J (the small-amplitude angular frequency squared, s⁻²) and f = F/J one of the
// friction laws of FrictionLaws():
//   viscous     f = b v                          b = β/J, s⁻¹
//   coulomb     f = c tanh(v/ε)                  c = Mc/J, s⁻²  (dry friction)
//   quadratic   f = d v|v|                       d = drag/J, rad⁻¹  (air drag)
//   and the sums viscous+coulomb, viscous+quadratic and viscous+coulomb+stribeck, where the dry
//   term becomes [c + (s − c) exp(−(v/vs)²)] tanh(v/ε) (s = Ms/J, s⁻²; vs, rad/s).
// ε = 0.002 rad · ω₀ (the velocity of a 2 mrad swing; fixed from the start ω₀, not fitted): well
// below every velocity of a swing worth fitting, wide enough for the integrator near rest.
// J and γ, β, Mc separately need one more fact than a decay holds: given J (a rig owner's
// inertia), the torques are reported in N m as well.
//
// Method. Starts come from the data, not from any preset: the centre of the swing from the
// extremes (weighted 1:2:1, which cancels a linear decay), ω₀ from the zero crossings' periods
// corrected for amplitude (T = T₀ / AGM(1, cos(A/2)), exact for the undamped pendulum), the
// friction from the envelope of the extremes (ln A, A and 1/A against time: exponential, linear
// and hyperbolic decay for viscous, dry and quadratic friction). Each law is fitted by single
// shooting (one RK4 trajectory per log from its fitted initial state, at most T₀/200 a step;
// residuals θ_model + offset − θ_measured at every sample), on windows that double from four
// periods to the whole record so that the phase never slips a cycle. Bounds: ω₀² within ×/÷ 4 of
// its start, vs in [2ε, ω₀·(largest amplitude)], friction coefficients ≥ 0 (physical: friction
// takes energy). A value at a non-physical bound fails the law; a coefficient at 0 is reported.
//
// Noise. σ = max(q/√12, σ_hf): the angle's resolution q (counts, or the printed step read from
// the data) as uniform quantisation, and the high-frequency part of the most flexible converged
// law's residual, σ_hf² = Σ(r_{k+1} − r_k)²/(2(n − 1)) (white noise survives differencing, a
// model's slow mismatch does not). residual_to_noise = rms(r)/σ; a law explains the data when it
// is ≤ 1.5.
//
// Choice. Every law's BIC = n ln(RSS/n) + k ln n and AIC = n ln(RSS/n) + 2k (k: every fitted
// value, offsets and initial states included); the law with the smallest BIC among those that
// converged inside their bounds is chosen, the next is the runner-up, with ΔBIC between them.
// Intervals: ±1.96 σ from (JᵀJ)⁻¹ of Ceres' Jacobian at the optimum (a column-scaled SVD; a
// singular value below 1e-10 of the largest is a rank deficiency: no intervals, the law is not
// ok), scaled by s² = RSS/(n − k) and the AR(1) factor
// (1+ρ)/(1−ρ) of the residuals' lag-1 correlation (quantisation makes neighbours alike).
//
//   FreeDecayResult r = IdentifyFreeDecay(logs, FreeDecayOptions{});
//   if (r.ok) std::cout << r.laws[r.chosen].parameters[0].value;   // ω₀², s⁻²
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/encoder_log.hpp"

namespace magpend {

// The coefficients a law may use, in this order.
enum FreeDecayTerm : int {
  kOmega0Squared,     // ω₀² = γ/J, s⁻²
  kViscousPerJ,       // β/J, s⁻¹
  kCoulombPerJ,       // Mc/J, s⁻²
  kQuadraticPerJ,     // drag/J, rad⁻¹
  kStaticPerJ,        // Ms/J, s⁻²
  kStribeckVelocity,  // vs, rad/s
  kFreeDecayTerms
};

struct FrictionLaw {
  std::string name;        // "viscous+coulomb"
  std::vector<int> terms;  // FreeDecayTerm values besides ω₀²
  std::string formula;     // f(v) in words, e.g. "b v + c tanh(v/ε)"
};
const std::vector<FrictionLaw>& FrictionLaws();
// The law named `name`, or nullptr.
const FrictionLaw* FindFrictionLaw(const std::string& name);

struct FreeDecayOptions {
  std::vector<std::string> laws;  // names of FrictionLaws(); empty: all of them
  double inertia_kg_m2 = 0.0;     // J when known (> 0): torques in N m as well
  double noise_rad = 0.0;         // σ when known (> 0); 0: estimated from the data
  double threshold = 1.5;         // a law explains the data when residual/noise ≤ this
  int max_iterations = 60;        // per window and law
  bool IsValid(std::string* why) const;
};

struct FreeDecayValue {
  std::string key, symbol, unit;  // "omega0_sq_per_s2", "ω₀²", "s⁻²"
  double value = 0.0, start = 0.0;
  double ci95_lo = std::numeric_limits<double>::quiet_NaN();
  double ci95_hi = std::numeric_limits<double>::quiet_NaN();
  double lower = 0.0, upper = std::numeric_limits<double>::infinity();  // the bounds
  bool physical_lower = false;  // the lower bound is physics (friction ≥ 0), not a guess
  bool at_bound = false;        // at a bound that is not physical
  bool at_zero = false;         // at its physical lower bound 0
};

// One log as the fit saw it.
struct FreeDecayLog {
  std::string source;
  std::size_t samples = 0;
  double duration_s = 0.0, median_interval_s = 0.0;
  double resolution_rad = 0.0;     // q: one count
  double centre_rad = 0.0;         // the swing's centre, θ_measured, from the extremes
  double period_s = 0.0;           // median measured period (all amplitudes)
  std::size_t fitted_samples = 0;  // samples [0, fitted_samples) are fitted (the rest after the
                                   // last swing is not)
  double amplitude_start_rad = 0.0, amplitude_end_rad = 0.0;  // first and last extremes
  std::vector<double> peak_t_s, peak_amplitude_rad;  // the envelope: |θ − centre| at extremes
};

struct FreeDecayFit {
  std::string law, formula;
  bool converged = false;
  bool ok = false;                    // converged inside its bounds, with intervals: a candidate
  bool explains_data = false;         // and its residual is at most threshold × the noise
  std::vector<std::string> problems;  // why the law is not ok
  std::vector<FreeDecayValue> parameters;  // ω₀² first, then the law's terms
  std::vector<double> offset_rad, theta0_rad, velocity0_rad_s;  // per log
  double rss = 0.0, rms_residual_rad = 0.0, residual_to_noise = 0.0;
  double bic = 0.0, aic = 0.0;
  int k = 0;  // fitted values
  int iterations = 0;
  // The fitted trajectory of every log at its samples (θ_measured units) and its envelope.
  std::vector<std::vector<double>> theta_model_rad;
  std::vector<std::vector<double>> peak_t_s, peak_amplitude_rad;
};

struct FreeDecayResult {
  bool ok = false;      // a law was chosen, ok, and explains the data
  std::string message;  // why not, in words
  std::vector<FreeDecayLog> logs;
  std::vector<std::vector<double>> t_s, theta_rad;  // the data, t from each log's first sample
  std::vector<FreeDecayFit> laws;                   // in FrictionLaws() order (those asked for)
  int chosen = -1, runner_up = -1;                  // indices into laws
  double delta_bic = std::numeric_limits<double>::quiet_NaN();  // runner-up − chosen
  double noise_rad = 0.0;                                       // σ used for residual_to_noise
  double quantisation_rad = 0.0;                                // q/√12 of the coarsest log
  double high_frequency_rad = 0.0;  // σ_hf of the reference law's residual
  std::string noise_source;         // how noise_rad was obtained, in words
  double epsilon_rad_s = 0.0;       // the dry terms' smoothing ε
  FreeDecayOptions options;
  double seconds = 0.0;
  // What the data determines and what it cannot, in sentences.
  std::vector<std::string> determined, undetermined;
  [[nodiscard]] nlohmann::json ToJson() const;
};

// Identifies the pendulum of `logs` (free decays: currents are ignored). Never throws for bad
// data: ok is false and `message` says why (too few swings, no convergence, ...).
FreeDecayResult IdentifyFreeDecay(const std::vector<EncoderLog>& logs,
                                  const FreeDecayOptions& options);

// The period of the undamped pendulum at amplitude A over its small-amplitude period,
// 1/AGM(1, cos(A/2)). Exposed for the tests.
double LargeAmplitudePeriodFactor(double amplitude_rad);

}  // namespace magpend
