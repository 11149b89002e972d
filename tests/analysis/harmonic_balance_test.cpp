// Harmonic balance of the approximate model (Eq. (19)), the paper's polynomial (Eqs. (20)–(21)),
// and the simulated f/2 amplitude: closed forms first, then properties, then the Fig 13 numbers.
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "core/analysis/harmonic_balance.hpp"
#include "fits/sigma_fit.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

PendulumParameters WithSigma(double alpha_rad) {
  static const double sigma = FitSigmaToModel2(PaperParameters(), SigmaFitOptions{}).sigma_nm_per_a;
  PendulumParameters p = PaperParameters();
  p.sigma_nm_per_a = sigma;
  p.alpha_rad = alpha_rad;
  return p;
}

Pendulum Unforced(const PendulumParameters& p, double f) {
  return Pendulum(ModelKind::kApproximate, p, std::make_shared<SineDrive>(0.0, 0.0, f, 0.0));
}

TEST(HarmonicBalance, LinearResidualMatchesClosedForm) {
  PendulumParameters p = WithSigma(kPi / 10);
  p.gamma_nm = 0.0;
  const double f = 1.3, half_omega = kPi * f;
  const double d = p.beta_nm_s_per_rad + p.chi_s_per_rad * p.ms_nm;
  const Pendulum pend = Unforced(p, f);
  for (auto [a, b] : {std::pair{0.3, -0.2}, std::pair{-1.1, 0.7}, std::pair{0.0, 2.0}}) {
    const auto r = GalerkinResidual(pend, f, a, b, 256);
    const double k = p.c_nm_per_rad - p.j_kg_m2 * half_omega * half_omega;
    EXPECT_NEAR(r[0], k * a + d * half_omega * b, 1e-12);
    EXPECT_NEAR(r[1], k * b - d * half_omega * a, 1e-12);
  }
}

TEST(HarmonicBalance, CubicResidualMatchesDuffingClosedForm) {
  const PendulumParameters p = WithSigma(kPi / 10);
  const double f = 1.8, half_omega = kPi * f;
  const double d = p.beta_nm_s_per_rad + p.chi_s_per_rad * p.ms_nm;
  const Pendulum pend = Unforced(p, f);
  for (auto [a, b] : {std::pair{0.4, 0.1}, std::pair{-0.9, 1.3}}) {
    const auto r = GalerkinResidual(pend, f, a, b, 64);
    const double m2 = a * a + b * b;
    const double k = p.c_nm_per_rad + p.gamma_nm - p.j_kg_m2 * half_omega * half_omega -
                     p.gamma_nm / 6.0 * 0.75 * m2;
    EXPECT_NEAR(r[0], k * a + d * half_omega * b, 1e-12);
    EXPECT_NEAR(r[1], k * b - d * half_omega * a, 1e-12);
  }
}

TEST(HarmonicBalance, TrivialBranchIsAlwaysFoundAndFlagged) {
  const HarmonicBalanceResult r = SolveHarmonicBalance(WithSigma(kPi / 10), 0.5, 0.5, 1.8, 0.0, {});
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_FALSE(r.branches.empty());
  EXPECT_TRUE(r.branches.front().trivial);
  EXPECT_EQ(r.branches.front().amplitude_rad, 0.0);
  for (std::size_t k = 1; k < r.branches.size(); ++k) EXPECT_FALSE(r.branches[k].trivial);
}

TEST(HarmonicBalance, NewtonFromManyStartsFindsDistinctConvergedBranches) {
  const HarmonicBalanceResult r = SolveHarmonicBalance(WithSigma(kPi / 10), 1.0, 1.0, 1.8, 0.0, {});
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_GE(r.branches.size(), 3u) << r.message;
  for (std::size_t i = 0; i < r.branches.size(); ++i) {
    const HbBranch& b = r.branches[i];
    EXPECT_LT(b.residual_nm, 1e-10);
    // Re-evaluate independently of the solver's bookkeeping.
    const Pendulum pend(ModelKind::kApproximate, WithSigma(kPi / 10),
                        std::make_shared<SineDrive>(1.0, 1.0, 1.8, 0.0));
    const auto res = GalerkinResidual(pend, 1.8, b.a_rad, b.b_rad, 256);
    EXPECT_LT(std::hypot(res[0], res[1]), 1e-10);
    EXPECT_NEAR(b.amplitude_rad, std::hypot(b.a_rad, b.b_rad), 1e-15);
    for (std::size_t j = 0; j < i; ++j) {
      const HbBranch& c = r.branches[j];
      const double same = std::hypot(b.a_rad - c.a_rad, b.b_rad - c.b_rad);
      const double flipped = std::hypot(b.a_rad + c.a_rad, b.b_rad + c.b_rad);
      EXPECT_GT(std::min(same, flipped), 1e-6);
    }
  }
  // More starts find nothing new.
  HarmonicBalanceOptions more;
  more.start_amplitudes = 48;
  more.start_phases = 16;
  EXPECT_EQ(SolveHarmonicBalance(WithSigma(kPi / 10), 1.0, 1.0, 1.8, 0.0, more).branches.size(),
            r.branches.size());
}

