#include "fits/sigma_fit.hpp"

#include <cmath>
#include <vector>

#include <ceres/ceres.h>

#include "core/model/torque.hpp"

namespace magpend {

bool SigmaFitOptions::IsValid(std::string* why) const {
  if (!(x_max_rad > x_min_rad)) {
    if (why) *why = "x_max_rad must exceed x_min_rad";
    return false;
  }
  if (samples < 3) {
    if (why) *why = "samples = " + std::to_string(samples) + " violates samples >= 3";
    return false;
  }
  return true;
}

namespace {

// r = σ g − h for one sample; g and h precomputed (they do not depend on σ).
struct TorqueResidual {
  double g, h;
  template <class T>
  bool operator()(const T* sigma, T* r) const {
    r[0] = sigma[0] * g - h;
    return true;
  }
};

}  // namespace

const char* CeresVersion() { return CERES_VERSION_STRING; }

SigmaFitResult FitSigmaToModel2(const PendulumParameters& p, const SigmaFitOptions& opt) {
  SigmaFitResult r;
  r.options = opt;
  r.epsilon = p.Epsilon();
  std::string why;
  if (!opt.IsValid(&why)) {
    r.message = "invalid sigma fit options: " + why;
    return r;
  }
  const ChargesLaw unit(1.0, r.epsilon);
  const FittedLaw target(p.a_nm_rad_per_a, p.b_rad2);
  std::vector<double> g(opt.samples), h(opt.samples);
  double sgh = 0, sgg = 0;
  for (int k = 0; k < opt.samples; ++k) {
    const double x = opt.x_min_rad + (opt.x_max_rad - opt.x_min_rad) * k / (opt.samples - 1);
    g[k] = unit.Torque(x);
    h[k] = target.Torque(x);
    sgh += g[k] * h[k];
    sgg += g[k] * g[k];
  }
  r.closed_form_sigma_nm_per_a = sgh / sgg;

  // Start from the peak ratio, a scale-aware guess an order of magnitude from the optimum at most.
  double sigma = 0.0;
  {
    double gmax = 0, hmax = 0;
    for (int k = 0; k < opt.samples; ++k)
      gmax = std::max(gmax, std::abs(g[k])), hmax = std::max(hmax, std::abs(h[k]));
    sigma = hmax / gmax;
  }
  ceres::Problem problem;
  for (int k = 0; k < opt.samples; ++k)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<TorqueResidual, 1, 1>(new TorqueResidual{g[k], h[k]}),
        nullptr, &sigma);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.function_tolerance = 1e-15;
  so.parameter_tolerance = 1e-15;
  so.gradient_tolerance = 1e-20;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  r.iterations = static_cast<int>(summary.iterations.size());
  r.message = summary.BriefReport();
  if (!summary.IsSolutionUsable() || !(sigma > 0)) {
    r.message = "Ceres did not converge: " + summary.BriefReport();
    return r;
  }
  r.sigma_nm_per_a = sigma;
  double ss = 0, pk1 = 0, pk2 = 0;
  for (int k = 0; k < opt.samples; ++k) {
    const double res = sigma * g[k] - h[k];
    ss += res * res;
    pk1 = std::max(pk1, std::abs(sigma * g[k]));
    pk2 = std::max(pk2, std::abs(h[k]));
  }
  r.rms_residual_nm_per_a = std::sqrt(ss / opt.samples);
  r.peak_torque_model1_nm_per_a = pk1;
  r.peak_torque_model2_nm_per_a = pk2;
  r.relative_rms = r.rms_residual_nm_per_a / pk2;
  r.ok = true;
  return r;
}

nlohmann::json SigmaFitResult::ToJson() const {
  return {{"stage", "sigma_fit"},
          {"method",
           "Ceres least squares of model 1's unit-current coil torque against model 2's, "
           "epsilon fixed by geometry"},
          {"status", ok ? "ok" : "failed"},
          {"message", message},
          {"sigma_nm_per_a", sigma_nm_per_a},
          {"closed_form_sigma_nm_per_a", closed_form_sigma_nm_per_a},
          {"rms_residual_nm_per_a", rms_residual_nm_per_a},
          {"relative_rms", relative_rms},
          {"peak_torque_model1_nm_per_a", peak_torque_model1_nm_per_a},
          {"peak_torque_model2_nm_per_a", peak_torque_model2_nm_per_a},
          {"iterations", iterations},
          {"epsilon", epsilon},
          {"x_min_rad", options.x_min_rad},
          {"x_max_rad", options.x_max_rad},
          {"samples", options.samples}};
}

}  // namespace magpend
