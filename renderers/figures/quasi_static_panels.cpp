// quasi_static_panels.cpp: the panels of the experiment column of Figs 2 and 3
// (pipeline/kinds/quasi_static): a current ramp's settled angles and jumps, and the free decays'
// rates and frequencies, each over the compared models' equilibria.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/summaries/quasi_static.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/csv.hpp"
#include "renderers/figures/panels.hpp"

namespace magpend::figures {
namespace {
using namespace detail;

// What the panels of both kinds read of their summaries: the swept and the held current, the
// experiment's source and the models compared.
struct HeldSweep {
  std::string parameter, source;
  double held_current_a = 0.0;
  std::vector<std::string> models;  // labels, from the agreement
};

template <class Summary>
HeldSweep HeldSweepOf(const nlohmann::json& result) {
  const Summary s = SummaryOf<Summary>(result);
  HeldSweep h{.parameter = s.parameter,
              .source = s.source,
              .held_current_a = s.held_current_a,
              .models = {}};
  for (const auto& m : s.agreement) h.models.push_back(m.value("model", std::string("model")));
  return h;
}

// The compared models' equilibria (stable: dots; unstable: faded crosses) or, for `quantity`
// "re"/"hz", their stable equilibria's slowest real part or frequency.
void ModelEquilibriaSeries(const std::filesystem::path& dir, const nlohmann::json& result,
                           const std::vector<std::string>& labels, const RenderSpec& r,
                           const std::string& quantity, plot::Axes* ax) {
  const Table eq = ReadTable(dir, result, tables::kModelEquilibria);
  const auto model = Column(eq, "model"), c = Column(eq, "current_a"), th = Column(eq, "theta_rad"),
             st = Column(eq, "stable"), re1 = Column(eq, "eig1_re_per_s"),
             re2 = Column(eq, "eig2_re_per_s"), im1 = Column(eq, "eig1_im_per_s"),
             im2 = Column(eq, "eig2_im_per_s");
  const plot::Rgba palette[] = {plot::colors::kBlack, kApproximate, plot::colors::kGrey};
  for (std::size_t m = 0; m < labels.size(); ++m) {
    const plot::Rgba col = SeriesColor(r, m, palette[std::min<std::size_t>(m, 2)]);
    plot::Scatter stable{.shape = plot::MarkerShape::kCircle,
                         .size_pt = 1.3,
                         .color = col,
                         .label = labels[m] + (quantity == "theta" ? ", stable" : "")};
    plot::Scatter unstable{.shape = plot::MarkerShape::kCross,
                           .size_pt = 1.6,
                           .color = Faded(col),
                           .stroke_pt = 0.4,
                           .label = labels[m] + ", unstable"};
    for (std::size_t k = 0; k < c.size(); ++k) {
      if (static_cast<std::size_t>(model[k]) != m) continue;
      const bool s = st[k] > 0.5;
      if (quantity == "theta") {
        (s ? stable : unstable).x.push_back(c[k]);
        (s ? stable : unstable).y.push_back(th[k]);
      } else if (s) {
        stable.x.push_back(c[k]);
        stable.y.push_back(quantity == "re" ? std::max(re1[k], re2[k])
                                            : std::max(std::abs(im1[k]), std::abs(im2[k])) /
                                                  (2 * 3.141592653589793));
      }
    }
    if (!unstable.x.empty()) ax->Add(unstable);
    ax->Add(stable);
  }
}

std::string SweptLabel(const HeldSweep& h) {
  return h.parameter == "current_1_a" ? "I<sub>1</sub> (A)" : "I<sub>2</sub> (A)";
}

std::string HeldTitle(const HeldSweep& h) {
  const bool coil_1 = h.parameter == "current_1_a";
  return std::string(coil_1 ? "I<sub>2</sub> = " : "I<sub>1</sub> = ") + Num(h.held_current_a) +
         " A, experiment: " + (h.source == "rig" ? "virtual rig" : "logs");
}

// Fig 2's experiment: the ramp's settled windows (rising ▲, falling ◆) and its jumps (dashed)
// over the models' equilibria.
void RampPanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
               const std::string&, plot::Axes* ax) {
  const HeldSweep h = HeldSweepOf<EquilibriumRampSummary>(result);
  ModelEquilibriaSeries(dir, result, h.models, r, "theta", ax);
  const Table ramp = ReadTable(dir, result, tables::kRamp);
  const auto c = Column(ramp, "current_a"), th = Column(ramp, "theta_rad"),
             dir_ = Column(ramp, "direction"), settled = Column(ramp, "settled");
  plot::Scatter up{.shape = plot::MarkerShape::kTriangle,
                   .size_pt = 2.6,
                   .color = kUnstable,
                   .label = "experiment, rising"};
  plot::Scatter down{.shape = plot::MarkerShape::kDiamond,
                     .size_pt = 2.6,
                     .color = kFalling,
                     .label = "experiment, falling"};
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (settled[k] < 0.5) continue;
    plot::Scatter& s = dir_[k] > 0 ? up : down;
    s.x.push_back(c[k]);
    s.y.push_back(th[k]);
  }
  ax->Add(up);
  ax->Add(down);
  const Table folds = ReadTable(dir, result, tables::kRampFolds);
  const auto fc = Column(folds, "current_a"), fb = Column(folds, "theta_before_rad"),
             fa = Column(folds, "theta_after_rad"), fd = Column(folds, "direction");
  bool first = true;
  for (std::size_t k = 0; k < fc.size(); ++k) {
    ax->Add(plot::Line{.x = {fc[k], fc[k]},
                       .y = {fb[k], fa[k]},
                       .color = fd[k] > 0 ? kUnstable : kFalling,
                       .width_pt = 0.9,
                       .dash = plot::Dash::kDashed,
                       .label = first ? "experiment, jump at a fold" : ""});
    first = false;
  }
  ax->legend = plot::LegendLocation::kBest;
  ax->x.margin = 0.02;
  ax->title = HeldTitle(h);
  ApplyAxes(r, SweptLabel(h), "θ (rad)", ax);
}

