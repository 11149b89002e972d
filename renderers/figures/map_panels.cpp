// map_panels.cpp: the panels of maps over a grid: period maps and attractor maps over
// (Im1 = Im2, f) (Figs 6–7), the stepped-sine maps' rising and falling classes over the same
// plane, and basins of attraction over (θ0, θ̇0) (Fig 5).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/analysis/summaries/stepped_sine.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/summaries/sweeps.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/csv.hpp"
#include "renderers/figures/panels.hpp"

namespace magpend::figures {
namespace {
using namespace detail;

// What a class panel reads of a map's summary: a period map's or a stepped-sine map's.
struct ClassGrid {
  nlohmann::json grid, initial_state;
  double tolerance_rad = 0.0, phase_rad = 0.0, alpha_rad = 0.0;
};

template <class Summary>
ClassGrid ClassGridOf(const Summary& s) {
  return {s.grid, s.initial_state, s.tolerance_rad, s.phase_rad, s.alpha_rad};
}

// Figs 6–7: the period class over (Im, f), the paper's colours, the settings under the title;
// `code` in the map table's order (frequency-major).
void PeriodClassPanel(const ClassGrid& sum, const std::vector<double>& code,
                      const std::string& window, const RenderSpec& r, plot::Axes* ax) {
  const auto& g = sum.grid;
  const std::size_t nf = g["frequency_hz"][2].get<std::size_t>();
  const std::size_t na = g["amplitude_a"][2].get<std::size_t>();
  if (code.size() != nf * na)
    throw std::invalid_argument("period map table does not fill its grid");
  const double f0 = g["frequency_hz"][0], f1 = g["frequency_hz"][1];
  const double a0 = g["amplitude_a"][0], a1 = g["amplitude_a"][1];
  const double df = (f1 - f0) / double(nf - 1), da = (a1 - a0) / double(na - 1);
  // Rows are frequencies (y), columns amplitudes (x); the table is frequency-major.
  plot::Heatmap h{.nx = na,
                  .ny = nf,
                  .x_min = a0 - da / 2,
                  .x_max = a1 + da / 2,
                  .y_min = f0 - df / 2,
                  .y_max = f1 + df / 2,
                  .mapping = plot::Heatmap::Mapping::kCategorical};
  h.values.resize(code.size());
  for (std::size_t k = 0; k < code.size(); ++k) {
    const int c = static_cast<int>(code[k]);
    h.values[k] = c < 0 ? static_cast<double>(plot::PeriodCode::kFailed) : plot::PeriodCodeIndex(c);
  }
  ax->Add(h);
  ax->colorbar.show = true;
  ax->x.margin = ax->y.margin = 0.0;
  char settings[240];
  std::snprintf(settings, sizeof settings,
                "<span size='small'>(θ<sub>0</sub>, θ\u0307<sub>0</sub>) = (%s, %s), %s, "
                "tol %s rad</span>",
                Num(sum.initial_state[0]).c_str(), Num(sum.initial_state[1]).c_str(),
                window.c_str(), Num(sum.tolerance_rad).c_str());
  ax->title =
      "φ = " + AngleText(sum.phase_rad) + ", α = " + AngleText(sum.alpha_rad) + "\n" + settings;
  ApplyAxes(r, "I<sub>m1</sub> = I<sub>m2</sub> (A)", "f (Hz)", ax);
}

// The attractor map: the class after the long transient where the fixed one left a cell
// unclassified; the cells that settled only then are marked.
void AttractorMapPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                       const RenderSpec& r, plot::Axes* ax) {
  const Table map = ReadTable(dir, result, tables::kAttractorMap);
  const PeriodMapSummary sum = SummaryOf<PeriodMapSummary>(result);
  const int cap =
      sum.attractor_map.value_or(nlohmann::json::object()).value("settle_cap_periods", 0);
  PeriodClassPanel(
      ClassGridOf(sum), Column(map, "period_code"),
      "up to " + std::to_string(cap) + " + " + std::to_string(sum.sample_periods) + " T", r, ax);
  ax->title += "\n<span size='small'>(where class 11 after " +
               std::to_string(sum.transient_periods) + " T)</span>";
  const auto f = Column(map, "frequency_hz"), a = Column(map, "amplitude_a"),
             late = Column(map, "settled_late");
  // Mid grey shows on every class a settled cell can have (white, black, the colours).
  plot::Scatter s{.shape = plot::MarkerShape::kCircle,
                  .size_pt = 1.6,
                  .color = plot::FromHex(0x808080),
                  .label = "settled after " + std::to_string(sum.transient_periods) + " T"};
  for (std::size_t k = 0; k < late.size(); ++k)
    if (late[k] > 0.5) {
      s.x.push_back(a[k]);
      s.y.push_back(f[k]);
    }
  if (!s.x.empty()) {
    ax->Add(s);
    ax->legend = plot::LegendLocation::kBest;
  }
}

// Figs 6–7 measured: the classes of a stepped-sine map's rising or falling visits; the cells
// whose two visits differ (hysteresis) are marked.
void SineMapPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                  const RenderSpec& r, const std::string& f, plot::Axes* ax) {
  const Table map = ReadTable(dir, result, tables::kSineMap);
  const SteppedSineMapSummary sum = SummaryOf<SteppedSineMapSummary>(result);
  const bool rising = f == "sine_map_up";
  char window[96];
  std::snprintf(window, sizeof window, "%s s + %d T a visit", Num(sum.settle_s).c_str(),
                static_cast<int>(sum.sample_periods));
  PeriodClassPanel(ClassGridOf(sum), Column(map, rising ? "period_code_up" : "period_code_down"),
                   window, r, ax);
  ax->title = std::string(rising ? "rising f, " : "falling f, ") + ax->title;
  const auto fq = Column(map, "frequency_hz"), a = Column(map, "amplitude_a"),
             differ = Column(map, "hysteresis");
  plot::Scatter s{.shape = plot::MarkerShape::kCircle,
                  .size_pt = 2.4,
                  .color = plot::FromHex(0x808080),
                  .label = "rising and falling differ"};
  for (std::size_t k = 0; k < differ.size(); ++k)
    if (differ[k] > 0.5) {
      s.x.push_back(a[k]);
      s.y.push_back(fq[k]);
    }
  if (!s.x.empty()) {
    ax->Add(s);
    ax->legend = plot::LegendLocation::kBest;
  }
}

