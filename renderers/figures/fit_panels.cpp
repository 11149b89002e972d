// fit_panels.cpp: the panels of the analysis kind `fit` (pipeline/kinds/experiment): the fitted
// model over the first log's encoder angle, and the residual over every log (Figs 17–21).
#include <algorithm>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/summaries/experiment.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/csv.hpp"
#include "renderers/figures/panels.hpp"

namespace magpend::figures {
namespace {
using namespace detail;

// A fit over its data: the first log's first seconds of encoder θ (dots) and the fitted model
// (line, segment by segment), or the residual model − data in mrad over every log, with the RMS
// residual against the quantisation noise in the title.
void FitPanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
              bool residual, plot::Axes* ax) {
  const Table tr = ReadTable(dir, result, tables::kFitTrace);
  const FitSummary sm = SummaryOf<FitSummary>(result);
  char buf[160];
  std::snprintf(buf, sizeof buf, "residual %.3g mrad rms (noise %.3g)", 1e3 * sm.rms_residual_rad,
                1e3 * sm.noise_rad);
  ax->title = residual ? std::string(buf)
                       : "model " + result.value("model", std::string("?")) + " fitted to the logs";
  if (residual) {
    const auto logs = Column(tr, "log");
    const double n = logs.empty() ? 0 : *std::max_element(logs.begin(), logs.end()) + 1;
    for (int l = 0; l < static_cast<int>(n); ++l) {
      const auto c = Select(tr, "log", l, {"t_s", "theta_data_rad", "theta_model_rad"});
      std::vector<double> res(c[0].size());
      for (std::size_t k = 0; k < res.size(); ++k) res[k] = 1e3 * (c[2][k] - c[1][k]);
      ax->Add(plot::Scatter{.x = c[0],
                            .y = res,
                            .shape = plot::MarkerShape::kCircle,
                            .size_pt = 0.6,
                            .color = ResponseColor(r, static_cast<std::size_t>(l)),
                            .label = "log " + std::to_string(l + 1)});
    }
    std::vector<double> all;
    for (const auto& row : tr.rows) all.push_back(1e3 * (row[3] - row[2]));
    ax->legend = plot::LegendLocation::kBest;
    ax->x.margin = 0;
    ApplyAxes(r, "t (s)", "model − encoder (mrad)", ax);
    return;
  }
  const auto c = Select(tr, "log", 0, {"t_s", "theta_data_rad", "theta_model_rad"});
  constexpr double kShownS = 3.0;
  std::vector<double> t, data, model;
  for (std::size_t k = 0; k < c[0].size() && c[0][k] <= c[0].front() + kShownS; ++k)
    t.push_back(c[0][k]), data.push_back(c[1][k]), model.push_back(c[2][k]);
  ax->Add(plot::Line{.x = t,
                     .y = model,
                     .color = SeriesColor(r, 1, plot::FromHex(0x0072B2)),
                     .width_pt = 0.6,
                     .label = "model " + result.value("model", std::string(""))});
  ax->Add(plot::Scatter{.x = t,
                        .y = data,
                        .shape = plot::MarkerShape::kCircle,
                        .size_pt = 1.0,
                        .color = SeriesColor(r, 0, plot::FromHex(0x555555)),
                        .label = "encoder, log 1 (every 5th sample)"});
  ax->legend = plot::LegendLocation::kBest;
  std::vector<double> all = data;
  all.insert(all.end(), model.begin(), model.end());
  ax->x.margin = 0;
  ApplyAxes(r, "t (s)", "θ (rad)", ax);
}

void Fit(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
         const std::string& f, plot::Axes* ax) {
  FitPanel(d, j, r, f == "fit_residual", ax);
}

constexpr PanelEntry kFitPanels[] = {
    {"fit", "fit_trace", Fit},
    {"fit", "fit_residual", Fit},
};

}  // namespace
namespace detail {

std::span<const PanelEntry> FitPanels() { return kFitPanels; }

}  // namespace detail
}  // namespace magpend::figures
