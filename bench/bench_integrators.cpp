// The three SUNDIALS methods on one period-map point (300 transient + 64 sampled drive periods,
// stroboscopic output), timed in the same run; ratios against ARKODE ERK (order 6) at rtol 1e-8.
//
// Model 1, α = π/10, Im1 = Im2 = 1 A, f = 1.8 Hz, φ = 0, initial state (0.57, 5.0).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/model/pendulum.hpp"
#include "core/solve/integrator.hpp"
#include "fits/sigma_fit.hpp"

using namespace magpend;

int main() {
  PendulumParameters p = PaperParameters();
  p.alpha_rad = std::numbers::pi / 10;
  p.sigma_nm_per_a = FitSigmaToModel2(p, {}).sigma_nm_per_a;
  const double f = 1.8;
  const Pendulum pend(ModelKind::kCharges, p, std::make_shared<SineDrive>(1.0, 1.0, f, 0.0));
  TrajectoryRequest req;
  req.y0 = {0.57, 5.0};
  req.t_end = 364 / f;
  for (int k = 1; k <= 364; ++k) req.output_times.push_back(k / f);
  req.output_times.back() = req.t_end;

  struct Row {
    Method m;
    int order;
    double rtol;
    double seconds;
    long rhs;
    bool ok;
  };
  std::vector<Row> rows;
  // ARKODE ERK at the default order 6 and at SUNDIALS 6.4's order-8 table, then CVODE.
  for (auto [m, order] : {std::pair{Method::kArkodeErk, 6}, std::pair{Method::kArkodeErk, 8},
                          std::pair{Method::kCvodeAdams, 0}, std::pair{Method::kCvodeBdf, 0}}) {
    for (double rtol : {1e-6, 1e-8, 1e-10}) {
      IntegratorOptions o;
      o.method = m;
      if (order) o.erk_order = order;
      o.rtol = rtol;
      o.atol = rtol * 1e-2;
      std::vector<double> t;
      TrajectoryResult r;
      for (int rep = 0; rep < 3; ++rep) {
        const auto a = std::chrono::steady_clock::now();
        r = Integrate(pend, req, o);
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
      }
      std::sort(t.begin(), t.end());
      rows.push_back({m, order, rtol, t[1], r.stats.rhs_evaluations, r.ok()});
    }
  }
  double base = 0;
  for (const Row& r : rows)
    if (r.m == Method::kArkodeErk && r.order == 6 && r.rtol == 1e-8) base = r.seconds;
  std::printf("%-16s %8s %12s %14s %8s\n", "method", "rtol", "median ms", "rhs evals", "ratio");
  for (const Row& r : rows) {
    std::string name = MethodName(r.m);
    if (r.order) name += " o" + std::to_string(r.order);
    std::printf("%-16s %8.0e %12.2f %14ld %8.2f%s\n", name.c_str(), r.rtol, r.seconds * 1e3, r.rhs,
                r.seconds / base, r.ok ? "" : "  (failed)");
  }
  return 0;
}
