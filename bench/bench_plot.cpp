// Drawing cost against computing cost, both measured in this run.
//
// A bifurcation diagram holds ~10⁶ points and a period map 10⁵–10⁶ cells. The baseline is the
// computation behind such a figure: 1000 model-1 trajectories of 364 drive periods (measured here
// as one trajectory × 1000, ARKODE ERK at rtol 1e-8). Printed: draw time per format and its ratio
// to that baseline.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/model/pendulum.hpp"
#include "core/solve/integrator.hpp"
#include "fits/sigma_fit.hpp"
#include "renderers/plot/output.hpp"

using namespace magpend;

template <class F>
static double Seconds(F f) {
  const auto a = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

int main() {
  PendulumParameters p = PaperParameters();
  p.alpha_rad = std::numbers::pi / 10;
  p.sigma_nm_per_a = FitSigmaToModel2(p, {}).sigma_nm_per_a;
  const Pendulum pend(ModelKind::kCharges, p, std::make_shared<SineDrive>(1.0, 1.0, 1.8, 0.0));
  TrajectoryRequest req;
  req.y0 = {0.57, 5.0};
  req.t_end = 364 / 1.8;
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  const double baseline = 1000 * Seconds([&] { (void)Integrate(pend, req, o); });

  // 10⁶ scattered points (a bifurcation diagram's maxima) and a 1000 × 1000 categorical map.
  plot::Figure bif({.width_mm = 160, .height_mm = 60});
  plot::Scatter s{.shape = plot::MarkerShape::kCircle, .size_pt = 0.6};
  for (int k = 0; k < 1000000; ++k) {
    s.x.push_back(7.0 * (k % 1000) / 1000.0);
    s.y.push_back(std::sin(k * 0.618) * (1 + (k % 1000) / 500.0));
  }
  bif.At(0, 0).Add(s);
  plot::Figure map({.width_mm = 80, .height_mm = 65});
  plot::Heatmap h{.nx = 1000, .ny = 1000, .mapping = plot::Heatmap::Mapping::kCategorical};
  h.values.resize(1000 * 1000);
  for (std::size_t k = 0; k < h.values.size(); ++k)
    h.values[k] = static_cast<double>((k / 7 + k / 7000) % 8);
  map.At(0, 0).Add(h);
  map.At(0, 0).colorbar.show = true;

  std::printf("baseline (1000 trajectories, measured as 1 x 1000): %.1f s\n", baseline);
  std::printf("%-34s %10s %12s\n", "figure", "draw s", "ratio");
  for (auto fmt : {plot::OutputFormat::kPng, plot::OutputFormat::kPdf, plot::OutputFormat::kSvg}) {
    const char* name = fmt == plot::OutputFormat::kPng   ? "png"
                       : fmt == plot::OutputFormat::kPdf ? "pdf"
                                                         : "svg";
    const double tb = Seconds([&] { (void)plot::RenderToBytes(bif, fmt); });
    const double tm = Seconds([&] { (void)plot::RenderToBytes(map, fmt); });
    std::printf("10^6-point scatter, %-14s %10.3f %12.5f\n", name, tb, tb / baseline);
    std::printf("1000x1000 period map, %-12s %10.3f %12.5f\n", name, tm, tm / baseline);
  }
  return 0;
}
