// Free-decay identification (fits/free_decay): the amplitude factor against the elliptic
// integral, and pendulums that are not the paper's, integrated by SUNDIALS (not the fit's own
// RK4) with friction laws written differently from the fit's (a dry friction smoothed over
// 0.02 rad/s instead of ε, an air drag v|v|), quantised by a 4096-count encoder whose zero is
// far from the swing: the law chosen by BIC, ω₀² within 0.1 %, the residual at the
// quantisation's noise, no value at a bound; and the refusals (too few swings).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/solve/integrator.hpp"
#include "fits/free_decay.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

// θ̈ = −w2 sin θ − b v − c tanh(v/0.02) − d v|v|.
class Truth : public OdeSystem {
 public:
  Truth(double w2, double b, double c, double d) : w2_(w2), b_(b), c_(c), d_(d) {}
  std::size_t Dimension() const override { return 2; }
  void Rhs(double, const double* y, double* f) const override {
    f[0] = y[1];
    f[1] = -w2_ * std::sin(y[0]) - b_ * y[1] - c_ * std::tanh(y[1] / 0.02) -
           d_ * y[1] * std::abs(y[1]);
  }

 private:
  double w2_, b_, c_, d_;
};

// A log of the truth from θ(0) = a0 at rest, 100 Hz, `seconds` long, as counts of a 4096-count
// encoder (rounded) whose zero is 1000 counts from the rest position.
EncoderLog Decay(const Truth& truth, double a0, double seconds) {
  TrajectoryRequest req;
  req.y0 = {a0, 0.0};
  req.t_end = seconds;
  for (int k = 1; k <= static_cast<int>(seconds * 100); ++k) req.output_times.push_back(k / 100.0);
  IntegratorOptions opt;
  opt.max_step = 0.005;
  const TrajectoryResult r = Integrate(truth, req, opt);
  EXPECT_TRUE(r.ok()) << r.message;
  EncoderLog log;
  log.source = "decay.csv";
  log.counts_per_rev = 4096;
  log.sample_rate_hz = 100;
  const auto counts = [](double theta) { return std::round(theta / (2 * kPi) * 4096) + 1000; };
  log.t_s.push_back(0.0);
  log.counts.push_back(counts(a0));
  for (std::size_t k = 0; k < r.times.size(); ++k) {
    log.t_s.push_back(r.times[k]);
    log.counts.push_back(counts(r.states[k][0]));
  }
  log.i1_a.assign(log.t_s.size(), 0.0);
  log.i2_a.assign(log.t_s.size(), 0.0);
  return log;
}

const FreeDecayFit& Chosen(const FreeDecayResult& r) {
  return r.laws.at(static_cast<std::size_t>(r.chosen));
}

void ExpectIdentified(const FreeDecayResult& r, const std::string& law, double w2) {
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_GE(r.chosen, 0);
  const FreeDecayFit& f = Chosen(r);
  EXPECT_EQ(f.law, law);
  EXPECT_NEAR(f.parameters[0].value, w2, 1e-3 * w2);
  EXPECT_LE(f.residual_to_noise, 1.5);
  for (const FreeDecayValue& v : f.parameters) {
    EXPECT_FALSE(v.at_bound) << v.key;
    EXPECT_TRUE(v.ci95_lo <= v.value && v.value <= v.ci95_hi) << v.key;
  }
}

TEST(FreeDecay, AmplitudeFactorIsTheEllipticIntegral) {
  // T/T₀ = 2K(k)/π, k = sin(A/2): 1.18034060 at A = π/2 (the complete elliptic integral
  // K(1/√2) = 1.85407468), and the series 1 + A²/16 + 11A⁴/3072 for small A.
  EXPECT_NEAR(LargeAmplitudePeriodFactor(kPi / 2), 2 * 1.8540746773013719 / kPi, 1e-12);
  const double a = 0.05;
  EXPECT_NEAR(LargeAmplitudePeriodFactor(a), 1 + a * a / 16 + 11 * std::pow(a, 4) / 3072, 1e-10);
  EXPECT_DOUBLE_EQ(LargeAmplitudePeriodFactor(0.0), 1.0);
}

TEST(FreeDecay, ViscousDecayOfAnotherPendulum) {
  const Truth truth(20.0, 0.15, 0.0, 0.0);
  const FreeDecayResult r = IdentifyFreeDecay({Decay(truth, 1.2, 20.0)}, {});
  ExpectIdentified(r, "viscous", 20.0);
  EXPECT_NEAR(Chosen(r).parameters[1].value, 0.15, 0.15 * 0.02);
  // The noise is the 4096-count quantisation, q/√12 (estimated: within 5 %).
  EXPECT_NEAR(r.noise_rad, 2 * kPi / 4096 / std::sqrt(12.0),
              0.05 * 2 * kPi / 4096 / std::sqrt(12.0));
}

TEST(FreeDecay, DryFrictionSmoothedOtherwiseIsCoulomb) {
  const Truth truth(30.0, 0.0, 0.25, 0.0);
  const FreeDecayResult r = IdentifyFreeDecay({Decay(truth, 1.0, 20.0)}, {});
  ExpectIdentified(r, "coulomb", 30.0);
  EXPECT_NEAR(Chosen(r).parameters[1].value, 0.25, 0.25 * 0.03);
}

TEST(FreeDecay, AirDragIsQuadratic) {
  const Truth truth(15.0, 0.0, 0.0, 0.08);
  const FreeDecayResult r = IdentifyFreeDecay({Decay(truth, 1.3, 25.0)}, {});
  ExpectIdentified(r, "quadratic", 15.0);
  EXPECT_NEAR(Chosen(r).parameters[1].value, 0.08, 0.08 * 0.03);
}

TEST(FreeDecay, TwoLogsShareTheParameters) {
  const Truth truth(20.0, 0.1, 0.05, 0.0);
  const FreeDecayResult r =
      IdentifyFreeDecay({Decay(truth, 1.0, 15.0), Decay(truth, 0.6, 15.0)}, {});
  ExpectIdentified(r, "viscous+coulomb", 20.0);
  EXPECT_EQ(Chosen(r).offset_rad.size(), 2u);
}

TEST(FreeDecay, GivenInertiaGivesTorques) {
  const Truth truth(20.0, 0.15, 0.0, 0.0);
  FreeDecayOptions o;
  o.inertia_kg_m2 = 2e-3;
  o.laws = {"viscous"};
  const FreeDecayResult r = IdentifyFreeDecay({Decay(truth, 1.0, 10.0)}, o);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.laws.size(), 1u);
  bool said = false;
  for (const std::string& s : r.determined) said = said || s.find("γ = 0.04") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(FreeDecay, TooFewSwingsIsRefusedWithAReason) {
  const Truth truth(20.0, 0.15, 0.0, 0.0);
  const FreeDecayResult r = IdentifyFreeDecay({Decay(truth, 1.0, 1.2)}, {});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("a free decay needs several periods"), std::string::npos) << r.message;
  std::string why;
  FreeDecayOptions o;
  o.laws = {"dry"};
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("viscous+coulomb"), std::string::npos);
}

}  // namespace
}  // namespace magpend