// Fig 5: the basin of each stable equilibrium over (θ0, θ̇0), equilibria marked.
void BasinsPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                 const RenderSpec& r, plot::Axes* ax) {
  const Table basins = ReadTable(dir, result, tables::kBasins);
  const Table eq = ReadTable(dir, result, tables::kBasinEquilibria);
  const BasinsSummary sum = SummaryOf<BasinsSummary>(result);
  const auto& g = sum.grid;
  const double t0 = g["theta_rad"][0], t1 = g["theta_rad"][1];
  const double v0 = g["velocity_rad_per_s"][0], v1 = g["velocity_rad_per_s"][1];
  const std::size_t nt = g["theta_rad"][2].get<std::size_t>();
  const std::size_t nv = g["velocity_rad_per_s"][2].get<std::size_t>();
  const auto ti = Column(basins, "theta_index"), vi = Column(basins, "velocity_index"),
             label = Column(basins, "label");
  const auto eth = Column(eq, "theta_rad"), est = Column(eq, "stable"), elab = Column(eq, "label");
  // Light fills, so that the black equilibrium markers stay visible on every basin.
  static const std::uint32_t kFills[] = {0x9ECAE9, 0xF5C27A, 0x8FD3B6, 0xE3AECB,
                                         0xF0E442, 0xC9C9F0, 0xBFE3A5};
  // Only the equilibria that own some cell are named; colours follow their θ order.
  int labels = 0;
  for (std::size_t k = 0; k < eth.size(); ++k) labels = std::max(labels, int(elab[k]) + 1);
  std::vector<char> present(static_cast<std::size_t>(labels) + 1, 0);
  for (double l : label) present[l >= 0 ? std::size_t(l) : std::size_t(labels)] = 1;
  std::vector<int> slot(static_cast<std::size_t>(labels) + 1, -1);
  plot::CategoricalPalette palette;
  for (int l = 0; l < labels; ++l) {
    if (!present[l]) continue;
    double theta = kNaN;
    for (std::size_t k = 0; k < eth.size(); ++k)
      if (int(elab[k]) == l) theta = eth[k];
    slot[l] = static_cast<int>(palette.colors.size());
    palette.colors.push_back(plot::FromHex(kFills[l % 7]));
    palette.names.push_back("θ* = " + Num(std::round(theta * 1000) / 1000));
  }
  if (present[labels]) {
    slot[labels] = static_cast<int>(palette.colors.size());
    palette.colors.push_back(plot::colors::kLightGrey);
    palette.names.push_back("none in " + Num(sum.max_time_s) + " s");
  }
  plot::Heatmap h{.nx = nt,
                  .ny = nv,
                  .x_min = t0,
                  .x_max = t1,
                  .y_min = v0,
                  .y_max = v1,
                  .mapping = plot::Heatmap::Mapping::kCategorical};
  h.values.assign(nt * nv, -1.0);  // a cell the table lacks shows in the out-of-range grey
  for (std::size_t k = 0; k < label.size(); ++k) {
    const int l = int(label[k]);
    h.values[std::size_t(vi[k]) * nt + std::size_t(ti[k])] = slot[l >= 0 ? l : labels];
  }
  h.palette = palette;
  ax->Add(h);
  ax->colorbar.show = true;
  plot::Scatter stable{.shape = plot::MarkerShape::kCircle,
                       .size_pt = 4.5,
                       .color = plot::colors::kBlack,
                       .label = "stable"};
  plot::Scatter unstable{.shape = plot::MarkerShape::kCross,
                         .size_pt = 5.0,
                         .color = plot::colors::kBlack,
                         .stroke_pt = 1.2,
                         .label = "unstable"};
  for (std::size_t k = 0; k < eth.size(); ++k) {
    if (eth[k] < t0 || eth[k] > t1) continue;
    plot::Scatter& s = est[k] > 0.5 ? stable : unstable;
    s.x.push_back(eth[k]);
    s.y.push_back(0.0);
  }
  ax->Add(stable);
  ax->Add(unstable);
  ax->x.margin = ax->y.margin = 0.0;
  ax->title = CurrentsTitle(result);
  ApplyAxes(r, "θ<sub>0</sub> (rad)", "θ\u0307<sub>0</sub> (rad/s)", ax);
}

