// bifurcation_panels.cpp: the panels of the bifurcation diagrams (maxima, Lyapunov exponent and
// period code against f or Im: Fig 8) and of the harmonic balance beside simulations (Fig 13),
// which a continued branch (orbit_panels.cpp) may be drawn over.
#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/summaries/forced.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/csv.hpp"
#include "renderers/figures/panels.hpp"

namespace magpend::figures {
namespace {
using namespace detail;

void BifurcationPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                      const RenderSpec& r, const std::string& kind, plot::Axes* ax) {
  const std::string param = SummaryOf<BifurcationSummary>(result).parameter;
  const std::string xlabel = param == "frequency_hz" ? "f (Hz)" : "I<sub>m</sub> (A)";
  // Branch codes 0 fixed, 1 up, 2 down; the paper draws fixed in black and continued in blue.
  const plot::Rgba colors[] = {SeriesColor(r, 0, plot::colors::kBlack),
                               SeriesColor(r, 1, plot::FromHex(0x0072B2)),
                               SeriesColor(r, 2, plot::FromHex(0xD55E00))};
  const char* names[] = {"fixed initial state", "continued, increasing", "continued, decreasing"};
  const int order[] = {2, 1, 0};  // fixed on top
  if (kind == "maxima") {
    const Table mx = ReadTable(dir, result, "maxima");
    for (int b : order) {
      const auto c = Select(mx, "branch", b, {param, "theta_max_rad"});
      if (c[0].empty()) continue;
      ax->Add(plot::Scatter{.x = c[0],
                            .y = c[1],
                            .shape = plot::MarkerShape::kCircle,
                            .size_pt = 0.7,
                            .color = colors[b],
                            .label = names[b]});
    }
    ax->legend = plot::LegendLocation::kBest;
    ApplyAxes(r, xlabel, "θ<sub>max</sub> (rad)", ax);
  } else {
    const Table pts = ReadTable(dir, result, "points");
    const std::string col = kind == "lyapunov" ? "lyapunov_per_s" : "period_code";
    for (int b : order) {
      const auto c = Select(pts, "branch", b, {param, col});
      if (c[0].empty()) continue;
      if (kind == "lyapunov")
        ax->Add(plot::Line{
            .x = c[0], .y = c[1], .color = colors[b], .width_pt = 0.6, .label = names[b]});
      else
        ax->Add(plot::Scatter{.x = c[0],
                              .y = c[1],
                              .shape = plot::MarkerShape::kCircle,
                              .size_pt = 1.2,
                              .color = colors[b],
                              .label = names[b]});
    }
    if (kind == "lyapunov") {
      const auto x = Column(pts, param);
      const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
      ax->Add(plot::Line{
          .x = {*lo, *hi}, .y = {0.0, 0.0}, .color = plot::colors::kGrey, .width_pt = 0.5});
    }
    ax->legend = plot::LegendLocation::kBest;
    ApplyAxes(r, xlabel, kind == "lyapunov" ? "λ<sub>1</sub> (s<sup>−1</sup>)" : "period code", ax);
  }
  ax->x.margin = 0.0;
  // The swept quantity is on the axis, not in the title; α tells the panels of Figs 14–15 apart.
  const nlohmann::json& d = result.value("drive", nlohmann::json::object());
  const std::string fixed = param == "frequency_hz"
                                ? "I<sub>m</sub> = " + Num(d.value("amplitude_1_a", 0.0)) + " A"
                                : "f = " + Num(d.value("frequency_hz", 0.0)) + " Hz";
  ax->title = fixed + ", α = " + AngleText(result["parameters"]["alpha_rad"].value("value", 0.0)) +
              ", φ = " + AngleText(d.value("phase_rad", 0.0));
}

void Balance(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
             const std::string&, plot::Axes* ax) {
  BalancePanel(d, j, r, ax);
}

constexpr PanelEntry kBifurcationPanels[] = {
    {"bifurcation", "maxima", BifurcationPanel},
    {"bifurcation", "lyapunov", BifurcationPanel},
    {"bifurcation", "period", BifurcationPanel},
    {"harmonic_balance", "amplitude", Balance},
};

}  // namespace
namespace detail {

void BalancePanel(const std::filesystem::path& dir, const nlohmann::json& result,
                  const RenderSpec& r, plot::Axes* ax) {
  const Table bal = ReadTable(dir, result, tables::kBalance);
  const Table sim = ReadTable(dir, result, tables::kSimulated);
  const auto ours = Select(bal, "kind", 0, {"amplitude_a", "theta_m_rad", "stable"});
  plot::Scatter st{.shape = plot::MarkerShape::kCircle,
                   .size_pt = 2.2,
                   .color = SeriesColor(r, 0, plot::colors::kBlack),
                   .label = "our balance, stable"};
  plot::Scatter un{.shape = plot::MarkerShape::kCross,
                   .size_pt = 2.4,
                   .color = SeriesColor(r, 1, plot::colors::kGrey),
                   .stroke_pt = 0.6,
                   .label = "our balance, unstable"};
  for (std::size_t k = 0; k < ours[0].size(); ++k) {
    plot::Scatter& s = ours[2][k] > 0.5 ? st : un;
    s.x.push_back(ours[0][k]);
    s.y.push_back(ours[1][k]);
  }
  // The paper's Eq. (20) has one positive root here, drawn as its solid curve (NaN breaks gaps).
  const auto paper = Select(bal, "kind", 1, {"amplitude_a", "theta_m_rad"});
  ax->Add(plot::Line{.x = paper[0],
                     .y = paper[1],
                     .color = SeriesColor(r, 2, kApproximate),
                     .width_pt = 1.2,
                     .label = "Eq. (20), paper, solid"});
  const char* names[] = {"simulation, approximate model", "simulation, model 1",
                         "simulation, model 2"};
  const plot::Rgba colors[] = {plot::FromHex(0x009E73), plot::FromHex(0xD55E00),
                               plot::FromHex(0xCC79A7)};
  std::vector<double> ys = ours[1];
  ys.insert(ys.end(), paper[1].begin(), paper[1].end());
  for (int m = 0; m < 3; ++m) {
    const auto c = Select(sim, "model", m, {"amplitude_a", "theta_m_rad"});
    if (c[0].empty()) continue;
    ys.insert(ys.end(), c[1].begin(), c[1].end());
    ax->Add(plot::Line{.x = c[0],
                       .y = c[1],
                       .color = SeriesColor(r, 3 + m, colors[m]),
                       .width_pt = 1.0,
                       .dash = plot::Dash::kDashed,
                       .marker = plot::MarkerShape::kCircle,
                       .marker_size_pt = 2.0,
                       .label = names[m]});
  }
  ax->Add(st);
  ax->Add(un);
  ax->legend = plot::LegendLocation::kBest;
  const nlohmann::json& d = result.value("drive", nlohmann::json::object());
  ax->title = "f = " + Num(d.value("frequency_hz", 0.0)) +
              " Hz, α = " + AngleText(result["parameters"]["alpha_rad"].value("value", 0.0));
  ApplyAxes(r, "I<sub>m</sub> (A)", "θ<sub>m</sub> (rad)", ax);
}

std::span<const PanelEntry> BifurcationPanels() { return kBifurcationPanels; }

}  // namespace detail
}  // namespace magpend::figures
