#include "core/model/parameters.hpp"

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
