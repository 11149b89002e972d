// The basin of an equilibrium (core/analysis/basins): the label a stable equilibrium's cells carry
// and its share of the grid, on a constructed result.
#include <cmath>

#include <gtest/gtest.h>

#include "core/analysis/basins.hpp"

namespace magpend {
namespace {

TEST(Basins, AnEquilibriumsBasinIsTheLabelPointingAtItAndThatLabelsShare) {
  BasinResult b;
  b.equilibria.equilibria.resize(3);  // stable, unstable, stable
  b.stable = {2, 0};                  // label 0 is equilibrium 2, label 1 equilibrium 0
  b.fractions = {0.3, 0.6};
  EXPECT_EQ(BasinOf(b, 2).label, 0);
  EXPECT_EQ(BasinOf(b, 2).fraction, 0.3);
  EXPECT_EQ(BasinOf(b, 0).label, 1);
  EXPECT_EQ(BasinOf(b, 0).fraction, 0.6);
  EXPECT_EQ(BasinOf(b, 1).label, -1);
  EXPECT_TRUE(std::isnan(BasinOf(b, 1).fraction));
}

}  // namespace
}  // namespace magpend
