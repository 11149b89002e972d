// Basin entropy, the uncertainty exponent and the Wada test on grids whose answers are known.
#include "core/analysis/basin_structure.hpp"

#include <cmath>
#include <complex>
#include <random>

#include <gtest/gtest.h>

namespace magpend {
namespace {

// Labels of an n × n grid from f(x, y), x and y the cell centres in [lo, hi].
template <class F>
std::vector<int> Grid(int n, double lo, double hi, F f) {
  std::vector<int> labels(std::size_t(n) * n);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix)
      labels[std::size_t(iy) * n + ix] =
          f(lo + (hi - lo) * (ix + 0.5) / n, lo + (hi - lo) * (iy + 0.5) / n);
  return labels;
}

// Which root of z³ − 1 Newton's method reaches from z (0, 1, 2; 3 when it does not converge).
int NewtonRoot(std::complex<double> z) {
  for (int k = 0; k < 100; ++k) {
    if (std::abs(z) < 1e-12) return 3;
    z -= (z * z * z - 1.0) / (3.0 * z * z);
  }
  const double a = std::arg(z);
  return std::abs(z - 1.0) < 1e-6 ? 0 : (a > 0 ? 1 : 2);
}

TEST(BasinStructure, AStraightBoundaryIsSmoothWithExponentOne) {
  // Two halves split at x = 102 of 200 cells (inside a box of 5, so boxes straddle it).
  std::vector<int> labels(200 * 200);
  for (int iy = 0; iy < 200; ++iy)
    for (int ix = 0; ix < 200; ++ix) labels[std::size_t(iy) * 200 + ix] = ix < 102 ? 0 : 1;
  const BasinStructure s = StructureOfBasins(labels, 200, 200);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_EQ(s.basins, 2);
  // Each boundary box holds 2 and 3 columns of 5: −(0.4 ln 0.4 + 0.6 ln 0.6).
  EXPECT_NEAR(s.boundary_entropy, -(0.4 * std::log(0.4) + 0.6 * std::log(0.6)), 1e-12);
  EXPECT_LT(s.boundary_entropy, std::log(2.0));
  EXPECT_FALSE(s.fractal_by_log2);
  EXPECT_EQ(s.boundary_boxes, 40);
  // f(ε) = 2ε / 200 exactly: α = 1, a dimension of 1.
  EXPECT_NEAR(s.uncertain[2], 6.0 / 200, 1e-12);
  EXPECT_NEAR(s.alpha, 1.0, 1e-9);
  EXPECT_NEAR(s.dimension, 1.0, 1e-9);
  EXPECT_LT(s.alpha_lo, 1.0 + 1e-9);
  EXPECT_GT(s.alpha_hi, 1.0 - 1e-9);
  EXPECT_FALSE(s.wada);
}

TEST(BasinStructure, RandomLabelsHaveTheEntropyOfTheirCount) {
  std::mt19937 gen(7);
  std::vector<int> labels(300 * 300);
  for (int& l : labels) l = static_cast<int>(gen() % 3);
  const BasinStructure s = StructureOfBasins(labels, 300, 300);
  ASSERT_TRUE(s.ok);
  // A box of 25 cells estimates ln 3 with the plug-in bias −(N − 1)/(2n) = −2/50.
  EXPECT_NEAR(s.entropy, std::log(3.0) - 2.0 / 50, 0.01);
  EXPECT_TRUE(s.fractal_by_log2);
  EXPECT_NEAR(s.alpha, 0.0, 0.01);  // every cell is uncertain at every ε
  EXPECT_TRUE(s.wada);              // every boundary cell touches all three
}

TEST(BasinStructure, ThreeStripesAreNotWada) {
  const auto labels = Grid(240, 0, 3, [](double x, double) { return static_cast<int>(x); });
  const BasinStructure s = StructureOfBasins(labels, 240, 240);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.basins, 3);
  EXPECT_NEAR(s.alpha, 1.0, 1e-9);
  // Basin 0 against the rest has no boundary between 1 and 2, 80 cells away.
  EXPECT_GT(s.wada_distance, 70);
  EXPECT_FALSE(s.wada);
}

TEST(BasinStructure, NewtonsBasinsOfZCubedMinusOneAreWadaWithAFractalBoundary) {
  // The three basins of Newton's method for z³ − 1 have the Wada property; the Julia set that
  // bounds them has a box-counting dimension of about 1.42.
  const auto labels = Grid(400, -2, 2, [](double x, double y) { return NewtonRoot({x, y}); });
  const BasinStructure s = StructureOfBasins(labels, 400, 400);
  ASSERT_TRUE(s.ok);
  EXPECT_GE(s.basins, 3);
  EXPECT_TRUE(s.fractal_by_log2) << s.boundary_entropy;
  EXPECT_GT(s.dimension, 1.25) << s.alpha;
  EXPECT_LT(s.dimension, 1.6) << s.alpha;
  EXPECT_TRUE(s.wada) << s.wada_distance;
}

TEST(BasinStructure, OneBasinOrATinyGridIsNotComputedWithAReason) {
  EXPECT_FALSE(StructureOfBasins(std::vector<int>(400, 1), 20, 20).ok);
  EXPECT_NE(StructureOfBasins(std::vector<int>(400, 1), 20, 20).message.find("one basin"),
            std::string::npos);
  EXPECT_FALSE(StructureOfBasins(std::vector<int>(16, 1), 4, 4).ok);
}

}  // namespace
}  // namespace magpend
