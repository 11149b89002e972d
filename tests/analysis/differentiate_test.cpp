// Savitzky–Golay derivatives: exact on polynomials, and better than a difference quotient on a
// quantised encoder signal.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis/differentiate.hpp"

namespace magpend {
namespace {

TEST(SavitzkyGolay, DifferentiatesACubicExactlyEverywhere) {
  const double dt = 1e-3;
  std::vector<double> y;
  for (int k = 0; k < 60; ++k) {
    const double t = k * dt;
    y.push_back(0.3 - 2 * t + 5 * t * t - 40 * t * t * t);
  }
  const auto d = SavitzkyGolayDerivative(y, dt, 6, 3);
  for (int k = 0; k < 60; ++k) {
    const double t = k * dt;
    EXPECT_NEAR(d[k], -2 + 10 * t - 120 * t * t, 1e-8) << k;  // ends included
  }
}

TEST(SavitzkyGolay, BeatsTheDifferenceQuotientOnQuantisedData) {
  // A 4000-count encoder (1.571e-3 rad per count) at 1 kHz on θ = 0.5 sin(2π 1.7 t).
  const double dt = 1e-3, q = 2 * std::numbers::pi / 4000, w = 2 * std::numbers::pi * 1.7;
  std::vector<double> y, truth;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * dt;
    y.push_back(q * std::round(0.5 * std::sin(w * t) / q));
    truth.push_back(0.5 * w * std::cos(w * t));
  }
  const auto sg = SavitzkyGolayDerivative(y, dt, 15, 3);
  double e_sg = 0, e_fd = 0;
  for (int k = 1; k + 1 < 2000; ++k) {
    e_sg += std::pow(sg[k] - truth[k], 2);
    e_fd += std::pow((y[k + 1] - y[k - 1]) / (2 * dt) - truth[k], 2);
  }
  e_sg = std::sqrt(e_sg / 1998), e_fd = std::sqrt(e_fd / 1998);
  EXPECT_LT(e_sg, 0.1 * e_fd) << e_sg << " vs " << e_fd;
  EXPECT_LT(e_sg, 0.03);  // rad/s, against a 5.3 rad/s amplitude (0.6 %)
}

TEST(SavitzkyGolay, SmoothingKeepsAQuadraticAndQuietsNoise) {
  std::vector<double> y, noisy;
  for (int k = 0; k < 400; ++k) {
    const double t = k * 1e-3;
    y.push_back(1 - 3 * t + 7 * t * t);
    noisy.push_back(y.back() + ((k * 7919) % 13 - 6) * 1e-3);  // ±6e-3 deterministic noise
  }
  const auto s = SavitzkyGolaySmooth(y, 12, 2);
  for (std::size_t k = 0; k < y.size(); ++k) EXPECT_NEAR(s[k], y[k], 1e-10) << k;  // ends too
  const auto n = SavitzkyGolaySmooth(noisy, 12, 2);
  double e_raw = 0, e_smooth = 0;
  for (std::size_t k = 12; k + 12 < y.size(); ++k) {
    e_raw += std::pow(noisy[k] - y[k], 2);
    e_smooth += std::pow(n[k] - y[k], 2);
  }
  EXPECT_LT(e_smooth, 0.25 * e_raw);
}

TEST(SavitzkyGolay, RejectsImpossibleWindows) {
  const std::vector<double> y(10, 0.0);
  EXPECT_THROW(SavitzkyGolayDerivative(y, 1e-3, 5, 2), std::invalid_argument);  // 11 > 10
  EXPECT_THROW(SavitzkyGolayDerivative(y, 1e-3, 2, 5), std::invalid_argument);  // order >= 5
  EXPECT_THROW(SavitzkyGolayDerivative(y, 0.0, 2, 2), std::invalid_argument);
}

}  // namespace
}  // namespace magpend
