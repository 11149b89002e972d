// Equilibrium finding and the σ fit, timed against the default grid in the same run.
//
// Prints the median wall time of FindEquilibria at several grid sizes (ratio to the default
// 20001-point grid), and of a whole Fig 2 sweep point (five roots, eigenvalues, approximate roots).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "core/analysis/equilibria.hpp"
#include "fits/sigma_fit.hpp"

using namespace magpend;

template <class F>
static double MedianSeconds(F f, int repeats) {
  std::vector<double> t;
  for (int k = 0; k < repeats; ++k) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

int main() {
  PendulumParameters p = PaperParameters();
  const double fit_s =
      MedianSeconds([&] { p.sigma_nm_per_a = FitSigmaToModel2(p, {}).sigma_nm_per_a; }, 5);
  const Pendulum pend(ModelKind::kCharges, p, std::make_shared<ConstantDrive>(Currents{1, 1}));
  EquilibriaOptions base;
  const double t0 = MedianSeconds([&] { (void)FindEquilibria(pend, {1, 1}, base); }, 21);
  std::printf("sigma fit (2001 samples, Ceres): %.3f ms\n", fit_s * 1e3);
  std::printf("%-32s %12s %8s\n", "FindEquilibria, grid points", "median ms", "ratio");
  for (int n : {2001, 20001, 200001}) {
    EquilibriaOptions o;
    o.grid_points = n;
    const double t = MedianSeconds([&] { (void)FindEquilibria(pend, {1, 1}, o); }, 11);
    std::printf("%-32d %12.3f %8.2f\n", n, t * 1e3, t / t0);
  }
  return 0;
}
