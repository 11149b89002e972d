// equation_of_motion.hpp: the equation of motion of the two-coil pendulum, written once for any
// scalar type (docs/model.md §1, parameters §2).
//
//   J θ̈ = Γ(θ, t) − R(θ) − F(θ̇),   Γ = i1 g(θ − α₁) + i2 g(θ + α₂)   (α₁ = α₂ = α in the models;
//                                                                 fits may tell them apart)
//   model "1"  (charges):     g = σ sin x / (1+ε−cos x)^{3/2},  R = Cθ + γ sin θ,
//                             F = βθ̇ + [Mc + (Ms − Mc) exp(−θ̇²/vs²)] tanh(χθ̇)
//   model "2"  (fitted):      g = (2a x/b) exp(−x²/b),          R and F as model 1
//   model "hb" (approximate): g = η x/(x²+μ²),  R = Cθ + γ(θ − θ³/6),  F = (β + χMs) θ̇
//
// Method. Every term is a function template over the scalar type T: double for the simulation
// (Pendulum, the ensemble's scalar baseline) and ceres::Jet for the fits, whose derivatives flow
// through these same expressions. Math functions are called unqualified after `using std::sin`
// (and cos, exp, sqrt, tanh), so argument-dependent lookup finds the Jet overloads; this header
// includes no Ceres. The operation order of each expression is part of its definition: with
// doubles the results are bit for bit those of the simulation. Coil currents are inputs, always
// double. The SIMD kernel (core/ensemble/kernel.cpp) keeps a vector form of its own (own
// sin/cos/exp, FMA); tests/ensemble/equation_of_motion_test.cpp holds it to these templates.
//
//   ModelCoefficients<double> m = ModelCoefficientsFor(ModelKind::kCharges, params);
//   double a = eom::Acceleration(ModelKind::kCharges, m, theta, velocity, i1, i2);
//   // jets: ModelCoefficients<ceres::Jet<double, N>> with Jet θ, θ̇ give a and its derivatives
#pragma once

#include <cmath>