// θ = 0 is an exact orbit, so its ansatz multipliers are exact: compare them with the monodromy
// matrix of the SUNDIALS flow by central differences, and their verdict with simulation.
TEST(HarmonicBalance, TrivialBranchFloquetMatchesFlowAndSimulation) {
  const PendulumParameters p = WithSigma(kPi / 10);
  const double f = 1.8;
  for (double im : {0.05, 0.2}) {
    const Pendulum pend(ModelKind::kApproximate, p, std::make_shared<SineDrive>(im, im, f, 0.0));
    const auto lambda = AnsatzFloquetMultipliers(pend, f, 0.0, 0.0, 2048);
    IntegratorOptions io;
    io.rtol = 1e-12;
    io.atol = 1e-14;
    Eigen::Matrix2d m;
    const double h = 1e-6;
    for (int col = 0; col < 2; ++col) {
      std::vector<double> plus{0.0, 0.0}, minus{0.0, 0.0};
      plus[static_cast<std::size_t>(col)] = h;
      minus[static_cast<std::size_t>(col)] = -h;
      TrajectoryRequest req;
      req.t_end = 2.0 / f;
      req.y0 = plus;
      const auto yp = Integrate(pend, req, io);
      req.y0 = minus;
      const auto ym = Integrate(pend, req, io);
      ASSERT_TRUE(yp.ok() && ym.ok());
      for (int row = 0; row < 2; ++row)
        m(row, col) = (yp.y_final[static_cast<std::size_t>(row)] -
                       ym.y_final[static_cast<std::size_t>(row)]) /
                      (2.0 * h);
    }
    Eigen::EigenSolver<Eigen::Matrix2d> es(m, false);
    const double flow_max = std::max(std::abs(es.eigenvalues()(0)), std::abs(es.eigenvalues()(1)));
    EXPECT_NEAR(std::abs(lambda[0]), flow_max, 1e-5 * flow_max) << "Im " << im;

    const HarmonicBalanceResult r = SolveHarmonicBalance(p, im, im, f, 0.0, {});
    ASSERT_TRUE(r.ok && r.branches.front().trivial);
    SubharmonicAmplitudeOptions so;
    so.transient_drive_periods = 20;
    so.sample_response_periods = 4;
    const SubharmonicAmplitude s = SimulatedHalfFrequencyAmplitude(pend, f, {1e-3, 0.0}, so);
    if (r.branches.front().stable) {
      ASSERT_TRUE(s.ok) << s.message;
      EXPECT_LT(s.half_range_rad, 1e-8) << "Im " << im;  // decayed onto θ = 0
    } else {
      EXPECT_TRUE(!s.ok || s.half_range_rad > 1e-2) << "Im " << im;  // left θ = 0
    }
  }
  // Im = 0.05 A is below and 0.2 A above the parametric instability of θ = 0 at 1.8 Hz.
  EXPECT_TRUE(SolveHarmonicBalance(p, 0.05, 0.05, f, 0.0, {}).branches.front().stable);
  EXPECT_FALSE(SolveHarmonicBalance(p, 0.2, 0.2, f, 0.0, {}).branches.front().stable);
}

// The one-term ansatz is far from a true orbit where the torque is sharply peaked, so the ansatz
// multipliers of non-trivial branches are only indicative: printed beside simulation, not asserted.
TEST(HarmonicBalance, NonTrivialBranchesAreReportedBesideSimulation) {
  const PendulumParameters p = WithSigma(kPi / 10);
  const double f = 1.8, im = 0.2;
  const HarmonicBalanceResult r = SolveHarmonicBalance(p, im, im, f, 0.0, {});
  ASSERT_TRUE(r.ok) << r.message;
  const Pendulum pend(ModelKind::kApproximate, p, std::make_shared<SineDrive>(im, im, f, 0.0));
  SubharmonicAmplitudeOptions so;
  so.transient_drive_periods = 60;
  so.sample_response_periods = 10;
  for (const HbBranch& b : r.branches) {
    if (b.trivial) continue;
    const SubharmonicAmplitude s =
        SimulatedHalfFrequencyAmplitude(pend, f, {b.a_rad, kPi * f * b.b_rad}, so);
    std::printf("  Im 0.2 A branch θm = %.5f stable=%d |λ|max = %.3g -> simulated f/2 %s %.5f\n",
                b.amplitude_rad, b.stable, std::abs(b.floquet_multipliers[0]),
                s.ok ? "amplitude" : s.message.c_str(), s.amplitude_rad);
    EXPECT_TRUE(s.ok || s.escaped) << s.message;
  }
}

