// Reading a brute-force diagram (core/analysis/bifurcation, periodic_orbit): the fixed-IC and
// continued branches compared, the classes counted with the exponents that agree, and the class
// checks by shooting (which values are shot, the confirmations tallied, the classes after), on
// constructed diagrams whose answers are counted by hand.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/bifurcation.hpp"
#include "core/analysis/periodic_orbit.hpp"

namespace magpend {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

BifurcationPoint Pt(int code, double lambda_per_s, bool ok = true, double amplitude_rad = 1.0) {
  BifurcationPoint q;
  q.ok = ok;
  q.period_code = code;
  q.lyapunov_per_s = lambda_per_s;
  q.amplitude_rad = amplitude_rad;
  return q;
}

TEST(DiagramReading, FixedAndContinuedBranchesDifferInClassOrInAmplitudeBeyondFivePercent) {
  BifurcationBranch fixed{"fixed",
                          {Pt(1, kNaN, true, 1.0), Pt(1, kNaN, true, 1.0), Pt(2, kNaN, true, 0.5),
                           Pt(1, kNaN, false, 1.0)}};
  // 0.04 is within 5 % of 1.04 + 1e-3 (0.053), 0.06 is not (0.054); the third differs in class;
  // the fourth did not run on the fixed branch.
  BifurcationBranch up{"up",
                       {Pt(1, kNaN, true, 1.04), Pt(1, kNaN, true, 1.06), Pt(1, kNaN, true, 0.5),
                        Pt(3, kNaN, true, 9.0)}};
  const BranchDifference d = CompareFixedAndContinued(fixed, up);
  EXPECT_EQ(d.compared, 3);
  EXPECT_EQ(d.differ, 2);
}

TEST(DiagramReading, ClassesAreCountedPerBranchAndExponentsAgreeingOverAll) {
  BifurcationResult r;
  r.branches = {
      {"fixed",
       {Pt(1, -1.0), Pt(11, 0.5), Pt(1, 0.5), Pt(2, -1.0, false), Pt(-1, 0.5), Pt(0, kNaN)}},
      {"up", {Pt(11, -1.0), Pt(11, 0.5)}}};
  const BranchClassCounts c = CountClasses(r);
  ASSERT_EQ(c.period_code_counts.size(), 2u);
  EXPECT_EQ(c.period_code_counts[0][0], 1);
  EXPECT_EQ(c.period_code_counts[0][1], 2);
  EXPECT_EQ(c.period_code_counts[0][2], 0);  // not ok
  EXPECT_EQ(c.period_code_counts[0][11], 1);
  EXPECT_EQ(c.period_code_counts[1][11], 2);
  // With an exponent: 4 on fixed (the failed one and the NaN left out), 2 on up; agreeing: 1 ≤ 10
  // below +0.02, 11 above −0.02, and code −1 (nothing to compare).
  EXPECT_EQ(c.lyapunov_compared, 6);
  EXPECT_EQ(c.lyapunov_agree, 4);
}

TEST(DiagramReading, ClassChecksShootTheDisagreeingValuesAndConfirmTheRobustPeriodicOnes) {
  BifurcationResult r;
  r.branches = {{"fixed",
                 {Pt(1, -1.0), Pt(1, 1.0), Pt(0, 1.0), Pt(11, -1.0), Pt(1, 1.0, false), Pt(11, 1.0),
                  Pt(2, kNaN)}},
                {"up", {Pt(3, -1.0), Pt(2, 1.0)}}};
  const ClassCheckSelection s = SelectClassChecks(r, 2);
  ASSERT_EQ(s.candidates.size(), 2u);
  EXPECT_EQ(s.candidates[0].point, 1u);
  EXPECT_EQ(s.candidates[1].point, 3u);
  EXPECT_EQ(s.disagreeing, 3);  // the up branch's second value beyond the cap
  EXPECT_EQ(s.unstable_rest, 1);
  ASSERT_EQ(s.robust.size(), 2u);
  EXPECT_EQ(s.robust[0].point, 0u);
  EXPECT_EQ(s.robust[1].point, 6u);  // no exponent: nothing disagrees
  EXPECT_EQ(s.robust_periodic, 3);
}

ClassCheck Check(bool converged, bool stable, int code, int orbit_period, double mu) {
  ClassCheck c;
  c.converged = converged;
  c.stable = stable;
  c.code = code;
  c.orbit_period = orbit_period;
  c.max_multiplier = mu;
  return c;
}

TEST(DiagramReading, ConfirmationsCountStableUnstableAndShorterOrbits) {
  const ConfirmationTally t =
      TallyConfirmations({Check(false, false, 2, 0, 0.0), Check(true, false, 2, 2, 3.0),
                          Check(true, true, 2, 1, 0.5), Check(true, true, 2, 2, 0.7)});
  EXPECT_EQ(t.not_converged, 1);
  EXPECT_EQ(t.unstable, 1);
  EXPECT_EQ(t.stable, 2);
  EXPECT_EQ(t.shorter_period, 1);
  EXPECT_EQ(t.largest_multiplier, 0.7);  // of the stable ones only
}

TEST(DiagramReading, ChecksReplaceTheClassesAndCountWhatChanged) {
  BifurcationResult r;
  r.branches = {{"fixed", {Pt(1, 1.0), Pt(11, -1.0), Pt(3, 1.0)}}};
  std::vector<ClassCheck> checks = {Check(true, false, 1, 1, 2.0), Check(true, true, 11, 2, 0.5),
                                    Check(true, true, 3, 3, 0.9)};
  checks[0].refined_code = 11;
  checks[0].outcome = "periodic orbit unstable";
  checks[1].refined_code = 2;
  checks[1].outcome = "settles on period 2";
  checks[2].refined_code = 3;
  checks[2].outcome = "confirmed";
  const RefinedDiagram d = ApplyClassChecks(r, {{0, 0}, {0, 1}, {0, 2}}, checks);
  EXPECT_EQ(d.changed, 2);
  // Stable and λ₁ still disagreeing: the third (class 3 at λ₁ = +1); the second agrees now.
  EXPECT_EQ(d.stable_orbit, 1);
  EXPECT_EQ(d.outcomes.at("periodic orbit unstable"), 1);
  EXPECT_EQ(d.outcomes.at("settles on a stable orbit"), 1);
  EXPECT_EQ(d.outcomes.at("confirmed"), 1);
  EXPECT_EQ(d.diagram.branches[0].points[0].period_code, 11);
  EXPECT_EQ(d.diagram.branches[0].points[1].period_code, 2);
  EXPECT_EQ(r.branches[0].points[1].period_code, 11);  // the input stays
}

}  // namespace
}  // namespace magpend