namespace magpend {

enum class ModelKind { kCharges, kFitted, kApproximate };

// The parameter values the equation of motion reads, in the scalar type T. Only the torque law of
// the model in use is read (σ, ε for model 1; a, b for model 2; η, μ for model hb).
template <class T>
struct ModelCoefficients {
  T j{};                 // moment of inertia J, kg m²
  T beta{};              // viscous damping β, N m s/rad
  T c{};                 // joint stiffness C, N m/rad
  T gamma{};             // gravity torque γ, N m
  T mc{};                // Coulomb friction Mc, N m
  T ms{};                // static friction Ms, N m
  T vs{};                // Stribeck velocity vs, rad/s
  T chi{};               // Stribeck regularisation χ, s/rad
  T alpha_1{};           // coil 1's angle α₁ (at +α₁), rad
  T alpha_2{};           // coil 2's angle α₂ (at −α₂), rad
  T sigma{}, epsilon{};  // model 1: strength σ, N m/A, and ε
  T a{}, b{};            // model 2: amplitude a, N m rad/A, and width b, rad²
  T eta{}, mu{};         // model hb: numerator η, N m rad/A, and peak offset μ, rad
};

namespace eom {

// Torque per ampere of one coil at offset x = θ − θ_coil, N m/A, for each law.
template <class T>
T ChargesTorque(const T& sigma, const T& epsilon, const T& x) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T q = 1.0 + epsilon - cos(x);
  return sigma * sin(x) / (q * sqrt(q));
}

template <class T>
T FittedTorque(const T& a, const T& b, const T& x) {
  using std::exp;
  return 2.0 * a * x / b * exp(-x * x / b);
}

template <class T>
T RationalTorque(const T& eta, const T& mu, const T& x) {
  return eta * x / (x * x + mu * mu);
}

// The law of `kind` at offset x.
template <class T>
T CoilTorque(ModelKind kind, const ModelCoefficients<T>& m, const T& x) {
  switch (kind) {
    case ModelKind::kCharges:
      return ChargesTorque(m.sigma, m.epsilon, x);
    case ModelKind::kFitted:
      return FittedTorque(m.a, m.b, x);
    case ModelKind::kApproximate:
      break;
  }
  return RationalTorque(m.eta, m.mu, x);
}

// Γ(θ) = i1 g(θ − α₁) + i2 g(θ + α₂), N m.
template <class T>
T MagneticTorque(ModelKind kind, const ModelCoefficients<T>& m, const T& theta, double i1,
                 double i2) {
  return i1 * CoilTorque(kind, m, T(theta - m.alpha_1)) +
         i2 * CoilTorque(kind, m, T(theta + m.alpha_2));
}

// R(θ) = Cθ + γ sin θ, or Cθ + γ(θ − θ³/6) for the approximate model, N m.
template <class T>
T RestoringTorque(ModelKind kind, const ModelCoefficients<T>& m, const T& theta) {
  using std::sin;
  if (kind == ModelKind::kApproximate)
    return m.c * theta + m.gamma * (theta - theta * theta * theta / 6.0);
  return m.c * theta + m.gamma * sin(theta);
}

// β + χ Ms: the approximate model's linear friction coefficient, N m s/rad (the slope at rest of
// the Stribeck law).
template <class T>
T LinearFrictionCoefficient(const ModelCoefficients<T>& m) {
  return m.beta + m.chi * m.ms;
}

// F(θ̇): viscous plus Stribeck friction, or (β + χMs) θ̇ for the approximate model, N m.
template <class T>
T FrictionTorque(ModelKind kind, const ModelCoefficients<T>& m, const T& v) {
  using std::exp;
  using std::tanh;
  if (kind == ModelKind::kApproximate) return LinearFrictionCoefficient(m) * v;
  const T e = exp(-v * v / (m.vs * m.vs));
  return m.beta * v + (m.mc + (m.ms - m.mc) * e) * tanh(m.chi * v);
}

// θ̈ = (Γ − R − F) / J at (θ, θ̇) with coil currents (i1, i2), rad/s².
template <class T>
T Acceleration(ModelKind kind, const ModelCoefficients<T>& m, const T& theta, const T& velocity,
               double i1, double i2) {
  return (MagneticTorque(kind, m, theta, i1, i2) - RestoringTorque(kind, m, theta) -
          FrictionTorque(kind, m, velocity)) /
         m.j;
}

// θ̈ and its partial derivatives at (θ, θ̇): with respect to θ, θ̇ and every coefficient
// (`coefficient` holds ∂θ̈/∂ of each field of ModelCoefficients, 0 for those the model does not
// read). For the fits' Jacobians (fits/shooting.cpp), where they replace jets that would carry a
// derivative direction per free value through every operation of Acceleration; `value` is
// Acceleration's result, bit for bit, from the same transcendental calls as the partials. Tested
// against central differences (tests/model/equation_of_motion_partials_test.cpp).
struct AccelerationPartials {
  double value = 0.0;
  double theta = 0.0, velocity = 0.0;
  ModelCoefficients<double> coefficient;
};

inline AccelerationPartials AccelerationDerivatives(ModelKind kind,
                                                    const ModelCoefficients<double>& m,
                                                    double theta, double velocity, double i1,
                                                    double i2) {
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  using std::tanh;
  AccelerationPartials d;
  // One coil's law at offset x: g, ∂g/∂x and ∂g/∂ of the law's two coefficients (σ, ε; a, b;
  // η, μ).
  struct Law {
    double g, dx, d1, d2;
  };
  const auto law = [&](double x) -> Law {
    switch (kind) {
      case ModelKind::kCharges: {
        const double s = sin(x), q = 1.0 + m.epsilon - cos(x), q32 = q * sqrt(q);
        const double g = m.sigma * s / q32;
        return {g, m.sigma * (cos(x) / q32 - 1.5 * s * s / (q32 * q)), s / q32,
                -1.5 * m.sigma * s / (q32 * q)};
      }
      case ModelKind::kFitted: {
        const double e = exp(-x * x / m.b), g = 2.0 * m.a * x / m.b * e;
        return {g, 2.0 * m.a / m.b * e * (1.0 - 2.0 * x * x / m.b), 2.0 * x / m.b * e,
                g * (x * x / (m.b * m.b) - 1.0 / m.b)};
      }
      case ModelKind::kApproximate:
        break;
    }
    const double den = x * x + m.mu * m.mu;
    return {m.eta * x / den, m.eta * (m.mu * m.mu - x * x) / (den * den), x / den,
            -2.0 * m.eta * x * m.mu / (den * den)};
  };
  const Law c1 = law(theta - m.alpha_1), c2 = law(theta + m.alpha_2);
  const double inv_j = 1.0 / m.j;
  ModelCoefficients<double>& dc = d.coefficient;
  double torque_theta = i1 * c1.dx + i2 * c2.dx;  // ∂(Γ − R)/∂θ
  dc.alpha_1 = -i1 * c1.dx * inv_j;
  dc.alpha_2 = i2 * c2.dx * inv_j;
  const double law_1 = (i1 * c1.d1 + i2 * c2.d1) * inv_j, law_2 = (i1 * c1.d2 + i2 * c2.d2) * inv_j;
  switch (kind) {
    case ModelKind::kCharges:
      dc.sigma = law_1;
      dc.epsilon = law_2;
      break;
    case ModelKind::kFitted:
      dc.a = law_1;
      dc.b = law_2;
      break;
    case ModelKind::kApproximate:
      dc.eta = law_1;
      dc.mu = law_2;
      break;
  }
  dc.c = -theta * inv_j;
  double friction_v;       // ∂F/∂θ̇
  double restoring = 0.0;  // R and F: the expressions of RestoringTorque and FrictionTorque
  double friction = 0.0;
  if (kind == ModelKind::kApproximate) {
    restoring = m.c * theta + m.gamma * (theta - theta * theta * theta / 6.0);
    friction = LinearFrictionCoefficient(m) * velocity;
    torque_theta -= m.c + m.gamma * (1.0 - 0.5 * theta * theta);
    dc.gamma = -(theta - theta * theta * theta / 6.0) * inv_j;
    friction_v = LinearFrictionCoefficient(m);
    dc.beta = -velocity * inv_j;
    dc.chi = -m.ms * velocity * inv_j;
    dc.ms = -m.chi * velocity * inv_j;
  } else {
    const double s = sin(theta);
    restoring = m.c * theta + m.gamma * s;
    torque_theta -= m.c + m.gamma * cos(theta);
    dc.gamma = -s * inv_j;
    const double e = exp(-velocity * velocity / (m.vs * m.vs));
    const double th = tanh(m.chi * velocity), sech2 = 1.0 - th * th;
    const double stribeck = m.mc + (m.ms - m.mc) * e;
    friction = m.beta * velocity + stribeck * th;
    friction_v =
        m.beta - (m.ms - m.mc) * e * 2.0 * velocity / (m.vs * m.vs) * th + stribeck * m.chi * sech2;
    dc.beta = -velocity * inv_j;
    dc.mc = -(1.0 - e) * th * inv_j;
    dc.ms = -e * th * inv_j;
    dc.vs = -(m.ms - m.mc) * e * 2.0 * velocity * velocity / (m.vs * m.vs * m.vs) * th * inv_j;
    dc.chi = -stribeck * velocity * sech2 * inv_j;
  }
  // θ̈ itself, in Acceleration's operation order (the same bits: every piece above is written
  // as its function template writes it).
  d.value = (i1 * c1.g + i2 * c2.g - restoring - friction) / m.j;
  dc.j = -d.value * inv_j;
  d.theta = torque_theta * inv_j;
  d.velocity = -friction_v * inv_j;
  return d;
}

}  // namespace eom
}  // namespace magpend
