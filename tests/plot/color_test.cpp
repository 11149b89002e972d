#include "renderers/plot/color.hpp"

#include <gtest/gtest.h>

namespace magpend::plot {
namespace {

TEST(PeriodCode, ColoursMatchThePaper) {
  const CategoricalPalette& p = PeriodCodePalette();
  EXPECT_EQ(ToArgb32(p.At(PeriodCodeIndex(0))), 0xffffffffu);  // no oscillation: white
  EXPECT_EQ(ToArgb32(p.At(PeriodCodeIndex(1))), 0xff000000u);  // P1: black
  EXPECT_EQ(ToArgb32(p.At(PeriodCodeIndex(2))), 0xffff00ffu);  // P2: magenta
  EXPECT_EQ(ToArgb32(p.At(PeriodCodeIndex(3))), 0xffff0000u);  // P3: red
  EXPECT_EQ(ToArgb32(p.At(PeriodCodeIndex(4))), 0xff00ff00u);  // P4: green
  for (int k = 5; k <= 10; ++k) EXPECT_EQ(ToArgb32(p.At(PeriodCodeIndex(k))), 0xff00ffffu);  // cyan
  EXPECT_EQ(ToArgb32(p.At(PeriodCodeIndex(11))), 0xff0000ffu);  // P>10: blue
  EXPECT_EQ(ToArgb32(p.At(PeriodCodeIndex(-1))), 0xff0000ffu);  // chaos: blue
}

TEST(PeriodCode, FailedRunIsAGreyDistinctFromEveryPeriod) {
  const CategoricalPalette& p = PeriodCodePalette();
  const Rgba failed = p.At(static_cast<int>(PeriodCode::kFailed));
  EXPECT_EQ(failed.r, failed.g);
  EXPECT_EQ(failed.g, failed.b);
  for (int i = 0; i < static_cast<int>(PeriodCode::kFailed); ++i) EXPECT_NE(p.At(i), failed);
  EXPECT_EQ(p.colors.size(), p.names.size());
}

TEST(Viridis, EndsAndMiddleAreTheStandardTable) {
  EXPECT_EQ(ToArgb32(Viridis().At(0.0)), 0xff440154u);
  EXPECT_EQ(ToArgb32(Viridis().At(1.0)), 0xfffde725u);
  EXPECT_EQ(ToArgb32(Viridis().At(-3.0)), 0xff440154u);  // clamped
  const Rgba mid = Viridis().At(0.5);                    // between entries 127 and 128
  EXPECT_NEAR(mid.g, 0.5636, 2e-3);
}

TEST(Viridis, LightnessGrowsMonotonically) {
  double last = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const Rgba c = Viridis().At(i / 100.0);
    const double luma = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    EXPECT_GT(luma, last);
    last = luma;
  }
}

TEST(LineCycle, StartsWithOkabeItoBlueAndVariesDashWhenAsked) {
  EXPECT_EQ(ToArgb32(CycleStyle(0).color), 0xff0072b2u);
  EXPECT_EQ(CycleStyle(CycleSize()).color, CycleStyle(0).color);
  EXPECT_NE(CycleStyle(1, true).dash, CycleStyle(0, true).dash);
  EXPECT_NE(CycleStyle(1, true).marker, CycleStyle(0, true).marker);
  EXPECT_EQ(CycleStyle(1).dash, Dash::kSolid);
}

}  // namespace
}  // namespace magpend::plot
