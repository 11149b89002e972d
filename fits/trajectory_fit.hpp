// trajectory_fit.hpp: identify model 1 or model 2 from encoder logs by multiple shooting.
//
// Each log is cut into segments of `segment_s`. A segment's initial state (θ, θ̇) is a parameter
// block of its own; the model parameters being fitted form one more block (scaled by their start
// values, the fixed ones held by a SubsetManifold), and each log has its angle offset as a block
// of one. A segment's residuals are
//   (θ_model(t_k) + offset − θ_k) / σ_θ         at every sample of the segment, and
//   (y_model(t_end) − y_next(t_end)) / σ_c     continuity with the next segment's state,
// where θ_model integrates the model (RK4 on the logged sample times, `substeps` steps per sample
// interval, currents interpolated linearly between samples) and θ_k = counts · 2π/N is the angle
// as the encoder counts it, from wherever its zero is (docs/model.md §6): the offset absorbs the
// zero and any quantisation convention (floor, round), so none is assumed. Whole revolutions
// between the counter's zero and the data are removed first (the offset is taken modulo a
// revolution and reported in (−π, π]); the offset starts where the model best explains the
// measured acceleration (Savitzky–Golay θ̈ against the equation: scanned over a revolution with
// the start parameters, then refined jointly with the free parameters, no integration); the
// segment states are solved first with the offsets and parameters held, then everything. A log's
// known offset (EncoderLog::known_offset_rad) is held fixed. Glitches the reader excluded
// (EncoderLog::excluded) carry no weight. σ_θ = q/√12 (uniform quantisation) unless set; σ_c is σ_θ
// / continuity weight (θ) and σ_θ · 10 s⁻¹ / continuity weight (θ̇). Segments shorter than the
// inverse of the largest Lyapunov exponent keep the fit well-posed on chaotic records. Derivatives
// are the segments' forward sensitivities (fits/shooting.cpp; Ceres' jets through the integrator
// on the reference path, TrajectoryFitOptions::jacobian). The coil angles are α₁ and α₂
// (coil 1 at +α₁, coil 2 at −α₂; "alpha" frees them as one).
//
// The drive: logged currents carry measurement noise, and used raw as the model's input they are
// errors in the variables in the pendulum's own band (2 mA moved a by 0.5 % on a 0.5 A run, far
// outside its interval). So: drive "none" → zero currents (the channels hold only noise); "sine"
// → a least-squares fit of a DC term and the odd harmonics up to `current_harmonics` of the drive
// frequency to the logged currents (it keeps the amplifier's lag, with more harmonics its
// symmetric clipping, and averages the noise over the window; each harmonic beyond the need feeds
// noise back in: harmonics to 9 moved a by 0.24 % on the same run, so the default is 1, and a
// residual above 20 mA rms, clipping, is a warning), or the
// header's sine without current columns; "constant" / "recorded" → the logged currents,
// Savitzky–Golay smoothed (order 2, `current_half_window`).
//
// Robustness: Ceres applies a loss to a whole residual block, and one segment is one block, so a
// per-sample Huber loss is applied by iteratively reweighted least squares instead (weights
// min(1, c/|r|), `robust_rounds` re-solves), c = huber_scale × the residuals' robust spread
// (1.4826 MAD, at least the noise): a model that misses the data everywhere is not made of
// outliers, and with c in noise units such a fit let the continuity residuals override the data.
//
// Uncertainty. The residual variance s² = 2·cost/(m − p) (so that model mismatch widens the
// intervals) and the AR(1) factor (1+ρ)/(1−ρ) of the residuals' lag-1 autocorrelation ρ
// (quantisation of slow motion and model mismatch make neighbouring residuals alike) scale both
// kinds of interval. Linearised: ceres::Covariance (SPARSE_QR) of the final problem, ±1.96 σ.
// Profile likelihood (the default, `intervals`): for every free parameter and offset, the value
// is fixed at trial points on each side and everything else re-solved (warm-started from the
// optimum moved along the linearised regression); the bound is where 2·cost rises by
// χ²₁(0.95) · k = 3.841 · k, k = max(s² · (1+ρ)/(1−ρ), the residuals' long-run variance along the
// profile's direction (Newey–West, fits/profile.hpp)), found by the secant method on the
// square root of the rise (linear in the value for a quadratic profile), to 5 % of the rise, in at
// most 6 solves a side. A bound the profile does not reach inside the parameter's bounds is
// reported as the bound and flagged open. A sine run's currents are a series fitted to noisy
// channels: the fit is re-solved with each of its coefficients moved by its standard error, and
// the squared moves of every free value are added to both kinds of interval (in quadrature). The
// report shows the profile interval and the linearised one beside it; the coverage of both is
// measured in bench/bench_coverage.cpp.
// A rank-deficient Jacobian (e.g. J free together with every torque: only ratios are seen), a
// correlation above 0.99, an interval wider than the estimate or an open profile bound is
// reported as an identifiability warning; a residual above 1.2 × the noise level, as a model that
// does not explain the data (with what to try). A free value at its bound (start ×/÷
// bound_factor: a guess, not physics) fails the fit (ok false, `at_bound`, the message says so):
// the bound, not the data, decided it. For a pendulum that is not the paper's, `magpend identify`
// (fits/free_decay.hpp) finds starts from the data.
//
// The equation of motion is the one definition of core/model/equation_of_motion.hpp (with its
// partials, eom::AccelerationDerivatives, for the Jacobian); FitModelAcceleration evaluates it in
// double (equal to Pendulum::Rhs).
//
//   TrajectoryFitOptions o;  o.free = {"beta", "c", "gamma", "mc", "ms", "vs", "chi"};
//   TrajectoryFitResult r = FitTrajectories(ModelKind::kFitted, PaperParameters(), logs, o);
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/io/encoder_log.hpp"
#include "core/model/fit_parameters.hpp"
#include "core/model/parameters.hpp"
#include "core/model/pendulum.hpp"

