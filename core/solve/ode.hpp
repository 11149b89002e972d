// ode.hpp: the smallest interface an integrator needs from a dynamical system.
//
// A first-order system dy/dt = f(t, y) of fixed dimension, with an optional analytic Jacobian
// J = df/dy. Models implement it; integrators and analyses take any OdeSystem, so a textbook
// system (a linear oscillator, Lorenz) runs through exactly the same code path as the pendulum.
//
//   struct Oscillator : magpend::OdeSystem { ... };
//   Oscillator osc;  std::array<double, 2> y{1, 0}, dy;
//   osc.Rhs(0.0, y.data(), dy.data());
#pragma once

#include <cstddef>

namespace magpend {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  // Number of state components; constant for the lifetime of the object.
  [[nodiscard]] virtual std::size_t Dimension() const = 0;
  // dy/dt at (t, y); y and dydt hold Dimension() values and do not alias.
  virtual void Rhs(double t, const double* y, double* dydt) const = 0;
  // True when Jacobian() is implemented analytically.
  [[nodiscard]] virtual bool HasJacobian() const { return false; }
  // Row-major Dimension() x Dimension() matrix df/dy at (t, y). Only called when HasJacobian().
  virtual void Jacobian(double /*t*/, const double* /*y*/, double* /*jac_row_major*/) const {}
};

}  // namespace magpend
