// differentiate.hpp: θ̇ from sampled, quantised θ (encoder logs): Savitzky–Golay derivatives.
//
// At every sample a polynomial of degree `order` is fitted by least squares to the 2m+1 samples of
// a window (m = half_window) and differentiated there; near the ends the window stays inside the
// record and the polynomial is differentiated off-centre. Polynomials up to `order` are
// differentiated exactly. For an encoder of q rad per count sampled at dt, quantisation noise of
// the estimate falls roughly like q / (dt m^{3/2}) while a bias of order θ^(order+1) (m dt)^order
// grows: the window is a choice, stated with every result that uses it.
//
//   std::vector<double> v = SavitzkyGolayDerivative(theta, 1e-3, 12, 3);
#pragma once

#include <vector>

namespace magpend {

// dy/dt at every sample of y (uniform step dt > 0). Throws std::invalid_argument when
// half_window < 1, order < 1, order >= 2·half_window + 1, or y has fewer than 2·half_window + 1
// samples.
std::vector<double> SavitzkyGolayDerivative(const std::vector<double>& y, double dt,
                                            int half_window, int order);

// The window polynomial's value at every sample: smoothing that keeps polynomials up to `order`
// (order >= 0) exactly. Same requirements on the window as above.
std::vector<double> SavitzkyGolaySmooth(const std::vector<double>& y, int half_window, int order);

}  // namespace magpend
