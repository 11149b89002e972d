// What a continuation run reports of its branches, on constructed branches and diagrams: the
// starting orbit, the runs down and up joined in arclength order, the range covered, the
// brute-force diagram's period doublings and the continuation's doublings matched against them;
// and the orbits of a search counted per period, and the orbit nearest a strobe point.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/periodic_orbit.hpp"

namespace magpend {
namespace {

PeriodicOrbit Orbit(bool stable, int period = 1) {
  PeriodicOrbit o;
  o.ok = true;
  o.stable = stable;
  o.period = period;
  return o;
}

BranchPoint Point(double parameter, bool stable) {
  BranchPoint b;
  b.parameter = parameter;
  b.orbit = Orbit(stable);
  return b;
}

BranchEvent Event(const std::string& kind, double parameter, int period = 1) {
  BranchEvent e;
  e.kind = kind;
  e.parameter = parameter;
  e.orbit = Orbit(false, period);
  return e;
}

TEST(ContinuedBranch, TheStartingOrbitIsTheFirstStableOneElseTheFirst) {
  const std::vector<PeriodicOrbit> mixed = {Orbit(false, 3), Orbit(true, 1), Orbit(true, 2)};
  ASSERT_NE(StartingOrbit(mixed), nullptr);
  EXPECT_EQ(StartingOrbit(mixed), &mixed[1]);
  const std::vector<PeriodicOrbit> unstable = {Orbit(false, 3), Orbit(false, 1)};
  EXPECT_EQ(StartingOrbit(unstable), &unstable[0]);
  EXPECT_EQ(StartingOrbit({}), nullptr);
}

TEST(ContinuedBranch, TheRunsDownAndUpJoinInIncreasingArclengthWithTheStartOnce) {
  ContinuationResult down, up;
  down.points = {Point(0.0, true), Point(-1.0, true), Point(-2.0, false)};
  down.events = {Event("fold", -0.5), Event("period_doubling", -1.5)};
  up.points = {Point(0.0, true), Point(1.0, false), Point(2.0, false)};
  up.events = {Event("branch_point", 0.5)};
  const JoinedBranch b = JoinBranches(down, up);
  std::vector<double> p;
  for (const BranchPoint* x : b.points) p.push_back(x->parameter);
  EXPECT_EQ(p, (std::vector<double>{-2.0, -1.0, 0.0, 1.0, 2.0}));
  EXPECT_EQ(b.points[2], &up.points[0]);
  ASSERT_EQ(b.events.size(), 3u);
  EXPECT_EQ(b.events[0]->kind, "period_doubling");
  EXPECT_EQ(b.events[1]->kind, "fold");
  EXPECT_EQ(b.events[2]->kind, "branch_point");
  // Up alone (one direction): its points and events as they are.
  const JoinedBranch u = JoinBranches(ContinuationResult{}, up);
  EXPECT_EQ(u.points.size(), 3u);
  EXPECT_EQ(u.events.size(), 1u);
}

TEST(ContinuedBranch, CoverageIsTheRangeOfTheParameterAndTheStablePointsCount) {
  const std::vector<BranchPoint> fold = {Point(0.2, true), Point(0.5, true), Point(0.7, false),
                                         Point(0.4, false), Point(0.9, true)};
  const BranchCoverage c = CoverageOf(fold);
  EXPECT_EQ(c.stable_points, 3);
  EXPECT_EQ(c.from, 0.2);
  EXPECT_EQ(c.to, 0.9);
  const BranchCoverage none = CoverageOf(std::vector<BranchPoint>{});
  EXPECT_EQ(none.stable_points, 0);
  EXPECT_TRUE(std::isnan(none.from));
  EXPECT_TRUE(std::isnan(none.to));
}

TEST(ContinuedBranch, TheDiagramsDoublingsAreTheMidpointsWhereThePeriodCodeDoublesOnOneBranch) {
  // Fixed branch: 1 → 2 between 0.1 and 0.2, 2 → 4 between 0.2 and 0.3; the rows change branch
  // between 0.3 and 0.3 (no doubling across); up branch: 4 → 2 (a period-2 doubling seen from
  // above) between 0.3 and 0.4, 2 → 11 (chaos) never a doubling, 6 → 12 beyond the codes.
  const std::vector<double> branch = {0, 0, 0, 0, 1, 1, 1, 2, 2};
  const std::vector<double> value = {0.0, 0.1, 0.2, 0.3, 0.3, 0.4, 0.5, 0.6, 0.7};
  const std::vector<double> code = {1, 1, 2, 4, 4, 2, 11, 6, 12};
  const DiagramDoublings d = DoublingsOfDiagram(branch, value, code);
  EXPECT_DOUBLE_EQ(d.sweep_step, 0.1);
  ASSERT_EQ(d.doublings.size(), 3u);
  EXPECT_DOUBLE_EQ(d.doublings[0].value, 0.15);
  EXPECT_EQ(d.doublings[0].from_period, 1);
  EXPECT_EQ(d.doublings[0].branch, "fixed");
  EXPECT_DOUBLE_EQ(d.doublings[1].value, 0.25);
  EXPECT_EQ(d.doublings[1].from_period, 2);
  EXPECT_DOUBLE_EQ(d.doublings[2].value, 0.35);
  EXPECT_EQ(d.doublings[2].from_period, 2);
  EXPECT_EQ(d.doublings[2].branch, "up");
  EXPECT_TRUE(std::isnan(DoublingsOfDiagram({0, 1}, {0.0, 0.1}, {1, 2}).sweep_step));
}

TEST(ContinuedBranch, EachDoublingMeetsTheNearestDiagramDoublingOfItsPeriodOnce) {
  DiagramDoublings d;
  d.sweep_step = 0.1;
  d.doublings = {{0.15, 1, "fixed"}, {0.25, 2, "fixed"}, {0.35, 2, "up"}};
  const BranchEvent pd1 = Event("period_doubling", 0.16, 1);
  const BranchEvent pd1_again = Event("period_doubling", 0.16 + 1e-7, 1);
  const BranchEvent fold = Event("fold", 0.15, 1);
  const BranchEvent pd2_near_up = Event("period_doubling", 0.33, 2);
  const BranchEvent pd2_far = Event("period_doubling", 0.10, 2);
  const BranchEvent pd8 = Event("period_doubling", 0.5, 8);
  const std::vector<std::pair<int, const BranchEvent*>> events = {
      {0, &pd1},         {0, &pd1_again}, {0, &fold}, {1, &pd1},
      {1, &pd2_near_up}, {2, &pd2_far},   {2, &pd8}};
  const DoublingComparison c = CompareDoublings(events, d);
  // pd1_again is pd1 met twice on branch 0 (skipped); pd1 on branch 1 counts again.
  ASSERT_EQ(c.matches.size(), 5u);
  EXPECT_EQ(c.compared, 4);
  EXPECT_EQ(c.within_step, 3);
  EXPECT_EQ(c.matches[0].branch, 0);
  EXPECT_DOUBLE_EQ(c.matches[0].brute_force, 0.15);
  EXPECT_NEAR(c.matches[0].difference, 0.01, 1e-15);
  EXPECT_TRUE(c.matches[0].within_step);
  EXPECT_EQ(c.matches[1].branch, 1);
  EXPECT_EQ(c.matches[2].brute_force_branch, "up");
  EXPECT_NEAR(c.matches[2].difference, -0.02, 1e-15);
  EXPECT_DOUBLE_EQ(c.matches[3].brute_force, 0.25);
  EXPECT_FALSE(c.matches[3].within_step);
  EXPECT_FALSE(c.matches[4].matched);
  EXPECT_EQ(c.matches[4].period, 8);
}

TEST(OrbitSearch, OrbitsAndGuessesAreCountedPerPeriodWithTheirMultipliersRange) {
  OrbitSearchResult r;
  const auto orbit = [](int period, bool stable, double mu, double residual) {
    PeriodicOrbit o = Orbit(stable, period);
    o.multipliers = {{mu, 0.0}, {0.1, 0.0}};
    o.residual = residual;
    return o;
  };
  r.orbits = {orbit(1, true, 0.5, 1e-9), orbit(3, false, 20.0, 1e-8), orbit(1, false, 3.0, 1e-7)};
  for (int n : {1, 1, 2, 3, 3, 3}) {
    OrbitGuess g;
    g.period = n;
    r.guesses.push_back(g);
  }
  const std::vector<OrbitsOfPeriod> p = OrbitsPerPeriod(r, 3);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].guesses, 2);
  EXPECT_EQ(p[0].orbits, 2);
  EXPECT_EQ(p[0].unstable, 1);
  EXPECT_EQ(p[0].min_abs_multiplier, 0.5);
  EXPECT_EQ(p[0].max_abs_multiplier, 3.0);
  EXPECT_EQ(p[0].max_residual, 1e-7);
  EXPECT_EQ(p[1].guesses, 1);
  EXPECT_EQ(p[1].orbits, 0);
  EXPECT_TRUE(std::isnan(p[1].min_abs_multiplier) && std::isnan(p[1].max_abs_multiplier));
  EXPECT_EQ(p[1].max_residual, 0.0);
  EXPECT_EQ(p[2].guesses, 3);
  EXPECT_EQ(p[2].unstable, 1);
  EXPECT_EQ(p[2].max_abs_multiplier, 20.0);
}

