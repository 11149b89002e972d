// Equilibria, stability, the paper's approximate roots, the potential and claims 1–3 by value.
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "core/analysis/claims.hpp"
#include "core/analysis/equilibria.hpp"
#include "core/analysis/potential.hpp"
#include "fits/sigma_fit.hpp"

namespace magpend {
namespace {

PendulumParameters ModelOneParameters() {
  PendulumParameters p = PaperParameters();
  p.sigma_nm_per_a = FitSigmaToModel2(p, SigmaFitOptions{}).sigma_nm_per_a;
  return p;
}

Pendulum Make(ModelKind kind, Currents c) {
  return Pendulum(kind, ModelOneParameters(), std::make_shared<ConstantDrive>(c));
}

EquilibriaResult Find(const Pendulum& p, Currents c, int grid = 20001) {
  EquilibriaOptions o;
  o.grid_points = grid;
  return FindEquilibria(p, c, o);
}

TEST(Equilibria, BothCurrentsNegativeGiveThreeRootsWithTheOuterTwoStable) {  // claim 1
  for (Currents c : {Currents{-1, -1}, Currents{-1.5, -0.8}, Currents{-2, -2}}) {
    const EquilibriaResult r = Find(Make(ModelKind::kCharges, c), c);
    ASSERT_EQ(r.equilibria.size(), 3u) << c.i1_a << "," << c.i2_a;
    EXPECT_TRUE(r.equilibria[0].stable);
    EXPECT_FALSE(r.equilibria[1].stable);
    EXPECT_TRUE(r.equilibria[2].stable);
    EXPECT_EQ(r.equilibria[1].type, "saddle");
    EXPECT_EQ(r.equilibria[0].label, "b");
  }
}

TEST(Equilibria, EqualCurrentsGiveMirrorSymmetricRoots) {
  for (Currents c : {Currents{-1, -1}, Currents{1, 1}}) {
    const EquilibriaResult r = Find(Make(ModelKind::kCharges, c), c);
    const std::size_t n = r.equilibria.size();
    for (std::size_t k = 0; k < n; ++k)
      EXPECT_NEAR(r.equilibria[k].theta_rad, -r.equilibria[n - 1 - k].theta_rad, 1e-12);
  }
}

TEST(Equilibria, OppositeSignsGiveThreeRootsTwoStable) {  // claim 2
  for (Currents c : {Currents{-1, 1}, Currents{1, -1}}) {
    const EquilibriaResult r = Find(Make(ModelKind::kCharges, c), c);
    ASSERT_EQ(r.equilibria.size(), 3u);
    EXPECT_EQ(r.StableCount(), 2);
  }
}

TEST(Equilibria, BothCurrentsPositiveGiveFiveRoots) {  // claim 3
  for (Currents c : {Currents{1, 1}, Currents{1.5, 0.6}, Currents{2.5, 2.5}}) {
    const EquilibriaResult r = Find(Make(ModelKind::kCharges, c), c);
    ASSERT_EQ(r.equilibria.size(), 5u) << c.i1_a << "," << c.i2_a;
    const bool expected[] = {true, false, true, false, true};
    for (int k = 0; k < 5; ++k) EXPECT_EQ(r.equilibria[k].stable, expected[k]) << k;
    EXPECT_EQ(r.equilibria[2].label, "o");
  }
}

TEST(Equilibria, NoCurrentLeavesOnlyTheHangingPosition) {
  const EquilibriaResult r = Find(Make(ModelKind::kCharges, {0, 0}), {0, 0});
  ASSERT_EQ(r.equilibria.size(), 1u);
  EXPECT_NEAR(r.equilibria[0].theta_rad, 0.0, 1e-15);
  EXPECT_TRUE(r.equilibria[0].stable);
}

TEST(Equilibria, EigenvaluesMatchTheClosedFormOfTheTwoByTwoJacobian) {
  const Currents c{1, 1};
  const Pendulum p = Make(ModelKind::kCharges, c);
  const PendulumParameters& q = p.parameters();
  const double d = (q.beta_nm_s_per_rad + q.chi_s_per_rad * q.ms_nm) / q.j_kg_m2;  // Eq. (14)
  for (const Equilibrium& e : Find(p, c).equilibria) {
    const double k = p.StaticTorqueSlope(e.theta_rad, c) / q.j_kg_m2;
    const std::complex<double> root = std::sqrt(std::complex<double>(d * d + 4 * k, 0));
    const std::complex<double> l1 = (-d - root) / 2.0, l2 = (-d + root) / 2.0;
    const double scale = std::abs(l1) + std::abs(l2);
    EXPECT_NEAR(std::abs(e.eigenvalues[0] - (l1.real() <= l2.real() ? l1 : l2)) +
                    std::abs(e.eigenvalues[1] - (l1.real() <= l2.real() ? l2 : l1)),
                0.0, 1e-12 * scale)
        << e.theta_rad;
    EXPECT_EQ(e.stable, k < 0);  // trace < 0 always, so stable ⇔ det > 0 ⇔ F' < 0
  }
}

// An independent count: sign changes of F on a grid of two million points.
std::vector<double> BruteForceRoots(const Pendulum& p, Currents c) {
  std::vector<double> roots;
  const int n = 2000001;
  double prev_th = -std::numbers::pi, prev = p.StaticTorque(prev_th, c);
  for (int k = 1; k < n; ++k) {
    const double th = -std::numbers::pi + 2 * std::numbers::pi * k / (n - 1);
    const double f = p.StaticTorque(th, c);
    if ((prev < 0) != (f < 0)) roots.push_back(0.5 * (th + prev_th));
    prev = f, prev_th = th;
  }
  return roots;
}

TEST(Equilibria, RootsAgreeWithABruteForceScanForEveryModel) {
  for (ModelKind kind : {ModelKind::kCharges, ModelKind::kFitted, ModelKind::kApproximate}) {
    for (Currents c : {Currents{1, 1}, Currents{-1, 0.4}, Currents{0.3, -2}, Currents{2, 0.1}}) {
      const Pendulum p = Make(kind, c);
      const EquilibriaResult r = Find(p, c);
      const std::vector<double> brute = BruteForceRoots(p, c);
      ASSERT_EQ(r.equilibria.size(), brute.size())
          << ModelName(kind) << " " << c.i1_a << "," << c.i2_a;
      for (std::size_t k = 0; k < brute.size(); ++k) {
        EXPECT_NEAR(r.equilibria[k].theta_rad, brute[k], 3.2e-6);  // half the brute-force spacing
        EXPECT_LT(std::abs(r.equilibria[k].residual_nm), 1e-12);
      }
    }
  }
}

TEST(Equilibria, ACoarseGridFindsTheSameRootsBecauseCriticalPointsSeparateThem) {
  // 101 points: spacing 0.063 rad, wider than the 0.057-rad torque peak, yet every root is found
  // because F is monotone between consecutive critical points.
  for (double i2 = -2.5; i2 <= 2.5; i2 += 0.1) {
    const Currents c{1, i2};
    const Pendulum p = Make(ModelKind::kCharges, c);
    const EquilibriaResult fine = Find(p, c, 200001), coarse = Find(p, c, 101);
    ASSERT_EQ(fine.equilibria.size(), coarse.equilibria.size()) << "i2 = " << i2;
    for (std::size_t k = 0; k < fine.equilibria.size(); ++k)
      EXPECT_NEAR(fine.equilibria[k].theta_rad, coarse.equilibria[k].theta_rad, 1e-10);
  }
}

TEST(Equilibria, TwoRootsCloserThanTheGridSpacingAreBothFoundNearAFold) {
  // Find the saddle-node where the count drops from 5 to 3 as I2 decreases past ≈ 0.14 A (I1 = 1).
  const auto count = [&](double i2) {
    const Currents c{1, i2};
    return Find(Make(ModelKind::kCharges, c), c).equilibria.size();
  };
  double lo = 0.05, hi = 0.3;
  ASSERT_EQ(count(lo), 3u);
  ASSERT_EQ(count(hi), 5u);
  for (int k = 0; k < 40; ++k) (count(0.5 * (lo + hi)) == 5 ? hi : lo) = 0.5 * (lo + hi);
  const Currents c{1, hi};  // just past the fold: two roots very close together
  const EquilibriaResult r = Find(Make(ModelKind::kCharges, c), c, 1001);
  ASSERT_EQ(r.equilibria.size(), 5u);
  double closest = 1e9;
  for (std::size_t k = 0; k + 1 < r.equilibria.size(); ++k)
    closest = std::min(closest, r.equilibria[k + 1].theta_rad - r.equilibria[k].theta_rad);
  EXPECT_LT(closest, 2 * std::numbers::pi / 1000)
      << "the pair should be closer than the grid spacing";
}

TEST(Equilibria, InvalidOptionsAreReportedNotRun) {
  EquilibriaOptions o;
  o.grid_points = 2;
  const EquilibriaResult r = FindEquilibria(Make(ModelKind::kFitted, {1, 1}), {1, 1}, o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("grid_points"), std::string::npos);
}

TEST(ApproximateRoots, EqualCurrentsGiveAZeroMiddleRootAndMirrorOuterRoots) {
  const PendulumParameters p = ModelOneParameters();
  const ApproximateRoots r = ComputeApproximateRoots(p, {1, 1});
  EXPECT_DOUBLE_EQ(r.theta_rad[1], -p.alpha_rad);
  EXPECT_DOUBLE_EQ(r.theta_rad[3], p.alpha_rad);
  EXPECT_EQ(r.theta_rad[2], 0.0);
  EXPECT_NEAR(r.theta_rad[0], -r.theta_rad[4], 1e-15);
  for (bool e : r.expected) EXPECT_TRUE(e);
  const ApproximateRoots n = ComputeApproximateRoots(p, {-1, 1});
  EXPECT_EQ(n.expected, (std::array<bool, 5>{true, true, false, true, false}));
}

TEST(Potential, WellsAreTheStableEquilibriaAndEqualCurrentsAreSymmetric) {
  const struct {
    Currents c;
    int wells;
    const char* shape;
    bool symmetric;
  } cases[] = {{{-1, -1}, 2, "bistable", true},
               {{-1, 1}, 2, "bistable", false},
               {{1, -1}, 2, "bistable", false},
               {{1, 1}, 3, "tristable", true}};
  for (const auto& k : cases) {
    const Pendulum p = Make(ModelKind::kCharges, k.c);
    const PotentialResult r = ComputePotential(p, k.c, PotentialOptions{});
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.wells, k.wells);
    EXPECT_EQ(r.shape, k.shape);
    EXPECT_EQ(r.asymmetry < 1e-9, k.symmetric) << r.asymmetry;
    for (const PotentialExtremum& e : r.extrema) {
      const double left = p.Potential(e.theta_rad - 1e-4, k.c),
                   right = p.Potential(e.theta_rad + 1e-4, k.c);
      if (e.minimum) {
        EXPECT_LT(e.potential_j, std::min(left, right));
      } else {
        EXPECT_GT(e.potential_j, std::max(left, right));
      }
    }
    const Claim claim = EquilibriumCountClaim(FindEquilibria(p, k.c, {}), k.c, r.asymmetry);
    EXPECT_EQ(claim.verdict, "holds") << claim.ToJson().dump();
  }
}

TEST(Claims, AWeakSecondCoilBreaksTheThreeEquilibriaOfClaimOne) {
  // With I1 = −1 A and |I2| below ≈ 0.14 A only the well at coil 1 survives: claim 1 fails there.
  const Currents c{-1, -0.05};
  const EquilibriaResult r = Find(Make(ModelKind::kCharges, c), c);
  EXPECT_EQ(r.equilibria.size(), 1u);
  EXPECT_EQ(EquilibriumCountClaim(r, c, std::nullopt).verdict, "does not hold");
}

}  // namespace
}  // namespace magpend
