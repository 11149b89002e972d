// constant_panels.cpp: the panels of the analysis kinds at constant coil currents
// (pipeline/kinds/constant): an equilibrium sweep's equilibria and eigenvalues (Figs 2, 3), the
// eigenvalues of one current pair's equilibria in the complex plane, and the potential (Fig 4).
#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/summaries/constant.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/csv.hpp"
#include "renderers/figures/panels.hpp"

namespace magpend::figures {
namespace {
using namespace detail;

std::string SweepLabel(const std::string& column) {
  return column == "i1_a" ? "I<sub>1</sub> (A)" : "I<sub>2</sub> (A)";
}

void EquilibriaPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                     const RenderSpec& r, bool eigenvalues, plot::Axes* ax) {
  const Table eq = ReadTable(dir, result, "equilibria");
  const std::string column = eq.columns.front();
  const auto x = Column(eq, column), stable = Column(eq, "stable");
  // 10³ sweep points per branch: small markers read as curves, yet keep stability visible.
  plot::Scatter st{.shape = plot::MarkerShape::kCircle,
                   .size_pt = 1.5,
                   .color = SeriesColor(r, 0, plot::colors::kBlack),
                   .label = eigenvalues ? "of a stable equilibrium" : "stable"};
  plot::Scatter un{.shape = plot::MarkerShape::kCross,
                   .size_pt = 2.0,
                   .color = SeriesColor(r, 1, kUnstable),
                   .stroke_pt = 0.5,
                   .label = eigenvalues ? "of an unstable equilibrium" : "unstable"};
  std::vector<double> all_y;
  std::vector<std::vector<double>> ys;
  if (eigenvalues) {
    ys.push_back(Column(eq, "eig1_re_per_s"));
    ys.push_back(Column(eq, "eig2_re_per_s"));
  } else {
    ys.push_back(Column(eq, "theta_rad"));
  }
  for (const auto& y : ys) {
    for (std::size_t k = 0; k < x.size(); ++k) {
      plot::Scatter& s = stable[k] > 0.5 ? st : un;
      s.x.push_back(x[k]);
      s.y.push_back(y[k]);
      all_y.push_back(y[k]);
    }
  }
  if (eigenvalues) {
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    ax->Add(plot::Line{
        .x = {*lo, *hi}, .y = {0.0, 0.0}, .color = plot::colors::kGrey, .width_pt = 0.5});
  }
  std::vector<plot::Line> approximations;
  if (!eigenvalues && HasTable(result, "approximate_roots")) {
    const Table ap = ReadTable(dir, result, "approximate_roots");
    const auto ax_x = Column(ap, column);
    bool first = true;
    for (const char* l : {"a", "b", "o", "c", "d"}) {
      auto th = Column(ap, std::string("theta_") + l + "_rad");
      const auto expected = Column(ap, std::string("expected_") + l);
      for (std::size_t k = 0; k < th.size(); ++k)
        if (!(expected[k] > 0.5)) th[k] = kNaN;
      // θo = −D1/E1 has a pole where E1 crosses zero: do not join its two branches.
      for (std::size_t k = th.size(); k-- > 1;)
        if (std::abs(th[k] - th[k - 1]) > 1.0) th[k] = kNaN;
      approximations.push_back(plot::Line{.x = ax_x,
                                          .y = th,
                                          .color = SeriesColor(r, 2, kApproximate),
                                          .width_pt = 0.9,
                                          .dash = plot::Dash::kDashed,
                                          .label = first ? "Eq. (13), approximate" : ""});
      first = false;
    }
    st.label = "Newton–Raphson, stable";
    un.label = "Newton–Raphson, unstable";
  }
  ax->Add(st);
  ax->Add(un);
  for (auto& l : approximations) ax->Add(std::move(l));  // on top: θb = −α, θc = α lie on the roots
  ax->legend = plot::LegendLocation::kBest;
  ax->x.margin = 0.02;
  ax->title = CurrentsTitle(result, SummaryOf<EquilibriumSweepSummary>(result).parameter);
  ApplyAxes(r, SweepLabel(column), eigenvalues ? "Re λ (s<sup>−1</sup>)" : "θ (rad)", ax);
}

void PotentialPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                    const RenderSpec& r, plot::Axes* ax) {
  const Table pot = ReadTable(dir, result, tables::kPotential);
  auto u = Column(pot, "potential_j");
  for (double& v : u) v *= 1e3;  // mJ: ticks read better than 0.0xx J
  const auto th = Column(pot, "theta_rad");
  const plot::Rgba main = SeriesColor(r, 0, plot::colors::kBlack);
  ax->Add(plot::Line{.x = th, .y = u, .color = main, .width_pt = 1.1});
  if (HasTable(result, "extrema")) {
    const Table ex = ReadTable(dir, result, tables::kExtrema);
    plot::Scatter mins{.shape = plot::MarkerShape::kCircle,
                       .size_pt = 4.0,
                       .color = main,
                       .label = "minimum (stable)"};
    plot::Scatter maxs{.shape = plot::MarkerShape::kCross,
                       .size_pt = 4.5,
                       .color = SeriesColor(r, 1, kUnstable),
                       .stroke_pt = 1.0,
                       .label = "maximum (unstable)"};
    const auto et = Column(ex, "theta_rad"), eu = Column(ex, "potential_j"),
               em = Column(ex, "minimum");
    for (std::size_t k = 0; k < et.size(); ++k) {
      plot::Scatter& s = em[k] > 0.5 ? mins : maxs;
      s.x.push_back(et[k]);
      s.y.push_back(eu[k] * 1e3);
    }
    ax->Add(mins);
    ax->Add(maxs);
  }
  ax->x.margin = 0.0;
  ax->legend = plot::LegendLocation::kBest;
  ax->title = CurrentsTitle(result);
  ApplyAxes(r, "θ (rad)", "U (mJ)", ax);
}