TEST(OrbitSearch, TheNearestOrbitHasTheStrobePointClosestToThePointTheFirstOfEquals) {
  std::vector<PeriodicOrbit> o(3);
  o[0].strobe = {{0.0, 0.0}, {1.0, 1.0}};
  o[1].strobe = {{0.5, 0.5}};
  o[2].strobe = {{0.5, 0.5}};
  const NearestOrbit a = OrbitNearest(o, {0.6, 0.6});
  EXPECT_EQ(a.orbit, &o[1]);
  EXPECT_NEAR(a.distance, std::sqrt(0.02), 1e-15);
  const NearestOrbit b = OrbitNearest(o, {0.0, 0.1});
  EXPECT_EQ(b.orbit, &o[0]);
  EXPECT_NEAR(b.distance, 0.1, 1e-15);
  EXPECT_EQ(OrbitNearest({}, {0.0, 0.0}).orbit, nullptr);
  EXPECT_EQ(OrbitNearest(std::vector<PeriodicOrbit>(2), {0.0, 0.0}).orbit, nullptr);
}

// A branch θm = 0.1·Im, stable for Im in [0, 1] and unstable on [1, 2], and a second branch
// θm = 0.5 stable on [0.4, 0.6]: simulations are compared with the nearest stable stretch.
TEST(BranchSimulations, AreComparedWithTheNearestStableStretchAtTheirCurrent) {
  const BranchStretches b{.parameter = {0, 0.5, 1, 1.5, 2, 0.4, 0.6},
                          .value = {0, 0.05, 0.1, 0.15, 0.2, 0.5, 0.5},
                          .stable = {1, 1, 1, 0, 0, 1, 1},
                          .branch = {0, 0, 0, 0, 0, 1, 1}};
  const BranchSimulationCheck c = CompareSimulationsWithBranch(
      {0.25, 0.5, 0.5, 1.5, 3.0, 0.7}, {0.03, 0.45, std::nan(""), 0.15, 0.3, 0.2}, b, 0.01);
  // 0.25 A: on branch 0 (0.025, off by 0.005); 0.5 A: branch 1's 0.5 is nearer than 0.05 (off by
  // 0.05); NaN, 1.5 A (unstable only) and 3 A (no branch) are skipped; 0.7 A: 0.07, off by 0.13.
  ASSERT_EQ(c.values.size(), 3u);
  EXPECT_NEAR(c.values[0].branch, 0.025, 1e-12);
  EXPECT_NEAR(c.values[1].branch, 0.5, 1e-12);
  EXPECT_NEAR(c.values[2].branch, 0.07, 1e-12);
  EXPECT_EQ(c.on_branch, 1);
  EXPECT_NEAR(c.largest_difference_on_branch_rad, 0.005, 1e-12);
  EXPECT_EQ(c.tolerance_rad, 0.01);
}

}  // namespace
}  // namespace magpend
