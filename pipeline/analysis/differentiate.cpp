#include "analysis/differentiate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace magpend {

std::vector<double> SavitzkyGolayDerivative(const std::vector<double>& y, double dt,
                                            int half_window, int order) {
  const int m = half_window, width = 2 * half_window + 1;
  if (m < 1 || order < 1 || order >= width || !(dt > 0))
    throw std::invalid_argument("Savitzky-Golay: need half_window >= 1, 1 <= order < " +
                                std::to_string(width) + " and dt > 0");
  if (static_cast<int>(y.size()) < width)
    throw std::invalid_argument("Savitzky-Golay: " + std::to_string(y.size()) +
                                " samples are fewer than the window of " + std::to_string(width));
  // Vandermonde matrix of the window's offsets −m..m (scaled by m for conditioning).
  Eigen::MatrixXd v(width, order + 1);
  for (int j = 0; j < width; ++j)
    for (int i = 0; i <= order; ++i) v(j, i) = std::pow(static_cast<double>(j - m) / m, i);
  const Eigen::MatrixXd pinv = v.completeOrthogonalDecomposition().pseudoInverse();
  // Weights of the derivative at offset r: Σ_i i (r/m)^{i−1} / m · pinv(i, ·).
  const auto weights = [&](int r) {
    Eigen::RowVectorXd d = Eigen::RowVectorXd::Zero(order + 1);
    for (int i = 1; i <= order; ++i) d(i) = i * std::pow(static_cast<double>(r) / m, i - 1) / m;
    return Eigen::RowVectorXd(d * pinv);
  };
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
    out[static_cast<std::size_t>(k)] = acc / dt;
  }
  return out;
}

}  // namespace magpend
