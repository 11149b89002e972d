#include "renderers/plot/ticks.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace magpend::plot {
namespace {

void ExpectNear(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << i;
}

TEST(Ticks, UnitRangeStepsByTwoTenths) {
  const TickSet t = ComputeTicks(Scale::kLinear, 0.0, 1.0, 6);
  ExpectNear(t.major, {0, 0.2, 0.4, 0.6, 0.8, 1.0});
  EXPECT_EQ(t.labels, (std::vector<std::string>{"0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
  EXPECT_EQ(t.minor.size(), 5u * 3u);  // step 0.2 → 4 minors per interval, 5 intervals
}

TEST(Ticks, SymmetricRangeIncludesZeroAndUsesTheTypographicMinus) {
  const TickSet t = ComputeTicks(Scale::kLinear, -2.5, 2.5, 6);
  ExpectNear(t.major, {-2, -1, 0, 1, 2});
  EXPECT_EQ(t.labels.front(), "\u22122");
  EXPECT_EQ(t.labels[2], "0");
}

TEST(Ticks, NiceStepsCoverTheRange) {
  for (double lo : {-7.3, 0.0, 0.001, 13.0, -1e6}) {
    for (double span : {1e-9, 0.37, 1.0, 42.0, 7e7}) {
      const double hi = lo + span;
      const TickSet t = ComputeTicks(Scale::kLinear, lo, hi, 6);
      ASSERT_GE(t.major.size(), 2u) << lo << " " << span;
      EXPECT_LE(t.major.size(), 11u);
      const double m = t.step / std::pow(10.0, std::floor(std::log10(t.step) + 1e-9));
      EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9) << m;
      for (double v : t.major) {
        EXPECT_GE(v, lo - 1e-9 * span);
        EXPECT_LE(v, hi + 1e-9 * span);
      }
      // The ticks span most of the range: no gap of more than one step at either end.
      EXPECT_LE(t.major.front() - lo, t.step * (1 + 1e-9));
      EXPECT_LE(hi - t.major.back(), t.step * (1 + 1e-9));
      EXPECT_EQ(t.labels.size(), t.major.size());
    }
  }
}

TEST(Ticks, TinyRangeGetsScientificLabelsThatDiffer) {
  const TickSet t = ComputeTicks(Scale::kLinear, 1e-7, 5e-7, 5);
  ASSERT_GE(t.major.size(), 3u);
  for (std::size_t i = 1; i < t.labels.size(); ++i) EXPECT_NE(t.labels[i], t.labels[i - 1]);
  EXPECT_NE(t.labels[1].find("10<sup>"), std::string::npos);
}

TEST(Ticks, HugeRangeGetsPowerOfTenLabels) {
  const TickSet t = ComputeTicks(Scale::kLinear, 0.0, 3e9, 4);
  ExpectNear(t.major, {0, 1e9, 2e9, 3e9});
  EXPECT_EQ(t.labels[1], "10<sup>9</sup>");
  EXPECT_EQ(t.labels[3], "3×10<sup>9</sup>");
}

TEST(Ticks, NegativeRangeCountsUpwards) {
  const TickSet t = ComputeTicks(Scale::kLinear, -50.0, -10.0, 5);
  ExpectNear(t.major, {-50, -40, -30, -20, -10});
  EXPECT_EQ(t.labels[0], "\u221250");
}

TEST(Ticks, LogDecadesHaveMinorsTwoToNine) {
  const TickSet t = ComputeTicks(Scale::kLog, 1e-3, 1e2, 8);
  ExpectNear(t.major, {1e-3, 1e-2, 1e-1, 1, 10, 100});
  EXPECT_EQ(t.labels[0], "10<sup>\u22123</sup>");
  EXPECT_EQ(t.labels[3], "1");
  EXPECT_EQ(t.labels[5], "10<sup>2</sup>");
  ASSERT_EQ(t.minor.size(), 5u * 8u);
  EXPECT_NEAR(t.minor[0], 2e-3, 1e-15);
  EXPECT_NEAR(t.minor[7], 9e-3, 1e-15);
  EXPECT_NEAR(t.minor.back(), 90.0, 1e-12);
}

TEST(Ticks, ManyDecadesAreThinnedToTheTarget) {
  const TickSet t = ComputeTicks(Scale::kLog, 1e-12, 1e12, 6);
  EXPECT_LE(t.major.size(), 7u);
  EXPECT_GE(t.major.size(), 4u);
}

TEST(Ticks, LessThanTwoDecadesFallsBackToLinearLabels) {
  const TickSet t = ComputeTicks(Scale::kLog, 2.0, 8.0, 5);
  ASSERT_GE(t.major.size(), 3u);
  for (double v : t.major) EXPECT_TRUE(v >= 2.0 && v <= 8.0);
}

TEST(Scales, LinearIsIdentityAndLogIsLog10) {
  EXPECT_EQ(ScaleForward(Scale::kLinear, -3.5), -3.5);
  EXPECT_DOUBLE_EQ(ScaleForward(Scale::kLog, 1000.0), 3.0);
  EXPECT_DOUBLE_EQ(ScaleInverse(Scale::kLog, -2.0), 0.01);
  EXPECT_TRUE(std::isnan(ScaleForward(Scale::kLog, 0.0)));
  EXPECT_TRUE(std::isnan(ScaleForward(Scale::kLog, -1.0)));
}

TEST(TickLabels, UseTheFewestDecimalsTheStepNeeds) {
  EXPECT_EQ(FormatLinearTick(0.5, 0.5), "0.5");
  EXPECT_EQ(FormatLinearTick(3.0, 1.0), "3");
  EXPECT_EQ(FormatLinearTick(0.05, 0.01), "0.05");
  EXPECT_EQ(FormatLinearTick(-1e-17, 0.1), "0");
}

}  // namespace
}  // namespace magpend::plot