void PeriodMap(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
               const std::string& f, plot::Axes* ax) {
  if (f == "attractor_map")
    AttractorMapPanel(d, j, r, ax);
  else
    PeriodMapPanel(d, j, r, ax);
}

void Basins(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
            const std::string&, plot::Axes* ax) {
  BasinsPanel(d, j, r, ax);
}

constexpr PanelEntry kMapPanels[] = {
    {"period_map", "period_map", PeriodMap},
    {"period_map", "attractor_map", PeriodMap},
    {"basins", "basins", Basins},
    {"stepped_sine_map", "sine_map_up", SineMapPanel},
    {"stepped_sine_map", "sine_map_down", SineMapPanel},
};

}  // namespace
namespace detail {

void PeriodMapPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                    const RenderSpec& r, plot::Axes* ax) {
  const Table map = ReadTable(dir, result, tables::kPeriodMap);
  const PeriodMapSummary sum = SummaryOf<PeriodMapSummary>(result);
  PeriodClassPanel(
      ClassGridOf(sum), Column(map, "period_code"),
      std::to_string(sum.transient_periods) + " + " + std::to_string(sum.sample_periods) + " T", r,
      ax);
}

std::span<const PanelEntry> MapPanels() { return kMapPanels; }

}  // namespace detail
}  // namespace magpend::figures