// Fig 3's experiment: the free decays' fitted σ (decay_rates) or ω/2π (decay_frequencies) over the
// models' stable equilibria's.
void DecayPanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
                const std::string& f, plot::Axes* ax) {
  const bool rates = f == "decay_rates";
  const HeldSweep h = HeldSweepOf<SmallOscillationsSummary>(result);
  ModelEquilibriaSeries(dir, result, h.models, r, rates ? "re" : "hz", ax);
  const Table d = ReadTable(dir, result, tables::kDecays);
  const auto c = Column(d, "current_a"), re = Column(d, "re_per_s"), im = Column(d, "im_per_s"),
             dd = Column(d, "direction"), ok = Column(d, "ok");
  plot::Scatter up{.shape = plot::MarkerShape::kTriangle,
                   .size_pt = 4.5,
                   .color = kUnstable,
                   .label = "experiment, rising levels"};
  plot::Scatter down{.shape = plot::MarkerShape::kDiamond,
                     .size_pt = 4.5,
                     .color = kFalling,
                     .label = "experiment, falling levels"};
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (ok[k] < 0.5) continue;
    plot::Scatter& s = dd[k] > 0 ? up : down;
    s.x.push_back(c[k]);
    s.y.push_back(rates ? re[k] : im[k] / (2 * 3.141592653589793));
  }
  ax->Add(up);
  ax->Add(down);
  ax->legend = plot::LegendLocation::kBest;
  ax->x.margin = 0.04;
  ax->y.margin = 0.08;
  ax->title = HeldTitle(h);
  ApplyAxes(r, SweptLabel(h),
            rates ? "Re λ (s<sup>−1</sup>) of stable equilibria" : "Im λ / 2π (Hz)", ax);
}

constexpr PanelEntry kQuasiStaticPanels[] = {
    {"equilibrium_ramp", "equilibrium_ramp", RampPanel},
    {"small_oscillations", "decay_rates", DecayPanel},
    {"small_oscillations", "decay_frequencies", DecayPanel},
};

}  // namespace
namespace detail {

std::span<const PanelEntry> QuasiStaticPanels() { return kQuasiStaticPanels; }

}  // namespace detail
}  // namespace magpend::figures
