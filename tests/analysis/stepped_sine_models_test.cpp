// Stepped-sine readings against models (core/analysis/stepped_sine), on constructed readings,
// balance curves and maps whose answers are counted by hand: the ladder, a model's readings visit
// by visit, a balance's nearest stable root, a map's grid of rising and falling visits, and a
// simulated map's nearest cell, exactly and coarsened.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/stepped_sine.hpp"

namespace magpend {
namespace {

SineReading Read(bool ok, int code, double half_range_rad, double theta_m_rad) {
  SineReading r;
  r.ok = ok;
  r.period_code = code;
  r.half_range_rad = half_range_rad;
  r.theta_m_rad = theta_m_rad;
  return r;
}

TEST(SteppedSineModels, TheLadderIsTheFirstCountVisitsValuesSorted) {
  SteppedSineSetup st;
  st.from = 3.0;
  st.to = 1.0;
  st.count = 3;
  st.settle_s = 1.0;
  const std::vector<double> l = LadderValues(MakeSteppedSineProtocol(st));
  ASSERT_EQ(l.size(), 3u);
  EXPECT_NEAR(l[0], 1.0, 1e-12);
  EXPECT_NEAR(l[1], 2.0, 1e-12);
  EXPECT_NEAR(l[2], 3.0, 1e-12);
}

TEST(SteppedSineModels, AModelIsComparedOnTheVisitsBothRead) {
  const std::vector<SineReading> e = {Read(true, 1, 0.5, 0.0), Read(true, 2, 0.4, 0.2),
                                      Read(false, 1, 9, 9), Read(true, 11, 1.0, 0.3)};
  const std::vector<SineReading> m = {Read(true, 1, 0.6, 0.0), Read(true, 1, 0.4, 0.1),
                                      Read(true, 1, 0, 0), Read(false, 11, 1.0, 0.3)};
  const ReadingAgreement a = CompareReadings(e, m);
  EXPECT_EQ(a.compared, 2);
  EXPECT_EQ(a.same_class, 1);
  EXPECT_EQ(a.same_class_share, 0.5);
  EXPECT_NEAR(a.rms_half_range_difference_rad, std::sqrt(0.01 / 2), 1e-12);
  EXPECT_NEAR(a.rms_theta_m_difference_rad, std::sqrt(0.01 / 2), 1e-12);
  EXPECT_TRUE(std::isnan(CompareReadings({Read(false, 1, 0, 0)}, {Read(true, 1, 0, 0)})
                             .rms_half_range_difference_rad));
}

TEST(SteppedSineModels, ABalanceGivesItsStableRootNearestThetaMAtTheNearestAmplitude) {
  BalanceCurve c;
  // f/2 roots (kind 0) at 0.5, 0.6, 0.7 A; at 0.6 two stable (0.3, 0.5) and an unstable 0.45; a
  // row of another kind at 0.65 A is not on the grid.
  c.amplitude_a = {0.5, 0.6, 0.6, 0.6, 0.7, 0.65};
  c.kind = {0, 0, 0, 0, 0, 1};
  c.theta_m_rad = {0.2, 0.3, 0.5, 0.45, 0.6, 0.44};
  c.stable = {1, 1, 1, 0, 1, 1};
  EXPECT_DOUBLE_EQ(NearestStableRoot(c, 0.62, 0.42), 0.5);
  EXPECT_DOUBLE_EQ(NearestStableRoot(c, 0.58, 0.35), 0.3);
  EXPECT_TRUE(std::isnan(NearestStableRoot(c, 0.9, 0.4)));  // beyond half a spacing
  std::vector<SineReading> e = {Read(true, 2, 0, 0.48), Read(true, 2, 0, 0.1),
                                Read(false, 2, 0, 0.5), Read(true, 2, 0, 0.5)};
  e[0].visit.value = 0.62;  // root 0.5: within 10 %
  e[1].visit.value = 0.5;   // root 0.2: 0.1 off, beyond 0.02
  e[2].visit.value = 0.6;   // not read
  e[3].visit.value = 0.9;   // no root
  const BalanceAgreement b = CompareWithBalance(e, c);
  EXPECT_EQ(b.compared, 2);
  EXPECT_EQ(b.within_10_percent, 1);
  EXPECT_NEAR(b.rms_theta_m_difference_rad, std::sqrt((0.0004 + 0.01) / 2), 1e-12);
}

SineReading Visit(std::size_t level, std::size_t row, int direction, bool ok, int code,
                  double half_range_rad) {
  SineReading r = Read(ok, code, half_range_rad, 0.0);
  r.visit.level = level;
  r.visit.row = row;
  r.visit.direction = direction;
  return r;
}

TEST(SteppedSineModels, AMapsGridHoldsEachCellsRisingAndFallingVisitInIncreasingFrequency) {
  SteppedSineSetup st;
  st.from = 2.0;  // a falling ladder: level 0 is the higher frequency
  st.to = 1.0;
  st.count = 2;
  st.rows_a = {0.5, 1.0};
  const std::vector<SineReading> r = {Visit(0, 0, 1, true, 1, 0.3),  Visit(1, 0, 1, true, 1, 0.2),
                                      Visit(0, 0, -1, true, 2, 0.3), Visit(0, 1, 1, true, 1, 0.3),
                                      Visit(1, 1, 1, true, 3, 0.2),  Visit(0, 1, -1, false, 1, 0)};
  const SineMapGrid g = GridOfMap(r, st, 0.03);
  EXPECT_EQ(g.frequencies_hz, (std::vector<double>{1.0, 2.0}));
  // Cells f-major: (1 Hz, 0.5 A) (1 Hz, 1 A) (2 Hz, 0.5 A) (2 Hz, 1 A).
  EXPECT_EQ(g.up_codes, (std::vector<int>{1, 3, 1, 1}));
  EXPECT_EQ(g.down_codes, (std::vector<int>{1, 3, 2, -1}));  // the tops visited once
  EXPECT_EQ(g.up[0], g.down[0]);
  EXPECT_TRUE(std::isnan(g.down_half_range_rad[3]));
  EXPECT_EQ(g.differ, (std::vector<bool>{false, false, true, false}));
  EXPECT_EQ(g.cells_compared, 1);
  EXPECT_EQ(g.cells_that_differ, 1);
}

TEST(SteppedSineModels, ASimulatedMapIsReadAtItsNearestCellAndComparedExactlyAndCoarsened) {
  // Cells at f = 1, 2 Hz and Im = 0.5, 1 A; distances scaled by 2 Hz and 1 A.
  const SimulatedMapCells m =
      MakeSimulatedMapCells({1, 1, 2, 2}, {0.5, 1.0, 0.5, 1.0}, {0, 1, 4, 11});
  EXPECT_EQ(m.At(1.1, 0.6), 0);
  EXPECT_EQ(m.At(1.9, 0.9), 11);
  EXPECT_EQ(m.At(1.4, 1.0), 1);  // 0.2 from (1, 1) against 0.3 from (2, 1) in scaled units
  EXPECT_EQ(m.f_span, 2.0);
  EXPECT_EQ(m.a_span, 1.0);
  EXPECT_EQ(MakeSimulatedMapCells({}, {}, {}).At(1, 1), -1);
  EXPECT_EQ(CoarseClass(-1), -1);
  EXPECT_EQ(CoarseClass(0), 0);
  EXPECT_EQ(CoarseClass(1), 1);
  EXPECT_EQ(CoarseClass(2), 2);
  EXPECT_EQ(CoarseClass(10), 2);
  EXPECT_EQ(CoarseClass(11), 3);
  SineMapGrid g;
  g.frequencies_hz = {1, 2};
  g.amplitudes_a = {0.5, 1.0};
  g.up_codes = {0, 2, 6, -1};  // the last not read: left out
  g.down_codes = {0, 1, 2, -1};
  const MapAgreement a = CompareWithSimulatedMap(g, m);
  EXPECT_EQ(a.cells_compared, 3);
  EXPECT_EQ(a.same_rising, 1);    // (1 Hz, 0.5 A)
  EXPECT_EQ(a.same_falling, 2);   // and (1 Hz, 1 A)
  EXPECT_EQ(a.coarse_rising, 2);  // 6 and 4 are both periods 2–10
  EXPECT_EQ(a.coarse_falling, 3);
  EXPECT_EQ(a.coarse_either, 3);
  EXPECT_DOUBLE_EQ(a.Share(2), 2.0 / 3.0);
  EXPECT_TRUE(std::isnan(MapAgreement{}.Share(0)));
}

}  // namespace
}  // namespace magpend
