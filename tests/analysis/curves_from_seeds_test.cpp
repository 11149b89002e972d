// Curves from seeds (core/analysis/bifurcation_curve): a curve's halves joined along it, the
// distance to a polyline in box units, the curve an event already lies on, the events that start
// curves and a curve's range, on constructed curves and branches.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/bifurcation_curve.hpp"

namespace magpend {
namespace {

CurvePoint At(double p1, double p2) {
  CurvePoint q;
  q.p = {p1, p2};
  return q;
}

BifurcationCurve Half(std::vector<CurvePoint> points, const std::string& end, long shots) {
  BifurcationCurve c;
  c.ok = true;
  c.points = std::move(points);
  c.end_reason = end;
  c.shots = shots;
  return c;
}

TEST(CurvesFromSeeds, TheHalvesOfACurveJoinAlongItWithTheStartOnce) {
  const BifurcationCurve down = Half({At(1, 1), At(0.9, 1.1), At(0.8, 1.2)}, "max points", 7);
  const BifurcationCurve up = Half({At(1, 1), At(1.1, 0.9)}, "parameter bound", 5);
  const FollowedCurve c = JoinCurve(down, up);
  ASSERT_EQ(c.points.size(), 4u);
  EXPECT_EQ(c.points[0].p[0], 0.8);
  EXPECT_EQ(c.points[2].p[0], 1.0);
  EXPECT_EQ(c.points[3].p[0], 1.1);
  EXPECT_EQ(c.end_first, "max points");
  EXPECT_EQ(c.end_last, "parameter bound");
  EXPECT_EQ(c.shots, 12);
  EXPECT_TRUE(c.message.empty());
  BifurcationCurve failed = up;
  failed.ok = false;
  failed.message = "the start did not converge";
  const FollowedCurve f = JoinCurve(down, failed);
  EXPECT_TRUE(f.points.empty());
  EXPECT_EQ(f.message, "the start did not converge");
  EXPECT_EQ(f.shots, 12);
}

TEST(CurvesFromSeeds, TheDistanceToACurveIsToItsNearestSegmentInBoxUnits) {
  const std::vector<CurvePoint> l = {At(0, 0), At(1, 0), At(1, 1)};
  EXPECT_NEAR(DistanceToCurve(l, 0.5, 0.2, 1, 1), 0.2, 1e-15);
  EXPECT_NEAR(DistanceToCurve(l, 2.0, 0.5, 1, 1), 1.0, 1e-15);
  EXPECT_NEAR(DistanceToCurve(l, -1.0, 0.0, 1, 1), 1.0, 1e-15);  // past the first end
  // p1 in units of 2: (1, 0.5) is the middle of the scaled second segment.
  EXPECT_NEAR(DistanceToCurve(l, 1.0, 0.5, 2, 1), 0.0, 1e-15);
  EXPECT_NEAR(DistanceToCurve({At(0, 0)}, 3, 4, 1, 1), 5.0, 1e-15);
  EXPECT_TRUE(std::isinf(DistanceToCurve({}, 0, 0, 1, 1)));
}

TEST(CurvesFromSeeds, AnEventLiesOnTheFirstCurveOfItsKindAndPeriodNearIt) {
  std::vector<FollowedCurve> curves(4);
  curves[0].kind = CurveKind::kPeriodDoubling;
  curves[1].kind = CurveKind::kFold;
  curves[2].kind = CurveKind::kFold;
  curves[2].period = 2;
  curves[3].kind = CurveKind::kFold;
  for (FollowedCurve& c : curves) c.points = {At(0, 0), At(1, 0)};
  EXPECT_EQ(CurveNear(curves, CurveKind::kFold, 1, 0.5, 0.001, 1, 1, 2e-3), 1);
  EXPECT_EQ(CurveNear(curves, CurveKind::kPeriodDoubling, 1, 0.5, 0.001, 1, 1, 2e-3), 0);
  EXPECT_EQ(CurveNear(curves, CurveKind::kFold, 2, 0.5, 0.0, 1, 1, 2e-3), 2);
  EXPECT_EQ(CurveNear(curves, CurveKind::kFold, 3, 0.5, 0.0, 1, 1, 2e-3), -1);
  EXPECT_EQ(CurveNear(curves, CurveKind::kFold, 1, 0.5, 0.003, 1, 1, 2e-3), -1);
  // 0.003 in a box of height 10 is 3e-4 box units.
  EXPECT_EQ(CurveNear(curves, CurveKind::kFold, 1, 0.5, 0.003, 1, 10, 2e-3), 1);
}

BranchEvent Event(const std::string& kind, double parameter, bool located, double residual) {
  BranchEvent e;
  e.kind = kind;
  e.parameter = parameter;
  e.located = located;
  e.orbit.residual = residual;
  return e;
}

TEST(CurvesFromSeeds, CurvesStartAtLocatedFoldsAndDoublingsOfSmallResidual) {
  ContinuationResult down, up;
  down.events = {Event("fold", 1, true, 1e-9), Event("neimark_sacker", 2, true, 1e-9),
                 Event("period_doubling", 3, false, 1e-9)};
  up.events = {Event("period_doubling", 4, true, 1e-2), Event("branch_point", 5, true, 0),
               Event("period_doubling", 6, true, 1e-4)};
  const CurveStartEvents s = CurveStarts({&down, &up}, 1e-3);
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.events[0].parameter, 1);
  EXPECT_EQ(s.events[1].parameter, 6);
  EXPECT_EQ(s.above_max_residual, 1);
}

TEST(CurvesFromSeeds, ACurvesRangeIsTheSpanOfEachParameter) {
  const auto r = CurveRange({At(2.5, 1.0), At(2.4, 1.1), At(2.6, 0.95), At(2.5, 1.05)});
  EXPECT_EQ(r[0][0], 2.4);
  EXPECT_EQ(r[0][1], 2.6);
  EXPECT_EQ(r[1][0], 0.95);
  EXPECT_EQ(r[1][1], 1.1);
  const auto none = CurveRange({});
  EXPECT_TRUE(std::isnan(none[0][0]) && std::isnan(none[1][1]));
}

// A 10 × 10 map (f = 1…10 Hz, Im = 0…9 A) of period 1 below Im = 4.5 A and class 11 above it,
// its cells in a shuffled order, and a straight curve (f, Im) = (1…10, Im).
MapGrid HalfMap() {
  std::vector<double> f, a, c;
  for (int k = 0; k < 100; ++k) {
    const int m = (k * 37) % 100;  // every cell once, not in grid order
    f.push_back(1.0 + m / 10);
    a.push_back(double(m % 10));
    c.push_back(m % 10 < 5 ? 1.0 : 11.0);
  }
  MapGrid g;
  std::string why;
  EXPECT_TRUE(GridOfCells(f, a, c, &g, &why)) << why;
  return g;
}

FollowedCurve StraightCurve(double amplitude_a) {
  FollowedCurve c;
  for (int i = 1; i <= 10; ++i) {
    CurvePoint q;
    q.p = {double(i), amplitude_a};
    c.points.push_back(q);
  }
  return c;
}

TEST(CurvesOnAMap, ACurveOnTheClassBoundarySeparatesAndExplainsEveryBoundary) {
  const MapGrid g = HalfMap();
  ASSERT_EQ(g.f.size(), 10u);
  EXPECT_EQ(g.At(3, 4), 1);
  EXPECT_EQ(g.At(3, 5), 11);
  const CurveMapComparison on = CompareCurvesWithMap(g, {StraightCurve(4.5)});
  ASSERT_EQ(on.per_curve.size(), 1u);
  EXPECT_EQ(on.samples, 18);  // 9 segments of 2 half-cell samples
  EXPECT_EQ(on.separating, on.samples);
  EXPECT_EQ(on.boundaries, 10);  // one between Im = 4 and 5 A at each frequency
  EXPECT_EQ(on.boundaries_near, 10);
  EXPECT_EQ(on.periodic_periodic, 0);
}

TEST(CurvesOnAMap, ACurveThreeCellsAwayNeitherSeparatesNorExplains) {
  const CurveMapComparison off = CompareCurvesWithMap(HalfMap(), {StraightCurve(7.5)});
  EXPECT_EQ(off.separating, 0);
  EXPECT_EQ(off.boundaries, 10);
  EXPECT_EQ(off.boundaries_near, 0);
}

TEST(CurvesOnAMap, CellsThatDoNotFillAGridAreRefused) {
  MapGrid g;
  std::string why;
  EXPECT_FALSE(GridOfCells({1, 2, 3}, {0, 0, 1}, {1, 1, 1}, &g, &why));
  EXPECT_EQ(why, "the period map does not fill a grid");
}

}  // namespace
}  // namespace magpend