TEST(HarmonicBalance, PaperCoefficientsMatchHandDerivation) {
  const PendulumParameters p = WithSigma(kPi / 8);
  const double im = 1.5, f = 1.8;
  const std::vector<double> c = PaperPolynomialCoefficients(p, im, im, f, 0.0);
  ASSERT_EQ(c.size(), 7u);
  // Eqs. (18) and (21) re-typed here from the paper.
  const double eps = p.r_m * p.r_m / (2.0 * p.ell_m * (p.ell_m + p.r_m));
  const double s = std::sqrt(eps * eps + 2.0 * eps + 4.0);
  const double mu = kPi - std::acos(1.0 + eps - s);
  const double eta = 9.0 * mu * p.sigma_nm_per_a * std::sqrt(1.0 - std::pow(1.0 + eps - s, 2)) /
                     std::pow(2.0 * eps + 2.0 - s, 1.5);
  const double w = 2.0 * kPi * f;
  const double bp = (p.beta_nm_s_per_rad + p.chi_s_per_rad * p.ms_nm) * w;
  const double ups = mu * mu - p.alpha_rad * p.alpha_rad;
  const double psi = p.j_kg_m2 * w * w - p.c_nm_per_rad - p.gamma_nm;
  const double a0 = -ups * ups * eta * eta * (2.0 * im) * (2.0 * im) +
                    4.0 * (bp * bp + psi * psi) * std::pow(mu * mu + p.alpha_rad * p.alpha_rad, 4);
  EXPECT_NEAR(c[0], a0, 1e-12 * std::abs(a0));
  EXPECT_NEAR(c[6], 1225.0 * p.gamma_nm * p.gamma_nm, 1e-15);
  // φ = π with Im1 = Im2 cancels the drive term of A0.
  const std::vector<double> out = PaperPolynomialCoefficients(p, im, im, f, kPi);
  EXPECT_NEAR(out[0],
              4.0 * (bp * bp + psi * psi) * std::pow(mu * mu + p.alpha_rad * p.alpha_rad, 4),
              1e-9 * std::abs(a0));
}

TEST(HarmonicBalance, PaperRootsSatisfyThePolynomial) {
  for (double alpha : {kPi / 10, kPi / 8}) {
    for (double im : {0.2, 1.0, 2.0}) {
      const std::vector<double> c = PaperPolynomialCoefficients(WithSigma(alpha), im, im, 1.8, 0.0);
      for (double th : PaperPolynomialRoots(c)) {
        const double x = th * th;
        double v = 0.0, scale = 0.0;
        for (int k = 6; k >= 0; --k) {
          v = v * x + c[static_cast<std::size_t>(k)];
          scale += std::abs(c[static_cast<std::size_t>(k)]) * std::pow(x, k);
        }
        EXPECT_LT(std::abs(v), 1e-9 * scale) << "alpha " << alpha << " Im " << im << " root " << th;
      }
    }
  }
  // (x − 1)(x − 4) = x² − 5x + 4: θm = 1, 2.
  const std::vector<double> r = PaperPolynomialRoots({4.0, -5.0, 1.0});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], 1.0, 1e-14);
  EXPECT_NEAR(r[1], 2.0, 1e-14);
}

// θ̈ + 2ζω0 θ̇ + ω0² θ = F cos(Ωt) + G cos(2Ωt) + H, Ω = ω/2.
struct ForcedOscillator final : OdeSystem {
  double w0 = 9.0, zeta_w0 = 2.0, big_omega = kPi * 1.0, f = 0.7, g = 0.5, h = 0.3;
  [[nodiscard]] std::size_t Dimension() const override { return 2; }
  void Rhs(double t, const double* y, double* dy) const override {
    dy[0] = y[1];
    dy[1] = -2.0 * zeta_w0 * y[1] - w0 * w0 * y[0] + f * std::cos(big_omega * t) +
            g * std::cos(2.0 * big_omega * t) + h;
  }
};

