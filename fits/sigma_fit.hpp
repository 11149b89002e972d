// sigma_fit.hpp: identify model 1's strength σ by fitting its coil torque to model 2's.
//
// The paper never gives σ (docs/model.md §3.1). This stage fixes ε from the geometry and finds σ
// minimising
//   Σ_k [σ g(x_k) − h(x_k)]²,   g(x) = sin x/(1+ε−cos x)^{3/2},   h(x) = (2a x/b) exp(−x²/b),
// over evenly spaced x_k ∈ [x_min, x_max] (default [−π/2, π/2]), i.e. one coil at unit current.
// It is solved as a Ceres problem (automatic differentiation, dense QR), and because the problem is
// linear in σ the closed-form optimum Σgh/Σg² is computed beside it as an independent check.
//
//   SigmaFitResult r = FitSigmaToModel2(PaperParameters(), SigmaFitOptions{});
//   if (r.ok) params.sigma_nm_per_a = r.sigma_nm_per_a;
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/model/parameters.hpp"

namespace magpend {

struct SigmaFitOptions {
  double x_min_rad = -1.5707963267948966;  // fitted offsets from the coil axis, rad
  double x_max_rad = 1.5707963267948966;   // > x_min_rad
  int samples = 2001;                      // evenly spaced offsets, >= 3
  bool IsValid(std::string* why) const;
};

struct SigmaFitResult {
  bool ok = false;
  std::string message;                       // Ceres' termination report, or why the fit failed
  double sigma_nm_per_a = 0.0;               // identified σ, N m/A
  double closed_form_sigma_nm_per_a = 0.0;   // Σgh/Σg², N m/A (independent check)
  double rms_residual_nm_per_a = 0.0;        // RMS of σ g − h over the samples, N m/A
  double relative_rms = 0.0;                 // rms / max |h|
  double peak_torque_model1_nm_per_a = 0.0;  // max |σ g| over the samples
  double peak_torque_model2_nm_per_a = 0.0;  // max |h| over the samples
  int iterations = 0;                        // Ceres iterations
  double epsilon = 0.0;                      // ε used
  SigmaFitOptions options;
  [[nodiscard]] nlohmann::json ToJson() const;
};

// The Ceres version this build links, e.g. "2.1.0".
const char* CeresVersion();

SigmaFitResult FitSigmaToModel2(const PendulumParameters& params, const SigmaFitOptions& options);

}  // namespace magpend
