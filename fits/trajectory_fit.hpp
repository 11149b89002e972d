// trajectory_fit.hpp: identify model 1 or model 2 from encoder logs by multiple shooting.
//
// Each log is cut into segments of `segment_s`. A segment's initial state (θ, θ̇) is a parameter
// block of its own; the model parameters being fitted form one more block (scaled by their start
// values, the fixed ones held by a SubsetManifold). A segment's residuals are
//   (θ_model(t_k) − θ_k) / σ_θ                  at every sample of the segment, and
//   (y_model(t_end) − y_next(t_end)) / σ_c     continuity with the next segment's state,
// where θ_model integrates the model (RK4 on the logged sample times, `substeps` steps per sample
// interval, currents interpolated linearly between samples) and θ_k = (counts + ½) q is the
// centre of the encoder's quantisation interval.
// σ_θ = q/√12 (uniform quantisation) unless set; σ_c is σ_θ / continuity
// weight (θ) and σ_θ · 10 s⁻¹ / continuity weight (θ̇). Segments shorter than the inverse of the
// largest Lyapunov exponent keep the fit well-posed on chaotic records. Derivatives are Ceres'
// automatic differentiation (jets through the integrator).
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
// Uncertainty: ceres::Covariance (SPARSE_QR) of the final problem, scaled by the residual variance
// s² = 2·cost/(m − p) so that model mismatch widens the intervals, and by the AR(1) factor
// (1+ρ)/(1−ρ) of the residuals' lag-1 autocorrelation ρ (quantisation of slow motion and model
// mismatch make neighbouring residuals alike); 95 % intervals are ±1.96 σ.
// A rank-deficient Jacobian (e.g. J free together with every torque: only ratios are seen), a
// correlation above 0.99 or an interval wider than the estimate is reported as an identifiability
// warning.
//
// The equation of motion is the one definition of core/model/equation_of_motion.hpp, evaluated
// with jets; FitModelAcceleration evaluates it in double (equal to Pendulum::Rhs).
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
  double ci95_lo = std::numeric_limits<double>::quiet_NaN();
  double ci95_hi = std::numeric_limits<double>::quiet_NaN();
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
  std::vector<std::string> free_names;      // in the order of `correlation`
  Eigen::MatrixXd correlation;              // of the free parameters
  bool identifiable = true;
  std::vector<std::string> warnings;       // identifiability and data notes
  double initial_cost = 0.0, cost = 0.0;   // Ceres cost ½Σr² at the start and the end
  double rms_residual_rad = 0.0;           // over all samples of all logs
  double rms_continuity_rad = 0.0;         // θ mismatch at segment joins
  double noise_rad = 0.0;                  // σ_θ used
  double residual_scale = 1.0;             // s = √(2 cost/(m − p)), in noise units
  double residual_lag1_correlation = 0.0;  // ρ of the residuals, clamped to [0, 0.99]
  double interval_inflation = 1.0;         // √((1+ρ)/(1−ρ)), applied to the intervals
  int samples = 0, segments = 0, iterations = 0;
  double seconds = 0.0;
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
