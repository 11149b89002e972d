// torque.hpp: the torque one coil exerts on the magnet, per ampere, for each model.
//
// Each law is a function of x = θ − θ_coil (θ_coil = +α for coil 1, −α for coil 2) and gives the
// torque per ampere g(x), its slope g'(x) and a potential per ampere V(x) with −V'(x) = g(x), so
// the constant-current potential of Eq. (16) follows for every model. A positive current repels the
// magnet from its coil's axis (g(x) has the sign of x). Torque() is the template of
// core/model/equation_of_motion.hpp (the one definition the simulation and the fits share);
// slopes and potentials are written here in double.
//
//   model 1, magnetic charges (Eq. (5)):  g = σ sin x / (1+ε−cos x)^{3/2},  V = 2σ/√(1+ε−cos x)
//   model 2, fitted (Eq. (9)):            g = (2a x/b) exp(−x²/b),          V = a exp(−x²/b)
//   approximate (Eq. (17)):               g = η x/(x²+μ²),                  V = −(η/2) ln(x²+μ²)
//
//   ChargesLaw law(sigma, eps);  double t = law.Torque(0.05);
#pragma once

#include "core/model/parameters.hpp"

namespace magpend {

class CoilTorqueLaw {
 public:
  virtual ~CoilTorqueLaw() = default;
  // Torque per ampere at offset x from the coil axis, N m/A.
  [[nodiscard]] virtual double Torque(double x_rad) const = 0;
  // d Torque / dx, N m/(A rad).
  [[nodiscard]] virtual double TorqueSlope(double x_rad) const = 0;
  // Potential per ampere V with −dV/dx = Torque, J/A.
  [[nodiscard]] virtual double Potential(double x_rad) const = 0;
};

class ChargesLaw final : public CoilTorqueLaw {
 public:
  ChargesLaw(double sigma_nm_per_a, double epsilon) : sigma_(sigma_nm_per_a), eps_(epsilon) {}
  [[nodiscard]] double Torque(double x) const override;
  [[nodiscard]] double TorqueSlope(double x) const override;
  [[nodiscard]] double Potential(double x) const override;

 private:
  double sigma_, eps_;
};

class FittedLaw final : public CoilTorqueLaw {
 public:
  FittedLaw(double a_nm_rad_per_a, double b_rad2) : a_(a_nm_rad_per_a), b_(b_rad2) {}
  [[nodiscard]] double Torque(double x) const override;
  [[nodiscard]] double TorqueSlope(double x) const override;
  [[nodiscard]] double Potential(double x) const override;

 private:
  double a_, b_;
};

class RationalLaw final : public CoilTorqueLaw {
 public:
  RationalLaw(double eta, double mu_rad) : eta_(eta), mu_(mu_rad) {}
  [[nodiscard]] double Torque(double x) const override;
  [[nodiscard]] double TorqueSlope(double x) const override;
  [[nodiscard]] double Potential(double x) const override;

 private:
  double eta_, mu_;
};

// μ and η of Eq. (18). μ is exactly the offset where model 1's torque peaks
// (cos μ = √(ε²+2ε+4) − 1 − ε solves g1'(μ) = 0); η depends on the reading (see EtaReading).
struct RationalCoefficients {
  double mu_rad;  // peak offset μ, rad
  double eta;     // numerator η, N m rad/A
};
RationalCoefficients ApproximateModelCoefficients(double sigma_nm_per_a, double epsilon,
                                                  EtaReading reading);

}  // namespace magpend
