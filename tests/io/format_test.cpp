// The number formats of figures and the report.
#include "core/io/format.hpp"

#include <gtest/gtest.h>

namespace magpend {
namespace {

TEST(DisplayNumber, TrueMinusAndNoNegativeZero) {
  EXPECT_EQ(DisplayNumber(-0.5, 3), "\u22120.5");
  EXPECT_EQ(DisplayNumber(0.758, 3), "0.758");
  // A stable equilibrium at θ = −1e-17 rad, rounded to 3 decimals for a legend, is −0.0.
  EXPECT_EQ(DisplayNumber(-0.0), "0");
  EXPECT_EQ(DisplayNumber(-1e-17 * 1000 / 1000), "\u22121e-17");
  EXPECT_EQ(FormatNumber(-0.0), "-0");  // the machine format keeps the sign
}

}  // namespace
}  // namespace magpend
