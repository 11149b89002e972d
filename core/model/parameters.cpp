#include "core/model/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace magpend {

double PendulumParameters::Epsilon() const {
  if (epsilon_override) return *epsilon_override;
  return r_m * r_m / (2.0 * ell_m * (ell_m + r_m));
}

PendulumParameters PaperParameters() {
  PendulumParameters p;
  p.alpha_rad = std::numbers::pi / 6.0;
  return p;
}

const std::vector<ParameterField>& ParameterFields() {
  using P = PendulumParameters;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  static const std::vector<ParameterField> fields = {
      {"a_nm_rad_per_a", "a", "N m rad/A", "model 2 torque amplitude", &P::a_nm_rad_per_a, 0, kInf,
       false},
      {"b_rad2", "b", "rad^2", "model 2 torque width", &P::b_rad2, 0, kInf, true},
      {"r_m", "r", "m", "magnet-to-coil gap", &P::r_m, 0, kInf, true},
      {"ell_m", "ℓ", "m", "pendulum length (pivot to magnet)", &P::ell_m, 0, kInf, true},
      {"j_kg_m2", "J", "kg m^2", "moment of inertia", &P::j_kg_m2, 0, kInf, true},
      {"gamma_nm", "γ", "N m", "gravity torque m g ℓ1", &P::gamma_nm, 0, kInf, false},
      {"beta_nm_s_per_rad", "β", "N m s/rad", "viscous damping", &P::beta_nm_s_per_rad, 0, kInf,
       false},
      {"c_nm_per_rad", "C", "N m/rad", "joint stiffness", &P::c_nm_per_rad, 0, kInf, false},
      {"mc_nm", "Mc", "N m", "Coulomb friction torque", &P::mc_nm, 0, kInf, false},
      {"ms_nm", "Ms", "N m", "static friction torque", &P::ms_nm, 0, kInf, false},
      {"vs_rad_per_s", "vs", "rad/s", "Stribeck velocity", &P::vs_rad_per_s, 0, kInf, true},
      {"chi_s_per_rad", "χ", "s/rad", "Stribeck regularisation", &P::chi_s_per_rad, 0, kInf, false},
      {"alpha_rad", "α", "rad", "coil angle from the downward vertical", &P::alpha_rad, 0,
       std::numbers::pi / 2, false},
      {"sigma_nm_per_a", "σ", "N m/A", "model 1 magnetic strength (fit when unset)",
       &P::sigma_nm_per_a, 0, kInf, true},
  };
  return fields;
}

bool PendulumParameters::IsValid(std::string* why) const {
  for (const auto& f : ParameterFields()) {
    const double v = this->*(f.member);
    if (f.member == &PendulumParameters::sigma_nm_per_a && !HasSigma()) continue;  // unset is fine
    const bool low = f.min_exclusive ? v <= f.min : v < f.min;
    if (!std::isfinite(v) || low || v > f.max) {
      if (why) {
        std::ostringstream ss;
        ss << f.key << " = " << v << " violates " << f.min << (f.min_exclusive ? " < " : " <= ")
           << f.key << " <= " << f.max;
        *why = ss.str();
      }
      return false;
    }
  }
  if (epsilon_override && !(*epsilon_override > 0 && std::isfinite(*epsilon_override))) {
    if (why) *why = "epsilon = " + std::to_string(*epsilon_override) + " violates 0 < epsilon";
    return false;
  }
  // Bounds that no single field shows. Model 1's coil torque σ sin x/(1+ε−cos x)^{3/2} is
  // singular at the coil as ε → 0: below 1e-9 (r tiny, or ℓ huge) it overflows within a
  // micro-radian of the coil and no integrator gets past.
  std::ostringstream ss;
  ss.precision(4);
  const double eps = epsilon_override ? *epsilon_override : Epsilon();
  if (!(eps >= 1e-9)) {
    ss << "epsilon = r^2/(2 ell (ell + r)) = " << eps << " (r_m = " << r_m << ", ell_m = " << ell_m
       << ") violates 1e-09 <= epsilon: model 1's coil torque is singular at the coil below it";
    if (why) *why = ss.str();
    return false;
  }
  // The pendulum's own torques over J are angular accelerations (and β/J a rate); above
  // 1e8 s^-2 (a swing of 1.6 kHz) the equation is too stiff for any of the integrators and for
  // a fit's Jacobian. (The coils' torques scale with the currents, which are bounded apart.)
  constexpr double kMaxRate = 1e8;
  for (const auto& [key, torque] :
       {std::pair{"gamma_nm", gamma_nm}, std::pair{"c_nm_per_rad", c_nm_per_rad},
        std::pair{"mc_nm", mc_nm}, std::pair{"ms_nm", ms_nm},
        std::pair{"beta_nm_s_per_rad", beta_nm_s_per_rad}})
    if (torque / j_kg_m2 > kMaxRate) {
      ss << key << " / j_kg_m2 = " << torque << " / " << j_kg_m2 << " = " << torque / j_kg_m2
         << " violates " << key << " / j_kg_m2 <= 1e+08: no pendulum is that fast, and the "
         << "equation is too stiff to integrate";
      if (why) *why = ss.str();
      return false;
    }
  // The coils' peak torque at the 10 A a spec's drive allows, over J: model 1's law peaks near
  // x = √ε at 0.544 σ/ε; model 2's at x = √(b/2), or within the turn either side of the coil
  // (|x| <= 2π, where a wide law is linear) at x = 2π.
  const double x2 = std::min(std::sqrt(b_rad2 / 2.0), 2.0 * std::numbers::pi);
  const std::pair<const char*, double> coils[] = {
      {"sigma_nm_per_a", HasSigma() ? 10.0 * 0.544 * sigma_nm_per_a / eps : 0.0},
      {"a_nm_rad_per_a", 10.0 * 2.0 * a_nm_rad_per_a * x2 / b_rad2 * std::exp(-x2 * x2 / b_rad2)}};
  for (const auto& [key, peak] : coils)
    if (peak / j_kg_m2 > kMaxRate) {
      ss << key << " gives a coil torque over J of " << peak / j_kg_m2
         << " s^-2 at 10 A, which violates <= 1e+08: no coil drives a pendulum that hard, and "
         << "the equation is too stiff to integrate";
      if (why) *why = ss.str();
      return false;
    }
  return true;
}

nlohmann::json ParametersToJson(const PendulumParameters& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : ParameterFields()) {
    const double v = p.*(f.member);
    j[f.key] = {{"symbol", f.symbol},
                {"unit", f.unit},
                {"description", f.description},
                {"value", std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr)}};
  }
  j["epsilon"] = {{"symbol", "ε"},
                  {"unit", "1"},
                  {"description", p.epsilon_override ? "overridden" : "r^2/(2 ell (ell + r))"},
                  {"value", p.Epsilon()}};
  j["eta_reading"] = p.eta_reading == EtaReading::kPrinted ? "printed" : "peak-matched";
  return j;
}

}  // namespace magpend
