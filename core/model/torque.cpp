#include "core/model/torque.hpp"

#include <cmath>
#include <numbers>

#include "core/model/equation_of_motion.hpp"

namespace magpend {

double ChargesLaw::Torque(double x) const { return eom::ChargesTorque(sigma_, eps_, x); }

double ChargesLaw::TorqueSlope(double x) const {
  // d/dx [sin x q^{-3/2}] = [cos x · q − (3/2) sin² x] / q^{5/2}; the same as Eq. (15)'s
  // [cos 2x + 4(1+ε) cos x − 5] / (4 q^{5/2}).
  const double c = std::cos(x), s = std::sin(x);
  const double q = 1.0 + eps_ - c;
  return sigma_ * (c * q - 1.5 * s * s) / (q * q * std::sqrt(q));
}

double ChargesLaw::Potential(double x) const {
  return 2.0 * sigma_ / std::sqrt(1.0 + eps_ - std::cos(x));
}

double FittedLaw::Torque(double x) const { return eom::FittedTorque(a_, b_, x); }

double FittedLaw::TorqueSlope(double x) const {
  return 2.0 * a_ / b_ * (1.0 - 2.0 * x * x / b_) * std::exp(-x * x / b_);
}

double FittedLaw::Potential(double x) const { return a_ * std::exp(-x * x / b_); }

double RationalLaw::Torque(double x) const { return eom::RationalTorque(eta_, mu_, x); }

double RationalLaw::TorqueSlope(double x) const {
  const double d = x * x + mu_ * mu_;
  return eta_ * (mu_ * mu_ - x * x) / (d * d);
}

double RationalLaw::Potential(double x) const { return -0.5 * eta_ * std::log(x * x + mu_ * mu_); }

RationalCoefficients ApproximateModelCoefficients(double sigma, double eps, EtaReading reading) {
  const double s = std::sqrt(eps * eps + 2.0 * eps + 4.0);
  const double c = 1.0 + eps - s;  // = −cos μ
  const double mu = std::numbers::pi - std::acos(c);
  // √(1−c²) = sin μ and 2ε+2−s = 1+ε−cos μ, so with factor 2 the rational peak η/(2μ) equals
  // model 1's peak g1(μ); the paper prints 9, which makes it 4.5 times larger.
  const double factor = reading == EtaReading::kPrinted ? 9.0 : 2.0;
  const double eta =
      factor * mu * sigma * std::sqrt(1.0 - c * c) / std::pow(2.0 * eps + 2.0 - s, 1.5);
  return {mu, eta};
}

}  // namespace magpend
