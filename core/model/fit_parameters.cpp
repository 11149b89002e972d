#include "core/model/fit_parameters.hpp"

#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace magpend {

using namespace fit_slot;  // NOLINT: the slots name the table's rows

namespace {

std::string Fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

double GetFitParameter(const PendulumParameters& p, int slot) {
  switch (slot) {
    case kJ:
      return p.j_kg_m2;
    case kBeta:
      return p.beta_nm_s_per_rad;
    case kC:
      return p.c_nm_per_rad;
    case kGamma:
      return p.gamma_nm;
    case kMc:
      return p.mc_nm;
    case kMs:
      return p.ms_nm;
    case kVs:
      return p.vs_rad_per_s;
    case kChi:
      return p.chi_s_per_rad;
    case kAlpha1:
    case kAlpha2:
      return p.alpha_rad;
    case kSigma:
      return p.sigma_nm_per_a;
    case kEpsilon:
      return p.Epsilon();
    case kA:
      return p.a_nm_rad_per_a;
    default:
      return p.b_rad2;
  }
}

void SetFitParameter(PendulumParameters* p, int slot, double v) {
  switch (slot) {
    case kJ:
      p->j_kg_m2 = v;
      break;
    case kBeta:
      p->beta_nm_s_per_rad = v;
      break;
    case kC:
      p->c_nm_per_rad = v;
      break;
    case kGamma:
      p->gamma_nm = v;
      break;
    case kMc:
      p->mc_nm = v;
      break;
    case kMs:
      p->ms_nm = v;
      break;
    case kVs:
      p->vs_rad_per_s = v;
      break;
    case kChi:
      p->chi_s_per_rad = v;
      break;
    case kAlpha1:
    case kAlpha2:
      p->alpha_rad = v;
      break;
    case kSigma:
      p->sigma_nm_per_a = v;
      break;
    case kEpsilon:
      p->epsilon_override = v;
      break;
    case kA:
      p->a_nm_rad_per_a = v;
      break;
    default:
      p->b_rad2 = v;
      break;
  }
}

bool FitParameterUsedBy(ModelKind m, int slot) {
  const FitParameterInfo& f = FitParameters()[static_cast<std::size_t>(slot)];
  return m == ModelKind::kCharges ? f.model_1 : f.model_2;
}

const std::vector<FitParameterInfo>& FitParameters() {
  static const std::vector<FitParameterInfo> kTable = {
      {"J", "j_kg_m2", "J", "kg m^2", true, true},
      {"beta", "beta_nm_s_per_rad", "β", "N m s/rad", true, true},
      {"C", "c_nm_per_rad", "C", "N m/rad", true, true},
      {"gamma", "gamma_nm", "γ", "N m", true, true},
      {"Mc", "mc_nm", "Mc", "N m", true, true},
      {"Ms", "ms_nm", "Ms", "N m", true, true},
      {"vs", "vs_rad_per_s", "vs", "rad/s", true, true},
      {"chi", "chi_s_per_rad", "χ", "s/rad", true, true},
      {"alpha_1", "alpha_1_rad", "α₁", "rad", true, true},
      {"alpha_2", "alpha_2_rad", "α₂", "rad", true, true},
      {"sigma", "sigma_nm_per_a", "σ", "N m/A", true, false},
      {"epsilon", "epsilon", "ε", "1", true, false},
      {"a", "a_nm_rad_per_a", "a", "N m rad/A", false, true},
      {"b", "b_rad2", "b", "rad^2", false, true},
  };
  return kTable;
}

int FitParameterIndex(const std::string& s) {
  const auto& t = FitParameters();
  for (std::size_t k = 0; k < t.size(); ++k) {
    std::string lower_name = t[k].name, lower_s = s;
    for (auto& c : lower_name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (auto& c : lower_s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower_s == lower_name || s == t[k].key) return static_cast<int>(k);
  }
  return -1;
}

bool IsTiedAlpha(const std::string& s) { return s == "alpha" || s == "alpha_rad"; }

double FitParameterValue(const PendulumParameters& p, const std::string& name_or_key) {
  const int k = FitParameterIndex(name_or_key);
  if (k < 0) throw std::invalid_argument("unknown fit parameter '" + name_or_key + "'");
  return GetFitParameter(p, k);
}

bool TrajectoryFitOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(segment_s > 0)) return fail("segment_s = " + Fmt(segment_s) + " violates segment_s > 0");
  if (substeps < 1 || substeps > 16)
    return fail("substeps = " + std::to_string(substeps) + " violates 1 <= substeps <= 16");
  if (!(to_s > from_s) || from_s < 0) return fail("the window needs 0 <= from_s < to_s");
  if (!(theta_noise_rad >= 0)) return fail("theta_noise_rad violates theta_noise_rad >= 0");
  if (!(continuity_weight > 0)) return fail("continuity_weight violates continuity_weight > 0");
  if (!(huber_scale > 0)) return fail("huber_scale violates huber_scale > 0");
  if (robust_rounds < 0 || robust_rounds > 10)
    return fail("robust_rounds = " + std::to_string(robust_rounds) +
                " violates 0 <= robust_rounds <= 10");
  if (!(bound_factor > 1)) return fail("bound_factor violates bound_factor > 1");
  if (max_iterations < 1) return fail("max_iterations violates max_iterations >= 1");
  if (velocity_half_window < 2) return fail("velocity_half_window violates >= 2");
  if (current_harmonics < 1 || current_harmonics > 15)
    return fail("current_harmonics = " + std::to_string(current_harmonics) +
                " violates 1 <= current_harmonics <= 15");
  if (current_half_window < 0 || current_half_window == 1)
    return fail("current_half_window violates current_half_window = 0 or >= 2");
  if (free.empty()) return fail("no parameter is free");
  if (intervals != "profile" && intervals != "linearised")
    return fail("intervals '" + intervals + "' is not one of: profile, linearised");
  if (jacobian != "sensitivities" && jacobian != "autodiff")
    return fail("jacobian '" + jacobian + "' is not one of: sensitivities, autodiff");
  bool tied = false, separate = false;
  for (const auto& f : free) {
    if (IsTiedAlpha(f)) {
      tied = true;
      continue;
    }
    const int k = FitParameterIndex(f);
    if (k < 0) {
      std::string names = "alpha";
      for (const auto& p : FitParameters()) names += std::string(", ") + p.name;
      return fail("unknown parameter '" + f + "' (one of: " + names + ")");
    }
    separate = separate || k == fit_slot::kAlpha1 || k == fit_slot::kAlpha2;
  }
  if (tied && separate)
    return fail("free either alpha (both coil angles as one) or alpha_1 / alpha_2, not both");
  return true;
}

}  // namespace magpend
