// eom::AccelerationDerivatives, the fits' analytic partials of θ̈, against central differences of
// eom::Acceleration for every model, at points near a coil's torque peak, near the Stribeck
// hump of the friction and far from both.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/model/equation_of_motion.hpp"

namespace magpend {
namespace {

using Member = double ModelCoefficients<double>::*;

struct Field {
  const char* name;
  Member member;
};

const std::vector<Field>& Fields() {
  using M = ModelCoefficients<double>;
  static const std::vector<Field> f = {{"j", &M::j},
                                       {"beta", &M::beta},
                                       {"c", &M::c},
                                       {"gamma", &M::gamma},
                                       {"mc", &M::mc},
                                       {"ms", &M::ms},
                                       {"vs", &M::vs},
                                       {"chi", &M::chi},
                                       {"alpha_1", &M::alpha_1},
                                       {"alpha_2", &M::alpha_2},
                                       {"sigma", &M::sigma},
                                       {"epsilon", &M::epsilon},
                                       {"a", &M::a},
                                       {"b", &M::b},
                                       {"eta", &M::eta},
                                       {"mu", &M::mu}};
  return f;
}

ModelCoefficients<double> Coefficients() {
  ModelCoefficients<double> m;
  m.j = 6.787e-4;
  m.beta = 2.0e-4;
  m.c = 0.0174;
  m.gamma = 0.058;
  m.mc = 2.6e-4;
  m.ms = 6.8e-4;
  m.vs = 0.456;
  m.chi = 3.73;
  m.alpha_1 = 0.527;
  m.alpha_2 = 0.521;
  m.sigma = 6.0e-4;
  m.epsilon = 0.0032;
  m.a = 0.0425;
  m.b = 0.0182;
  m.eta = 0.0031;
  m.mu = 0.064;
  return m;
}

// Central difference with a step relative to the value (truncation error ~1e-10 relative here).
double Central(const std::function<double(double)>& f, double x) {
  const double h = 1e-5 * std::max(std::abs(x), 1e-3);
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

TEST(AccelerationPartials, MatchCentralDifferencesForEveryModelAndCoefficient) {
  const std::vector<std::pair<ModelKind, std::string>> models = {
      {ModelKind::kCharges, "1"}, {ModelKind::kFitted, "2"}, {ModelKind::kApproximate, "hb"}};
  // (θ, θ̇): beside coil 1's peak, on the Stribeck hump (θ̇ ≈ vs), fast and far from the coils.
  const std::vector<std::pair<double, double>> points = {
      {0.55, 0.03}, {0.49, -0.41}, {-0.50, 0.2}, {0.1, 2.7}, {-1.3, -5.0}};
  int checked = 0;
  for (const auto& [kind, name] : models)
    for (const auto& [theta, velocity] : points) {
      const ModelCoefficients<double> m = Coefficients();
      const double i1 = 0.8, i2 = -0.6;
      const eom::AccelerationPartials d =
          eom::AccelerationDerivatives(kind, m, theta, velocity, i1, i2);
      SCOPED_TRACE("model " + name + " at theta " + std::to_string(theta) + ", velocity " +
                   std::to_string(velocity));
      EXPECT_EQ(d.value, eom::Acceleration(kind, m, theta, velocity, i1, i2));  // bit for bit
      // Relative 1e-6, or absolute `floor` where the partial is near 0 (round-off in the
      // difference quotient): 1e-6 of θ̈'s size over the variable's.
      const auto close = [](double analytic, double numeric, double floor) {
        return std::abs(analytic - numeric) <= 1e-6 * std::abs(numeric) + floor;
      };
      const double a_scale = std::abs(d.value) + 1.0;
      const double dth =
          Central([&](double t) { return eom::Acceleration(kind, m, t, velocity, i1, i2); }, theta);
      EXPECT_PRED3(close, d.theta, dth, 1e-6 * a_scale) << "d/dtheta";
      const double dv =
          Central([&](double v) { return eom::Acceleration(kind, m, theta, v, i1, i2); }, velocity);
      EXPECT_PRED3(close, d.velocity, dv, 1e-6 * a_scale) << "d/dvelocity";
      for (const Field& f : Fields()) {
        const double numeric = Central(
            [&](double value) {
              ModelCoefficients<double> moved = m;
              moved.*f.member = value;
              return eom::Acceleration(kind, moved, theta, velocity, i1, i2);
            },
            m.*f.member);
        EXPECT_PRED3(close, d.coefficient.*f.member, numeric, 1e-6 * a_scale / (m.*f.member))
            << "d/d" << f.name;
        ++checked;
      }
    }
  EXPECT_EQ(checked, 3 * 5 * 16);
}

}  // namespace
}  // namespace magpend
