// Models: expressions, parameters, torque laws, the pendulum's vector field and Jacobian, the σ
// fit.
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "core/model/expression.hpp"
#include "core/model/pendulum.hpp"
#include "fits/sigma_fit.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Expression, EvaluatesArithmeticWithPiAndDegrees) {
  EXPECT_DOUBLE_EQ(EvaluateExpression("pi/6"), kPi / 6);
  EXPECT_DOUBLE_EQ(EvaluateExpression("30 deg"), kPi / 6);
  EXPECT_DOUBLE_EQ(EvaluateExpression(" -1.5 "), -1.5);
  EXPECT_DOUBLE_EQ(EvaluateExpression("2*(1+pi)/4"), (1 + kPi) / 2);
  EXPECT_DOUBLE_EQ(EvaluateExpression("2^3^0"), 2.0);
  EXPECT_DOUBLE_EQ(EvaluateExpression("-2^2"), -4.0);
  EXPECT_DOUBLE_EQ(EvaluateExpression("sqrt(2)*sqrt(2)"), 2.0000000000000004);
  EXPECT_DOUBLE_EQ(EvaluateExpression("1e-3"), 1e-3);
}

TEST(Expression, RejectsMalformedTextWithItsColumn) {
  for (const char* bad : {"2*(1+", "pix", "1/0", "", "abc", "1 2", "sqrt(-1)", "1e999"}) {
    EXPECT_THROW(EvaluateExpression(bad), ExpressionError) << bad;
  }
  try {
    EvaluateExpression("1 + * 2");
    FAIL();
  } catch (const ExpressionError& e) {
    EXPECT_EQ(e.column(), 4u);
    EXPECT_NE(std::string(e.what()).find("column 5"), std::string::npos) << e.what();
  }
}

TEST(Expression, DeepNestingAndLongTextStopAtTheLimitsWithoutRecursingFurther) {
  // Each of these recursed once per character before the limit; 10^5 levels overflowed the stack.
  const auto nested = [](const std::string& open, const std::string& body, const std::string& close,
                         int n) {
    std::string s;
    for (int k = 0; k < n; ++k) s += open;
    s += body;
    for (int k = 0; k < n; ++k) s += close;
    return s;
  };
  const int deep = kMaxExpressionDepth + 1, fine = kMaxExpressionDepth - 1;
  for (const std::string& bad : {nested("(", "0.5", ")", deep), nested("-", "0.5", "", deep),
                                 nested("1^", "0.5", "", deep), nested("sqrt(", "2", ")", deep)}) {
    try {
      EvaluateExpression(bad);
      FAIL() << bad;
    } catch (const ExpressionError& e) {
      EXPECT_NE(std::string(e.what()).find("nested deeper than 100 levels"), std::string::npos)
          << e.what();
      EXPECT_LT(std::string(e.what()).size(), 300u);  // quotes only the part around the column
    }
  }
  EXPECT_DOUBLE_EQ(EvaluateExpression(nested("(", "0.5", ")", fine)), 0.5);
  EXPECT_DOUBLE_EQ(EvaluateExpression(nested("-", "0.5", "", 98)), 0.5);
  // Length: the limit itself is fine, one byte more is not.
  const std::string ones = nested("1+", "0", "", (kMaxExpressionLength - 1) / 2);
  EXPECT_DOUBLE_EQ(EvaluateExpression(ones), static_cast<double>((kMaxExpressionLength - 1) / 2));
  EXPECT_THROW(EvaluateExpression(std::string(kMaxExpressionLength + 1, '1')), ExpressionError);
  // A non-ASCII character is quoted whole.
  try {
    EvaluateExpression("2\u00d73");
    FAIL();
  } catch (const ExpressionError& e) {
    EXPECT_NE(std::string(e.what()).find("unexpected '\u00d7'"), std::string::npos) << e.what();
  }
}

TEST(Parameters, PaperPresetIsTableOneWithGeometricEpsilon) {
  const PendulumParameters p = PaperParameters();
  EXPECT_DOUBLE_EQ(p.j_kg_m2, 6.787e-4);
  EXPECT_DOUBLE_EQ(p.alpha_rad, kPi / 6);
  EXPECT_NEAR(p.Epsilon(), 3.205e-3, 1e-6);  // docs/model.md §3.2
  EXPECT_FALSE(p.HasSigma());
  std::string why;
  EXPECT_TRUE(p.IsValid(&why)) << why;
}

TEST(Parameters, AnOutOfRangeValueNamesItsKeyAndBound) {
  PendulumParameters p = PaperParameters();
  p.j_kg_m2 = -1;
  std::string why;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("j_kg_m2"), std::string::npos) << why;
  EXPECT_NE(why.find("0 < j_kg_m2"), std::string::npos) << why;
}

