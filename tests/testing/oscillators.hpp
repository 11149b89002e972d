// oscillators.hpp: the textbook periodically forced systems the analysis tests check against:
// the forced damped oscillator x'' + c x' + k x + b x³ = F cos ωt (b = 0: linear; b > 0: the
// hardening Duffing oscillator) and the Mathieu equation x'' + (δ + ε cos νt) x = 0, both with
// their analytic Jacobians.
//
//   auto duffing = std::make_shared<test::Forced>(0.1, 1.0, 1.0, 0.5, omega);
#pragma once

#include <cmath>
#include <cstddef>

#include "core/solve/ode.hpp"

namespace magpend::test {

// x'' + c x' + k x + b x³ = F cos(ω t).
class Forced final : public OdeSystem {
 public:
  Forced(double c, double k, double b, double force, double omega)
      : c_(c), k_(k), b_(b), f_(force), w_(omega) {}
  std::size_t Dimension() const override { return 2; }
  void Rhs(double t, const double* y, double* d) const override {
    d[0] = y[1];
    d[1] = f_ * std::cos(w_ * t) - c_ * y[1] - k_ * y[0] - b_ * y[0] * y[0] * y[0];
  }
  bool HasJacobian() const override { return true; }
  void Jacobian(double, const double* y, double* j) const override {
    j[0] = 0, j[1] = 1, j[2] = -k_ - 3 * b_ * y[0] * y[0], j[3] = -c_;
  }

 private:
  double c_, k_, b_, f_, w_;
};

// Mathieu: x'' + (δ + ε cos(ν t)) x = 0.
class Mathieu final : public OdeSystem {
 public:
  Mathieu(double delta, double eps, double nu) : d_(delta), e_(eps), nu_(nu) {}
  std::size_t Dimension() const override { return 2; }
  void Rhs(double t, const double* y, double* d) const override {
    d[0] = y[1];
    d[1] = -(d_ + e_ * std::cos(nu_ * t)) * y[0];
  }
  bool HasJacobian() const override { return true; }
  void Jacobian(double t, const double*, double* j) const override {
    j[0] = 0, j[1] = 1, j[2] = -(d_ + e_ * std::cos(nu_ * t)), j[3] = 0;
  }

 private:
  double d_, e_, nu_;
};

}  // namespace magpend::test
