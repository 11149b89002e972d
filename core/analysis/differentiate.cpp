#include "core/analysis/differentiate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace magpend {

namespace {

// The value (derivative 0) or the slope (derivative 1) of the window's polynomial at every sample.
std::vector<double> SavitzkyGolay(const std::vector<double>& y, double dt, int half_window,
                                  int order, int derivative) {
  const int m = half_window, width = 2 * half_window + 1;
  if (m < 1 || order < derivative || order >= width || !(dt > 0))
    throw std::invalid_argument("Savitzky-Golay: need half_window >= 1, " +
                                std::to_string(derivative) + " <= order < " +
                                std::to_string(width) + " and dt > 0");
  if (static_cast<int>(y.size()) < width)
    throw std::invalid_argument("Savitzky-Golay: " + std::to_string(y.size()) +
                                " samples are fewer than the window of " + std::to_string(width));
  // Vandermonde matrix of the window's offsets −m..m (scaled by m for conditioning).
  Eigen::MatrixXd v(width, order + 1);
  for (int j = 0; j < width; ++j)
    for (int i = 0; i <= order; ++i) v(j, i) = std::pow(static_cast<double>(j - m) / m, i);
  const Eigen::MatrixXd pinv = v.completeOrthogonalDecomposition().pseudoInverse();
  // Weights at offset r: the value Σ_i (r/m)^i pinv(i, ·), or the slope Σ_i i (r/m)^{i−1}/m ….
  const auto weights = [&](int r) {
    Eigen::RowVectorXd d = Eigen::RowVectorXd::Zero(order + 1);
    const double u = static_cast<double>(r) / m;
    for (int i = derivative; i <= order; ++i)
      d(i) = derivative == 0 ? std::pow(u, i) : i * std::pow(u, i - 1) / m;
    return Eigen::RowVectorXd(d * pinv);
  };
  const double scale = derivative == 0 ? 1.0 : 1.0 / dt;
  const int n = static_cast<int>(y.size());
  std::vector<double> out(y.size());
  const Eigen::RowVectorXd centre = weights(0);
  for (int k = 0; k < n; ++k) {
    // The window starts at s; the sample sits at offset r from its centre.
    const int s = std::clamp(k - m, 0, n - width);
    const int r = k - (s + m);
    const Eigen::RowVectorXd w = r == 0 ? centre : weights(r);
    double acc = 0.0;
    for (int j = 0; j < width; ++j) acc += w(j) * y[static_cast<std::size_t>(s + j)];
    out[static_cast<std::size_t>(k)] = acc * scale;
  }
  return out;
}

}  // namespace

std::vector<double> SavitzkyGolayDerivative(const std::vector<double>& y, double dt,
                                            int half_window, int order) {
  if (order < 1) throw std::invalid_argument("Savitzky-Golay derivative: need order >= 1");
  return SavitzkyGolay(y, dt, half_window, order, 1);
}

std::vector<double> SavitzkyGolaySmooth(const std::vector<double>& y, int half_window, int order) {
  return SavitzkyGolay(y, 1.0, half_window, order, 0);
}

}  // namespace magpend