TEST(HarmonicBalance, SimulatedAmplitudeRecoversForcedLinearOscillator) {
  const ForcedOscillator osc;
  SubharmonicAmplitudeOptions o;
  o.transient_drive_periods = 20;  // e^{−ζω0 t} = e^{−40}
  o.sample_response_periods = 3;
  const SubharmonicAmplitude s = SimulatedHalfFrequencyAmplitude(osc, 1.0, {0.2, -1.0}, o);
  ASSERT_TRUE(s.ok) << s.message;
  const std::complex<double> hc =
      osc.f / std::complex<double>(osc.w0 * osc.w0 - osc.big_omega * osc.big_omega,
                                   2.0 * osc.zeta_w0 * osc.big_omega);
  EXPECT_NEAR(s.amplitude_rad, std::abs(hc), 1e-6);
  EXPECT_NEAR(s.a_rad, hc.real(), 1e-6);
  EXPECT_NEAR(s.b_rad, -hc.imag(), 1e-6);
  EXPECT_NEAR(s.mean_rad, osc.h / (osc.w0 * osc.w0), 1e-6);
}

TEST(HarmonicBalance, InvalidInputIsReportedNotThrown) {
  HarmonicBalanceOptions bad;
  bad.quadrature_points = 4;
  EXPECT_FALSE(SolveHarmonicBalance(WithSigma(kPi / 10), 1, 1, 1.8, 0, bad).ok);
  PendulumParameters no_sigma = PaperParameters();
  const HarmonicBalanceResult r = SolveHarmonicBalance(no_sigma, 1, 1, 1.8, 0, {});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("sigma"), std::string::npos) << r.message;
}

// Fig 13's points: the numbers are printed; only the consistency of the comparison is asserted.
TEST(HarmonicBalance, SweepReportsBranchesPaperRootsAndSimulations) {
  const auto t0 = std::chrono::steady_clock::now();
  HbSweepOptions o;
  o.simulated_models = {ModelKind::kApproximate, ModelKind::kCharges};
  o.simulation.transient_drive_periods = 100;
  o.simulation.sample_response_periods = 10;
  // ARKODE's default order-8 table in SUNDIALS 6.4 stalls (h ~ 1e-6, repeated error-test
  // failures) on some model-1 transients here; CVODE Adams does not.
  o.simulation.solver.method = Method::kCvodeAdams;
  for (double alpha : {kPi / 10, kPi / 8}) {
    const HbSweepResult sw =
        SweepHarmonicBalance(WithSigma(alpha), 1.8, 0.0, {0.2, 0.5, 1.0, 1.5, 2.0}, o);
    ASSERT_TRUE(sw.ok) << sw.message;
    ASSERT_EQ(sw.points.size(), 5u);
    std::printf("alpha = pi/%g, f = 1.8 Hz, phi = 0\n", kPi / alpha);
    for (const HbSweepPoint& pt : sw.points) {
      const HarmonicBalanceResult& b = pt.balance;
      ASSERT_TRUE(b.ok) << b.message;
      std::printf(" Im = %.1f A: ours", pt.current_amplitude_a);
      std::size_t nontrivial = 0;
      for (const HbBranch& br : b.branches) {
        std::printf(" %.4f%s", br.amplitude_rad, br.stable ? "(s)" : "(u)");
        if (!br.trivial) ++nontrivial;
      }
      std::printf(" | paper");
      for (double th : b.paper_roots_rad) std::printf(" %.4f", th);
      std::printf(" | max rel %.3g agrees=%d | sim hb %s%.4f model1 %s%.4f\n",
                  b.max_disagreement_relative, b.agrees, pt.simulated[0].escaped ? "ESCAPED " : "",
                  pt.simulated[0].amplitude_rad, pt.simulated[1].escaped ? "ESCAPED " : "",
                  pt.simulated[1].amplitude_rad);
      EXPECT_EQ(b.paper_coefficients.size(), 7u);
      EXPECT_EQ(b.pairings.size(), b.paper_roots_rad.empty() ? 0u : nontrivial);
      double max_rel = 0.0;
      for (const HbPairing& pr : b.pairings) {
        EXPECT_NEAR(pr.difference_rad, pr.ours_rad - pr.paper_rad, 1e-15);
        max_rel = std::max(max_rel, pr.relative);
      }
      EXPECT_EQ(b.max_disagreement_relative, max_rel);
      if (b.agrees) {
        EXPECT_EQ(nontrivial, b.paper_roots_rad.size());
        EXPECT_LE(b.max_disagreement_relative, 0.05);
      }
      EXPECT_FALSE(b.comparison.empty());
      ASSERT_EQ(pt.simulated.size(), 2u);
      for (const SubharmonicAmplitude& s : pt.simulated)
        EXPECT_TRUE(s.ok || s.escaped) << s.message;
    }
  }
  std::printf("sweep took %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace
}  // namespace magpend