// The equilibria of one current pair as their Jacobian eigenvalues in the complex plane: stable
// equilibria's (both real parts negative) ●, unstable ones' ×.
void EigenvaluePlanePanel(const std::filesystem::path& dir, const nlohmann::json& result,
                          const RenderSpec& r, const std::string&, plot::Axes* ax) {
  const Table eq = ReadTable(dir, result, tables::kEquilibria);
  const auto stable = Column(eq, "stable");
  plot::Scatter st{.shape = plot::MarkerShape::kCircle,
                   .size_pt = 2.5,
                   .color = SeriesColor(r, 0, plot::colors::kBlack),
                   .label = "of a stable equilibrium"};
  plot::Scatter un{.shape = plot::MarkerShape::kCross,
                   .size_pt = 3.0,
                   .color = SeriesColor(r, 1, kUnstable),
                   .stroke_pt = 0.6,
                   .label = "of an unstable equilibrium"};
  std::vector<double> all_y;
  for (const char* e : {"eig1", "eig2"}) {
    const auto re = Column(eq, std::string(e) + "_re_per_s");
    const auto im = Column(eq, std::string(e) + "_im_per_s");
    for (std::size_t k = 0; k < re.size(); ++k) {
      plot::Scatter& s = stable[k] > 0.5 ? st : un;
      s.x.push_back(re[k]);
      s.y.push_back(im[k]);
      all_y.push_back(im[k]);
    }
  }
  ax->Add(st);
  ax->Add(un);
  ax->legend = plot::LegendLocation::kBest;
  ax->title = CurrentsTitle(result);
  ApplyAxes(r, "Re λ (s<sup>−1</sup>)", "Im λ (s<sup>−1</sup>)", ax);
}

void Equilibria(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
                const std::string& f, plot::Axes* ax) {
  EquilibriaPanel(d, j, r, f == "eigenvalues", ax);
}

void Potential(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
               const std::string&, plot::Axes* ax) {
  PotentialPanel(d, j, r, ax);
}

constexpr PanelEntry kConstantPanels[] = {
    {"equilibria", "eigenvalue_plane", EigenvaluePlanePanel},
    {"equilibrium_sweep", "equilibria", Equilibria},
    {"equilibrium_sweep", "eigenvalues", Equilibria},
    {"potential", "potential", Potential},
};

}  // namespace
namespace detail {

std::span<const PanelEntry> ConstantPanels() { return kConstantPanels; }

}  // namespace detail
}  // namespace magpend::figures
