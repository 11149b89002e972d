// parameters.hpp: the physical parameters of the two-coil pendulum, with units in every name.
//
// The preset "paper" is Table 1 of Nana et al. (arXiv:2602.17836) plus α = π/6. σ is not given by
// the paper (docs/model.md §3.1): it stays NaN until a spec sets it or the σ-fit stage (fits/)
// identifies it. ε follows from the geometry, ε = r²/(2ℓ(ℓ+r)), unless overridden. The descriptor
// table ParameterFields() is the one place that knows each field's spec key, unit, meaning and
// bounds; the spec reader, validation and JSON output all iterate it.
//
//   PendulumParameters p = PaperParameters();
//   p.alpha_rad = std::numbers::pi / 10;
//   double eps = p.Epsilon();   // 3.205e-3
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace magpend {

// How η of the approximate (harmonic-balance) model is read from Eq. (18).
enum class EtaReading {
  kPrinted,  // η = 9 μ σ √(1−c²) / (2ε+2−s)^{3/2}, exactly as printed
  kPeakMatched,  // η = 2 μ σ √(1−c²) / (2ε+2−s)^{3/2}: the rational torque's peak equals model 1's
};

struct PendulumParameters {
  double a_nm_rad_per_a = 4.253e-2;  // model 2 torque amplitude a, N m rad per A
  double b_rad2 = 1.818e-2;          // model 2 torque width b, rad²
  double r_m = 0.100;                // gap between magnet and coil r, m
  double ell_m = 1.200;  // pendulum length ℓ, m (docs/model.md §3.2: 0.12 m is likely meant)
  double j_kg_m2 = 6.787e-4;               // moment of inertia J, kg m²
  double gamma_nm = 5.800e-2;              // gravity torque γ = m g ℓ1, N m
  double beta_nm_s_per_rad = 2.019e-4;     // viscous damping β, N m s/rad
  double c_nm_per_rad = 1.742e-2;          // joint stiffness C, N m/rad
  double mc_nm = 2.223e-4;                 // Coulomb friction Mc, N m
  double ms_nm = 4.436e-4;                 // static friction Ms, N m
  double vs_rad_per_s = 5.374e-1;          // Stribeck velocity vs, rad/s
  double chi_s_per_rad = 5.759;            // Stribeck regularisation χ, s/rad
  double alpha_rad = 0.52359877559829887;  // coil angle α, rad (π/6)
  double sigma_nm_per_a = std::numeric_limits<double>::quiet_NaN();  // model 1 strength σ, N m/A
  std::optional<double> epsilon_override;  // ε when not derived from r and ℓ, dimensionless
  EtaReading eta_reading = EtaReading::kPrinted;  // η of the approximate model

  // ε = r²/(2ℓ(ℓ+r)) unless overridden.
  [[nodiscard]] double Epsilon() const;
  [[nodiscard]] bool HasSigma() const { return sigma_nm_per_a == sigma_nm_per_a; }
  // Checks every bound of ParameterFields(); the message names the key and the bound.
  bool IsValid(std::string* why) const;
};

// Table 1 of the paper with α = π/6; σ unset.
PendulumParameters PaperParameters();

// One numeric field: its spec key, unit, meaning and admissible range [min, max].
struct ParameterField {
  const char* key;          // spec key, e.g. "j_kg_m2"
  const char* symbol;       // the paper's symbol, e.g. "J"
  const char* unit;         // e.g. "kg m^2"
  const char* description;  // one line
  double PendulumParameters::*member;
  double min;          // inclusive lower bound
  double max;          // inclusive upper bound
  bool min_exclusive;  // true when min itself is not allowed
};
const std::vector<ParameterField>& ParameterFields();

// {"alpha_rad": {"value": …, "unit": "rad", "symbol": "α"}, …} including derived ε.
nlohmann::json ParametersToJson(const PendulumParameters& p);

}  // namespace magpend
