// pendulum.hpp: the equation of motion of the two-coil pendulum as an OdeSystem.
//
//   J θ̈ = Γ(θ, t) − F(θ̇) − R(θ),   state y = (θ, θ̇)                      (Eq. (6) / Eq. (8))
//
// A model is a choice of three laws:
//   model "1"  (charges):     Γ = ChargesLaw, F = βθ̇ + Γs(θ̇) (Stribeck, Eq. (7)), R = Cθ + γ sin θ
//   model "2"  (fitted):      Γ = FittedLaw,  F and R as model 1
//   model "hb" (approximate): Γ = RationalLaw, F = (β + χMs) θ̇, R = Cθ + γ(θ − θ³/6)  (Eq. (17))
// with Γ = i1 g(θ − α) + i2 g(θ + α). The right-hand side and the torques are the templates of
// core/model/equation_of_motion.hpp evaluated in double (the fits evaluate the same templates with
// jets). The Jacobian is analytic (tested against finite differences).
//
//   auto drive = std::make_shared<ConstantDrive>(Currents{1.0, 1.0});
//   Pendulum p(ModelKind::kCharges, params, drive);   // params.sigma_nm_per_a must be set
//   double u = p.Potential(0.2, {1.0, 1.0});
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/model/drive.hpp"
#include "core/model/equation_of_motion.hpp"
#include "core/model/parameters.hpp"
#include "core/model/torque.hpp"
#include "core/solve/ode.hpp"

namespace magpend {

// "1", "2", "hb".
const char* ModelName(ModelKind kind);
// Accepts "1", "2", "hb"; returns false otherwise.
bool ParseModel(const std::string& name, ModelKind* out);
// True for the models whose torque needs σ (model 1 and the approximate model).
bool ModelNeedsSigma(ModelKind kind);
// The coefficients of `kind`'s equation of motion from p: ε derived or overridden, η and μ of the
// approximate model from σ, ε and p.eta_reading (ApproximateModelCoefficients).
ModelCoefficients<double> ModelCoefficientsFor(ModelKind kind, const PendulumParameters& p);

class Pendulum final : public OdeSystem {
 public:
  // Throws std::invalid_argument when the parameters are invalid or σ is needed and unset.
  Pendulum(ModelKind kind, const PendulumParameters& params, std::shared_ptr<const Drive> drive);

  [[nodiscard]] std::size_t Dimension() const override { return 2; }
  void Rhs(double t, const double* y, double* dydt) const override;
  [[nodiscard]] bool HasJacobian() const override { return true; }
  void Jacobian(double t, const double* y, double* jac) const override;

  // Coil torque Γ(θ) for given currents, N m, and its slope dΓ/dθ, N m/rad.
  [[nodiscard]] double MagneticTorque(double theta_rad, Currents c) const;
  [[nodiscard]] double MagneticTorqueSlope(double theta_rad, Currents c) const;
  // Restoring torque R(θ) (stiffness + gravity), N m, and dR/dθ.
  [[nodiscard]] double RestoringTorque(double theta_rad) const;
  [[nodiscard]] double RestoringSlope(double theta_rad) const;
  // Friction torque F(θ̇) (viscous + Stribeck or linearised), N m, and dF/dθ̇.
  [[nodiscard]] double FrictionTorque(double velocity_rad_per_s) const;
  [[nodiscard]] double FrictionSlope(double velocity_rad_per_s) const;

  // Γ(θ) − R(θ): zero at an equilibrium of constant currents (Eq. (10)), N m; and its slope.
  [[nodiscard]] double StaticTorque(double theta_rad, Currents c) const;
  [[nodiscard]] double StaticTorqueSlope(double theta_rad, Currents c) const;
  // Potential U(θ) with −dU/dθ = StaticTorque (Eq. (16) for model 1), J.
  [[nodiscard]] double Potential(double theta_rad, Currents c) const;
  // J θ̇²/2 + U(θ), J. Conserved when friction is zero and currents are constant.
  [[nodiscard]] double Energy(double theta_rad, double velocity_rad_per_s, Currents c) const;
  // ∂(θ̇, θ̈)/∂(θ, θ̇) at a state for given currents; at θ̇ = 0 this is Eq. (14).
  [[nodiscard]] Eigen::Matrix2d Linearization(double theta_rad, double velocity_rad_per_s,
                                              Currents c) const;

  [[nodiscard]] ModelKind kind() const { return kind_; }
  [[nodiscard]] const PendulumParameters& parameters() const { return params_; }
  [[nodiscard]] const ModelCoefficients<double>& coefficients() const { return coefficients_; }
  [[nodiscard]] const Drive& drive() const { return *drive_; }
  [[nodiscard]] const CoilTorqueLaw& law() const { return *law_; }

 private:
  ModelKind kind_;
  PendulumParameters params_;
  ModelCoefficients<double> coefficients_;
  std::shared_ptr<const Drive> drive_;
  std::unique_ptr<CoilTorqueLaw> law_;
  double linear_friction_;  // β + χ Ms for the approximate model, N m s/rad
};

}  // namespace magpend