// Central differences: error O(h²) ≈ 1e-10 relative for these smooth functions at h = 1e-6.
template <class F>
double Derivative(F f, double x, double h = 1e-6) {
  return (f(x + h) - f(x - h)) / (2 * h);
}

std::vector<std::unique_ptr<CoilTorqueLaw>> AllLaws() {
  std::vector<std::unique_ptr<CoilTorqueLaw>> laws;
  const double eps = PaperParameters().Epsilon();
  laws.push_back(std::make_unique<ChargesLaw>(1.57e-3, eps));
  laws.push_back(std::make_unique<FittedLaw>(4.253e-2, 1.818e-2));
  const auto rc = ApproximateModelCoefficients(1.57e-3, eps, EtaReading::kPrinted);
  laws.push_back(std::make_unique<RationalLaw>(rc.eta, rc.mu_rad));
  return laws;
}

TEST(TorqueLaws, AnalyticSlopeMatchesFiniteDifferencesForEveryLaw) {
  for (const auto& law : AllLaws()) {
    for (double x = -3.0; x <= 3.0; x += 0.0173) {
      const double fd = Derivative([&](double s) { return law->Torque(s); }, x);
      EXPECT_NEAR(law->TorqueSlope(x), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "x = " << x;
    }
  }
}

TEST(TorqueLaws, PotentialIsMinusTheAntiderivativeOfTorqueForEveryLaw) {
  for (const auto& law : AllLaws()) {
    for (double x = -3.0; x <= 3.0; x += 0.0173) {
      const double fd = -Derivative([&](double s) { return law->Potential(s); }, x);
      EXPECT_NEAR(law->Torque(x), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "x = " << x;
    }
  }
}

TEST(TorqueLaws, PositiveCurrentRepelsFromTheCoilAxis) {
  for (const auto& law : AllLaws()) {
    EXPECT_GT(law->Torque(0.05), 0);
    EXPECT_LT(law->Torque(-0.05), 0);
    EXPECT_DOUBLE_EQ(law->Torque(0.0), 0.0);
  }
}

TEST(TorqueLaws, ChargesSlopeEqualsThePrintedFormOfEquat13b) {
  const double sigma = 1.57e-3, eps = PaperParameters().Epsilon();
  const ChargesLaw law(sigma, eps);
  for (double x = -2.0; x <= 2.0; x += 0.01) {
    const double q = 1 + eps - std::cos(x);
    const double printed =
        sigma / 4 * (std::cos(2 * x) + 4 * (1 + eps) * std::cos(x) - 5) / std::pow(q, 2.5);
    EXPECT_NEAR(law.TorqueSlope(x), printed, 1e-12 * std::max(1.0, std::abs(printed)));
  }
}

TEST(ApproximateModel, MuIsTheOffsetOfModelOnesPeakTorque) {
  const double sigma = 1.57e-3, eps = PaperParameters().Epsilon();
  const ChargesLaw law(sigma, eps);
  const auto rc = ApproximateModelCoefficients(sigma, eps, EtaReading::kPrinted);
  EXPECT_NEAR(law.TorqueSlope(rc.mu_rad), 0.0, 1e-9 * law.TorqueSlope(0.0));
  double best_x = 0, best = 0;
  for (double x = 1e-4; x < 0.5; x += 1e-6)
    if (law.Torque(x) > best) best = law.Torque(x), best_x = x;
  EXPECT_NEAR(rc.mu_rad, best_x, 2e-6);
  EXPECT_NEAR(rc.mu_rad, std::sqrt(eps), 1e-3);  // docs/model.md §7: peak near √ε
}

TEST(ApproximateModel, PeakMatchedEtaReproducesModelOnesPeakAndPrintedEtaIsFourAndAHalfTimesIt) {
  const double sigma = 1.57e-3, eps = PaperParameters().Epsilon();
  const ChargesLaw law(sigma, eps);
  const auto matched = ApproximateModelCoefficients(sigma, eps, EtaReading::kPeakMatched);
  const auto printed = ApproximateModelCoefficients(sigma, eps, EtaReading::kPrinted);
  const RationalLaw rational(matched.eta, matched.mu_rad);
  EXPECT_NEAR(rational.Torque(matched.mu_rad), law.Torque(matched.mu_rad), 1e-12);
  EXPECT_NEAR(printed.eta / matched.eta, 4.5, 1e-12);
}

std::shared_ptr<const Drive> Sine() { return std::make_shared<SineDrive>(1.0, 0.7, 1.8, 0.4); }

PendulumParameters WithSigma() {
  PendulumParameters p = PaperParameters();
  p.sigma_nm_per_a = 1.57e-3;
  return p;
}

TEST(Pendulum, AnalyticJacobianMatchesFiniteDifferencesForEveryModel) {
  for (ModelKind kind : {ModelKind::kCharges, ModelKind::kFitted, ModelKind::kApproximate}) {
    const Pendulum p(kind, WithSigma(), Sine());
    for (double th : {-2.0, -0.6, -0.52, 0.0, 0.3, 0.55, 1.9}) {
      for (double v : {-8.0, -0.3, 0.0, 0.05, 4.0}) {
        for (double t : {0.0, 0.13, 0.41}) {
          double jac[4];
          p.Jacobian(t, std::array{th, v}.data(), jac);
          for (int col = 0; col < 2; ++col) {
            auto f = [&](double s) {
              std::array<double, 2> y{th, v}, d{};
              y[col] = s;
              p.Rhs(t, y.data(), d.data());
              return d[1];
            };
            const double fd = Derivative(f, col == 0 ? th : v, 1e-7);
            EXPECT_NEAR(jac[2 + col], fd, 1e-5 * std::max(1.0, std::abs(fd)))
                << ModelName(kind) << " th=" << th << " v=" << v << " col=" << col;
          }
          EXPECT_EQ(jac[0], 0.0);
          EXPECT_EQ(jac[1], 1.0);
        }
      }
    }
  }
}

TEST(Pendulum, PotentialGradientIsMinusTheStaticTorqueForEveryModel) {
  const Currents c{0.8, -1.3};
  for (ModelKind kind : {ModelKind::kCharges, ModelKind::kFitted, ModelKind::kApproximate}) {
    const Pendulum p(kind, WithSigma(), std::make_shared<ConstantDrive>(c));
    for (double th = -3.0; th <= 3.0; th += 0.031) {
      const double fd = -Derivative([&](double s) { return p.Potential(s, c); }, th);
      EXPECT_NEAR(p.StaticTorque(th, c), fd, 1e-6 * std::max(1.0, std::abs(fd)))
          << ModelName(kind) << " " << th;
    }
  }
}

TEST(Pendulum, StribeckFrictionIsOddWithSlopeBetaPlusChiMsAtRest) {
  const PendulumParameters q = WithSigma();
  const Pendulum p(ModelKind::kCharges, q, Sine());
  EXPECT_EQ(p.FrictionTorque(0.0), 0.0);
  EXPECT_NEAR(p.FrictionSlope(0.0), q.beta_nm_s_per_rad + q.chi_s_per_rad * q.ms_nm, 1e-15);
  for (double v : {0.1, 0.5, 2.0, 10.0})
    EXPECT_DOUBLE_EQ(p.FrictionTorque(-v), -p.FrictionTorque(v));
  // Far above vs the Stribeck term tends to the Coulomb level Mc.
  EXPECT_NEAR(p.FrictionTorque(20.0) - q.beta_nm_s_per_rad * 20.0, q.mc_nm, 1e-12);
}

TEST(Pendulum, ModelOneWithoutSigmaIsRejectedWithAReason) {
  try {
    Pendulum p(ModelKind::kCharges, PaperParameters(), Sine());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sigma"), std::string::npos);
  }
  EXPECT_NO_THROW(Pendulum(ModelKind::kFitted, PaperParameters(), Sine()));
}

TEST(Drive, SineCurrentsFollowTheirPhase) {
  const SineDrive in_phase(1.0, 1.0, 2.0, 0.0), out_of_phase(1.0, 1.0, 2.0, kPi);
  for (double t = 0; t < 1; t += 0.037) {
    EXPECT_DOUBLE_EQ(in_phase.At(t).i1_a, in_phase.At(t).i2_a);
    EXPECT_NEAR(out_of_phase.At(t).i1_a, -out_of_phase.At(t).i2_a, 1e-12);
    EXPECT_NEAR(in_phase.At(t).i1_a, std::sin(2 * kPi * 2.0 * t), 1e-12);
  }
}

TEST(SigmaFit, CeresOptimumEqualsTheClosedFormLeastSquares) {
  const SigmaFitResult r = FitSigmaToModel2(PaperParameters(), SigmaFitOptions{});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GT(r.sigma_nm_per_a, 0);
  // The problem is linear in σ: Ceres must land on Σgh/Σg² to solver precision.
  EXPECT_NEAR(r.sigma_nm_per_a / r.closed_form_sigma_nm_per_a, 1.0, 1e-9);
  EXPECT_GT(r.rms_residual_nm_per_a, 0);
  EXPECT_LT(r.relative_rms, 0.5);
  EXPECT_NEAR(r.epsilon, PaperParameters().Epsilon(), 1e-15);
}

TEST(SigmaFit, InvalidOptionsFailWithAReason) {
  SigmaFitOptions o;
  o.samples = 1;
  const SigmaFitResult r = FitSigmaToModel2(PaperParameters(), o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("samples"), std::string::npos);
}

}  // namespace
}  // namespace magpend