namespace magpend {

struct FittedParameter {
  std::string name, key, symbol, unit;
  bool free = false;
  double start = 0.0, value = 0.0;
  double std_error = std::numeric_limits<double>::quiet_NaN();  // NaN when fixed or not computed
  // The 95 % interval reported: the profile-likelihood one, or the linearised one where the
  // profile was not computed (`interval` says which).
  double ci95_lo = std::numeric_limits<double>::quiet_NaN();
  double ci95_hi = std::numeric_limits<double>::quiet_NaN();
  double linear_lo = std::numeric_limits<double>::quiet_NaN();  // value ∓ 1.96 std_error
  double linear_hi = std::numeric_limits<double>::quiet_NaN();
  std::string interval;                   // "profile", "linearised", or why there is none
  bool open_lo = false, open_hi = false;  // the profile reached the bound without the rise
  int profile_solves = 0;
};

// One log's angle offset θ_measured − θ (modulo a revolution, in (−π, π]), as FittedParameter
// (name "offset", unit rad), with the whole revolutions removed before the fit.
struct FittedOffset {
  std::string source;
  FittedParameter offset;
  long revolutions = 0;
};

// The fitted model over one log: samples of the window, data and model (segment by segment).
struct FittedTrace {
  std::string source;
  std::string currents;  // how the model's drive was obtained from the log
  std::vector<double> t_s, theta_data_rad, theta_model_rad;
  double rms_residual_rad = 0.0;
};

struct TrajectoryFitResult {
  bool ok = false;         // the solver converged and the covariance was computed
  bool converged = false;  // Ceres reported convergence
  std::string message;     // Ceres' report, or why the fit failed
  ModelKind model = ModelKind::kFitted;
  PendulumParameters fitted;                // start parameters with the free ones replaced
  std::vector<FittedParameter> parameters;  // every parameter the model uses, free or fixed
  std::vector<FittedOffset> offsets;        // one per log
  std::vector<std::string> free_names;      // in the order of `correlation` (offsets last)
  Eigen::MatrixXd correlation;              // of the free parameters
  bool identifiable = true;
  std::vector<std::string> warnings;       // identifiability and data notes
  std::vector<std::string> at_bound;       // free parameters that ended at a bound (start ×/÷
                                           // bound_factor): the fit is not ok
  double initial_cost = 0.0, cost = 0.0;   // Ceres cost ½Σr² at the start and the end
  double rms_residual_rad = 0.0;           // over all samples of all logs
  double rms_continuity_rad = 0.0;         // θ mismatch at segment joins
  double noise_rad = 0.0;                  // σ_θ used
  double residual_scale = 1.0;             // s = √(2 cost/(m − p)), in noise units
  double residual_lag1_correlation = 0.0;  // ρ of the residuals, clamped to [0, 0.99]
  double interval_inflation = 1.0;         // √((1+ρ)/(1−ρ)), applied to the intervals
  double residual_to_noise = 0.0;          // RMS within the Huber threshold / noise_rad
  bool explains_data = true;               // residual_to_noise <= 1.2
  std::string interval_method;             // how ci95 was computed, in words
  int profile_solves = 0;                  // re-solves of the profiles, all parameters
  int samples = 0, segments = 0, iterations = 0;
  double seconds = 0.0;          // the whole fit, of which:
  double seconds_profile = 0.0;  // the profile-likelihood intervals' re-solves
  double seconds_drive = 0.0;    // the re-solves that propagate the drive currents' uncertainty
  TrajectoryFitOptions options;
  std::vector<FittedTrace> traces;
  [[nodiscard]] nlohmann::json ToJson() const;
};

// Fits `model` (model 1 or model 2) to the logs, starting from `start` (σ must be set for model 1).
// Never throws for bad data or a failed fit: ok is false and `message` says why.
TrajectoryFitResult FitTrajectories(ModelKind model, const PendulumParameters& start,
                                    const std::vector<EncoderLog>& logs,
                                    const TrajectoryFitOptions& options);

// θ̈ of model 1 or 2 at (θ, θ̇) with coil currents (i1, i2), for doubles, from the fit's parameter
// slots: eom::Acceleration, the template the fit differentiates. Exposed for the tests.
double FitModelAcceleration(ModelKind model, const PendulumParameters& p, double theta,
                            double velocity, double i1, double i2);

// The parameters written by TrajectoryFitResult::ToJson ("parameter_values"), applied over `base`.
// Throws std::runtime_error naming the key when the JSON lacks or mistypes one.
PendulumParameters ParametersFromFitJson(const nlohmann::json& fit, PendulumParameters base);

}  // namespace magpend
