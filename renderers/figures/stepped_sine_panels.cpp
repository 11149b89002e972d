// stepped_sine_panels.cpp: the panels of a stepped-sine run (pipeline/kinds/stepped_sine): the
// maxima of θ in one sweep direction, and θm in both over the balance curves (Figs 8 and 13's
// experiment), the experiment beside the models simulated through the same protocol.
#include <algorithm>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/summaries/stepped_sine.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/csv.hpp"
#include "renderers/figures/panels.hpp"

namespace magpend::figures {
namespace {
using namespace detail;

// Figs 8 and 13's experiment: a stepped sine read from the log (source 0) and the models simulated
// through the same protocol (sources 1..), in one sweep direction (maxima_up / maxima_down: the
// local maxima of θ against f) or both (amplitude: θm against Im over the balance curves).
std::string SteppedTitle(const nlohmann::json& result) {
  const nlohmann::json& d = result.value("drive", nlohmann::json::object());
  const bool freq = SummaryOf<SteppedSineSummary>(result).parameter == "frequency_hz";
  const std::string fixed = freq ? "I<sub>m</sub> = " + Num(d.value("amplitude_1_a", 0.0)) + " A"
                                 : "f = " + Num(d.value("frequency_hz", 0.0)) + " Hz";
  return fixed + ", α = " + AngleText(result["parameters"]["alpha_rad"].value("value", 0.0)) +
         ", φ = " + AngleText(d.value("phase_rad", 0.0));
}

std::vector<std::string> SteppedSources(const nlohmann::json& result) {
  std::vector<std::string> out;
  for (const auto& s : SummaryOf<SteppedSineSummary>(result).sources)
    out.push_back(s.get<std::string>());
  return out;
}

const plot::Rgba kModelColors[] = {plot::colors::kBlack, kApproximate, plot::colors::kGrey};

void SteppedMaximaPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                        const RenderSpec& r, const std::string& f, plot::Axes* ax) {
  const int want = f == "maxima_up" ? 1 : -1;
  const Table mx = ReadTable(dir, result, tables::kSineMaxima);
  const auto src = Column(mx, "source"), dirn = Column(mx, "direction"), x = Column(mx, "value"),
             y = Column(mx, "theta_max_rad");
  const std::vector<std::string> sources = SteppedSources(result);
  const bool freq = SummaryOf<SteppedSineSummary>(result).parameter == "frequency_hz";
  const std::string way = want > 0 ? ", rising" : ", falling";
  // Models first (small dots), the experiment on top.
  for (std::size_t s = sources.size(); s-- > 0;) {
    plot::Scatter sc;
    if (s == 0)
      sc = plot::Scatter{
          .shape = want > 0 ? plot::MarkerShape::kTriangle : plot::MarkerShape::kDiamond,
          .size_pt = 2.2,
          .color = SeriesColor(r, 0, want > 0 ? kUnstable : kFalling),
          .label = "experiment" + way};
    else
      sc = plot::Scatter{.shape = plot::MarkerShape::kCircle,
                         .size_pt = 1.1,
                         .color = SeriesColor(r, s, kModelColors[std::min<std::size_t>(s - 1, 2)]),
                         .label = sources[s] + way};
    for (std::size_t k = 0; k < x.size(); ++k)
      if (static_cast<std::size_t>(src[k]) == s && static_cast<int>(dirn[k]) == want) {
        sc.x.push_back(x[k]);
        sc.y.push_back(y[k]);
      }
    if (!sc.x.empty()) ax->Add(sc);
  }
  ax->legend = plot::LegendLocation::kBest;
  ax->x.margin = 0.02;
  ax->title = std::string(want > 0 ? "rising " : "falling ") + (freq ? "f" : "I<sub>m</sub>") +
              ": " + SteppedTitle(result);
  ApplyAxes(r, freq ? "f (Hz)" : "I<sub>m</sub> (A)", "θ<sub>max</sub> (rad)", ax);
}

void SteppedAmplitudePanel(const std::filesystem::path& dir, const nlohmann::json& result,
                           const RenderSpec& r, const std::string&, plot::Axes* ax) {
  const bool freq = SummaryOf<SteppedSineSummary>(result).parameter == "frequency_hz";
  if (HasTable(result, tables::kSineBalance.name)) {
    const Table bal = ReadTable(dir, result, tables::kSineBalance);
    const auto a = Column(bal, "amplitude_a"), k = Column(bal, "kind"),
               th = Column(bal, "theta_m_rad"), st = Column(bal, "stable"),
               m = Column(bal, "model");
    plot::Scatter stable{.shape = plot::MarkerShape::kCircle,
                         .size_pt = 1.8,
                         .color = plot::colors::kGrey,
                         .label = "balance, stable"};
    plot::Scatter unstable{.shape = plot::MarkerShape::kCross,
                           .size_pt = 2.0,
                           .color = Faded(plot::colors::kGrey),
                           .stroke_pt = 0.5,
                           .label = "balance, unstable"};
    plot::Line paper{
        .color = SeriesColor(r, 5, kApproximate), .width_pt = 1.0, .label = "Eq. (20), paper"};
    for (std::size_t n = 0; n < a.size(); ++n) {
      if (m[n] != 0) continue;  // the first compared balance
      if (k[n] == 0) {
        plot::Scatter& s = st[n] > 0.5 ? stable : unstable;
        s.x.push_back(a[n]);
        s.y.push_back(th[n]);
      } else {
        paper.x.push_back(a[n]);
        paper.y.push_back(th[n]);
      }
    }
    if (!unstable.x.empty()) ax->Add(unstable);
    if (!stable.x.empty()) ax->Add(stable);
    if (!paper.x.empty()) ax->Add(paper);
  }
  const Table steps = ReadTable(dir, result, tables::kSineSteps);
  const auto src = Column(steps, "source"), dirn = Column(steps, "direction"),
             x = Column(steps, "value"), th = Column(steps, "theta_m_rad"),
             ok = Column(steps, "ok");
  const std::vector<std::string> sources = SteppedSources(result);
  // Model 2 in reddish purple here: blue is the approximate model's balance (as in Fig 13).
  const plot::Rgba model_colors[] = {plot::colors::kBlack, plot::FromHex(0xCC79A7),
                                     plot::colors::kGrey};
  for (std::size_t s = sources.size(); s-- > 0;)
    for (int want : {-1, 1}) {  // the experiment's rising markers over its falling ones
      std::vector<double> xs, ys;
      for (std::size_t k = 0; k < x.size(); ++k)
        if (static_cast<std::size_t>(src[k]) == s && static_cast<int>(dirn[k]) == want &&
            ok[k] > 0.5)
          xs.push_back(x[k]), ys.push_back(th[k]);
      if (xs.empty()) continue;
      const std::string way = want > 0 ? ", rising" : ", falling";
      if (s == 0) {
        ax->Add(plot::Scatter{
            .x = xs,
            .y = ys,
            .shape = want > 0 ? plot::MarkerShape::kTriangle : plot::MarkerShape::kDiamond,
            .size_pt = want > 0 ? 2.4 : 3.4,
            .color = SeriesColor(r, 0, want > 0 ? kUnstable : kFalling),
            .label = "experiment" + way});
      } else {
        ax->Add(
            plot::Line{.x = xs,
                       .y = ys,
                       .color = SeriesColor(r, s, model_colors[std::min<std::size_t>(s - 1, 2)]),
                       .width_pt = 0.9,
                       .dash = want > 0 ? plot::Dash::kSolid : plot::Dash::kDashed,
                       .label = sources[s] + way});
      }
    }
  ax->legend = plot::LegendLocation::kBest;
  ax->x.margin = 0.02;
  ax->title = SteppedTitle(result);
  ApplyAxes(r, freq ? "f (Hz)" : "I<sub>m</sub> (A)", "θ<sub>m</sub> (rad)", ax);
}

constexpr PanelEntry kSteppedSinePanels[] = {
    {"stepped_sine", "maxima_up", SteppedMaximaPanel},
    {"stepped_sine", "maxima_down", SteppedMaximaPanel},
    {"stepped_sine", "amplitude", SteppedAmplitudePanel},
};

}  // namespace
namespace detail {

std::span<const PanelEntry> SteppedSinePanels() { return kSteppedSinePanels; }

}  // namespace detail
}  // namespace magpend::figures
