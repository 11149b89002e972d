// fit_parameters.hpp: what a trajectory fit (fits/trajectory_fit) may free, and its options.
//
// The table FitParameters() names every model parameter a fit can identify (short name as on the
// command line, spec key, symbol, unit, which models use it); its rows are indexed by fit_slot.
// The coil angles are two parameters, α₁ (coil 1 at +α₁) and α₂ (coil 2 at −α₂), so that a
// mounting error is identified instead of biasing the torque's strength; the name "alpha" frees
// them tied together (one angle, as the models have). Besides these, a fit identifies one angle
// offset per log (θ_measured = θ + offset, docs/model.md §6), free unless the log's offset is
// known.
// TrajectoryFitOptions are the settings of one fit, read by specs and the CLI; the fit itself,
// which needs Ceres, lives in fits/. Here so that the spec reader can validate a fit without
// linking Ceres.
//
//   int k = FitParameterIndex("Mc");            // fit_slot::kMc
//   double v = GetFitParameter(PaperParameters(), k);
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/model/parameters.hpp"
#include "core/model/pendulum.hpp"

namespace magpend {

namespace fit_slot {
enum : int {
  kJ,
  kBeta,
  kC,
  kGamma,
  kMc,
  kMs,
  kVs,
  kChi,
  kAlpha1,
  kAlpha2,
  kSigma,
  kEpsilon,
  kA,
  kB,
  kCount
};
}  // namespace fit_slot

// The parameters a trajectory fit can free: short name (as on the command line), the spec key of
// ParameterFields() (or "epsilon"), and which models use it.
struct FitParameterInfo {
  const char* name;       // "beta"
  const char* key;        // "beta_nm_s_per_rad"
  const char* symbol;     // "β"
  const char* unit;       // "N m s/rad"
  bool model_1, model_2;  // used by model 1 / model 2
};
const std::vector<FitParameterInfo>& FitParameters();
// Index into FitParameters() of a short name or a spec key; -1 when unknown (also for "alpha",
// which IsTiedAlpha names).
int FitParameterIndex(const std::string& name_or_key);
// Whether the name frees α₁ and α₂ tied together ("alpha", "alpha_rad").
bool IsTiedAlpha(const std::string& name_or_key);
// The value of a fit parameter in p (ε derived or overridden). Throws std::invalid_argument when
// the name is unknown.
double FitParameterValue(const PendulumParameters& p, const std::string& name_or_key);

struct TrajectoryFitOptions {
  std::vector<std::string> free;  // short names or spec keys; the rest keep their start values
  double segment_s = 0.25;        // shooting segment length, s, > 0 (0.5 s lost model 1 on a
                                  // chaotic 1 A run; well below 1/λ of the fastest separation)
  int substeps = 4;               // RK4 steps per sample interval, [1, 16]
  double from_s = 0.0;            // fitted window of every log, s
  double to_s = std::numeric_limits<double>::infinity();
  double theta_noise_rad = 0.0;     // σ_θ; 0: q/√12 of the log's encoder
  double continuity_weight = 10.0;  // σ_c = σ_θ / this, > 0
  double huber_scale = 3.0;         // Huber threshold in robust spreads of the residuals, > 0
  double bound_factor = 10.0;       // free parameters stay within start ×/÷ this (α: (0, π/2))
  int robust_rounds = 2;            // reweighted re-solves after the first solve, [0, 10]
  int max_iterations = 100;         // per solve, >= 1
  int velocity_half_window = 12;    // Savitzky–Golay window for the segments' start velocities
  int current_harmonics = 1;        // sine runs: odd harmonics of the current series, [1, 15]
  int current_half_window = 12;     // logged currents smoothed (Savitzky–Golay, order 2) over
                                    // 2·this + 1 samples before they drive the model; 0: raw
  int threads = 0;                  // Ceres threads; 0: hardware
  // The Jacobian: "sensitivities" (forward sensitivities of the RK4 segments with the analytic
  // partials of θ̈) or "autodiff" (Ceres' jets over every block: the reference, 2.3–3.3
  // times slower; bench/bench_fits.cpp times one against the other). Not a spec key.
  std::string jacobian = "sensitivities";
  // How the 95 % intervals are computed: "profile" (profile likelihood: each free parameter
  // fixed on a search and the others re-solved, the bounds where the cost rises by the χ²₁
  // quantile; the linearised ones beside them) or "linearised" (the covariance alone).
  std::string intervals = "profile";
  bool IsValid(std::string* why) const;
};

// The value in slot k of FitParameters() (ε derived or overridden; α₁ and α₂ both read α), and
// setting it (ε sets the override; α₁ or α₂ sets the one α of the models).
double GetFitParameter(const PendulumParameters& p, int slot);
void SetFitParameter(PendulumParameters* p, int slot, double value);
// Whether model 1 (charges) or model 2 (fitted) has the parameter of slot k.
bool FitParameterUsedBy(ModelKind model, int slot);

}  // namespace magpend
