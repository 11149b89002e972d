#include "renderers/figures/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "renderers/plot/output.hpp"

namespace magpend::figures {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Okabe–Ito vermillion and blue: unstable equilibria and the paper's approximations.
const plot::Rgba kUnstable = plot::FromHex(0xD55E00);
const plot::Rgba kApproximate = plot::FromHex(0x0072B2);

// "%g" with a true minus sign, for labels.
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  std::string s = buf;
  if (!s.empty() && s[0] == '-') s.replace(0, 1, "\u2212");
  return s;
}

Table ReadTable(const std::filesystem::path& dir, const nlohmann::json& result,
                const std::string& name) {
  for (const auto& t : result.value("tables", nlohmann::json::array()))
    if (t.value("name", "") == name) return ReadCsv(dir / t.value("file", ""));
  throw FileError("experiment '" + result.value("id", std::string("?")) + "' wrote no table '" +
                  name + "'");
}

bool HasTable(const nlohmann::json& result, const std::string& name) {
  for (const auto& t : result.value("tables", nlohmann::json::array()))
    if (t.value("name", "") == name) return true;
  return false;
}

// The constant currents of the drive as a panel title, e.g. "I₁ = −1 A, I₂ = 1 A".
std::string CurrentsTitle(const nlohmann::json& result, bool only_fixed) {
  const nlohmann::json& d = result.value("drive", nlohmann::json::object());
  if (d.value("kind", "") != "constant") return "";
  const std::string i1 = "I<sub>1</sub> = " + Num(d.value("current_1_a", 0.0)) + " A";
  const std::string i2 = "I<sub>2</sub> = " + Num(d.value("current_2_a", 0.0)) + " A";
  if (!only_fixed) return i1 + ", " + i2;
  const std::string swept = result["analysis"]["summary"].value("parameter", "current_2_a");
  return swept == "current_2_a" ? i1 : i2;
}

// Series `index` of a figure kind: the spec's colour when it names one, else `fallback`.
plot::Rgba SeriesColor(const RenderSpec& r, std::size_t index, plot::Rgba fallback) {
  if (index >= r.colors.size()) return fallback;
  return plot::FromHex(
      static_cast<std::uint32_t>(std::stoul(r.colors[index].substr(1), nullptr, 16)));
}

void ApplyAxes(const RenderSpec& r, const std::string& x_label, const std::string& y_label,
               plot::Axes* ax) {
  ax->x.label = r.x_label.empty() ? x_label : r.x_label;
  ax->y.label = r.y_label.empty() ? y_label : r.y_label;
  if (!std::isnan(r.x_min)) ax->x.min = r.x_min;
  if (!std::isnan(r.x_max)) ax->x.max = r.x_max;
  if (!std::isnan(r.y_min)) ax->y.min = r.y_min;
  if (!std::isnan(r.y_max)) ax->y.max = r.y_max;
  if (!r.title.empty()) ax->title = r.title;
}

// Room above the data for the legend: the top `share` of the plot is kept free.
void LegendHeadroom(const std::vector<double>& y, double share, const RenderSpec& r,
                    plot::Axes* ax) {
  if (!std::isnan(r.y_min) || !std::isnan(r.y_max)) return;
  double lo = INFINITY, hi = -INFINITY;
  for (double v : y)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi > lo)) return;
  const double span = hi - lo;
  ax->y.min = lo - 0.05 * span;
  ax->y.max = hi + span * (0.05 + share) / (1.0 - share);
}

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
                                          .label = first ? "EQUAT13 (approximate)" : ""});
      first = false;
    }
    st.label = "Newton–Raphson, stable";
    un.label = "Newton–Raphson, unstable";
  }
  ax->Add(st);
  ax->Add(un);
  for (auto& l : approximations) ax->Add(std::move(l));  // on top: θb = −α, θc = α lie on the roots
  ax->legend = plot::LegendLocation::kUpperRight;
  LegendHeadroom(all_y, eigenvalues ? 0.25 : 0.35, r, ax);
  ax->x.margin = 0.02;
  ax->title = CurrentsTitle(result, true);
  ApplyAxes(r, SweepLabel(column), eigenvalues ? "Re λ (s<sup>−1</sup>)" : "θ (rad)", ax);
}

void PotentialPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                    const RenderSpec& r, plot::Axes* ax) {
  const Table pot = ReadTable(dir, result, "potential");
  auto u = Column(pot, "potential_j");
  for (double& v : u) v *= 1e3;  // mJ: ticks read better than 0.0xx J
  const auto th = Column(pot, "theta_rad");
  const plot::Rgba main = SeriesColor(r, 0, plot::colors::kBlack);
  ax->Add(plot::Line{.x = th, .y = u, .color = main, .width_pt = 1.1});
  if (HasTable(result, "extrema")) {
    const Table ex = ReadTable(dir, result, "extrema");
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
  ax->legend = plot::LegendLocation::kUpperRight;
  LegendHeadroom(u, 0.3, r, ax);
  ax->title = CurrentsTitle(result, false);
  ApplyAxes(r, "θ (rad)", "U (mJ)", ax);
}

void TrajectoryPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                     const RenderSpec& r, bool phase, plot::Axes* ax) {
  const Table tr = ReadTable(dir, result, "trajectory");
  const auto t = Column(tr, "t_s"), th = Column(tr, "theta_rad"),
             v = Column(tr, "velocity_rad_per_s");
  if (phase) {
    ax->Add(plot::Line{
        .x = th, .y = v, .color = SeriesColor(r, 0, plot::colors::kBlack), .width_pt = 0.7});
    ApplyAxes(r, "θ (rad)", "θ\u0307 (rad s<sup>−1</sup>)", ax);
  } else {
    ax->Add(plot::Line{
        .x = t, .y = th, .color = SeriesColor(r, 0, plot::colors::kBlack), .width_pt = 0.7});
    ax->x.margin = 0.0;
    ApplyAxes(r, "t (s)", "θ (rad)", ax);
  }
}

std::vector<std::string> SaveAll(const plot::Figure& fig, const std::filesystem::path& dir,
                                 const std::string& id, const RenderSpec& r) {
  std::vector<std::string> files;
  for (const auto& f : r.formats) {
    const std::string name = id + "." + f;
    plot::Save(fig, dir / name);
    files.push_back(name);
  }
  return files;
}

plot::FigureOptions Options(const RenderSpec& r) {
  plot::FigureOptions o;
  o.width_mm = r.width_mm;
  o.height_mm = r.height_mm;
  o.dpi = r.dpi;
  o.font_size_pt = 8.0;
  return o;
}

}  // namespace

void BuildPanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
                const std::string& f, plot::Axes* ax) {
  if (f == "equilibria" || f == "eigenvalues")
    EquilibriaPanel(dir, result, r, f == "eigenvalues", ax);
  else if (f == "potential")
    PotentialPanel(dir, result, r, ax);
  else if (f == "time_series" || f == "phase_portrait")
    TrajectoryPanel(dir, result, r, f == "phase_portrait", ax);
  else
    throw std::invalid_argument("unknown figure kind '" + f + "'");
}

std::vector<std::string> RenderExperiment(const std::filesystem::path& dir,
                                          const nlohmann::json& result, const RenderSpec& r) {
  plot::Figure fig(Options(r), 1, static_cast<int>(r.figures.size()));
  for (std::size_t k = 0; k < r.figures.size(); ++k)
    BuildPanel(dir, result, r, r.figures[k], &fig.At(0, static_cast<int>(k)));
  return SaveAll(fig, dir, result.value("id", std::string("figure")), r);
}

std::vector<std::string> RenderComposite(const std::vector<std::filesystem::path>& panel_dirs,
                                         const std::vector<std::string>& panel_kinds, int columns,
                                         const RenderSpec& r, const std::filesystem::path& out_dir,
                                         const std::string& id) {
  const int n = static_cast<int>(panel_dirs.size());
  const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  plot::Figure fig(Options(r), rows, cols);
  for (int k = 0; k < n; ++k) {
    const nlohmann::json result = nlohmann::json::parse(ReadFile(panel_dirs[k] / "result.json"));
    const RenderSpec own = RenderFromJson(result.value("render", nlohmann::json::object()));
    const std::string kind = !panel_kinds[k].empty() ? panel_kinds[k]
                             : own.figures.empty()   ? ""
                                                     : own.figures[0];
    BuildPanel(panel_dirs[k], result, own, kind, &fig.At(k / cols, k % cols));
  }
  return SaveAll(fig, out_dir, id, r);
}

nlohmann::json RenderToJson(const RenderSpec& r) {
  auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
  return {{"enabled", r.enabled},   {"figures", r.figures},     {"formats", r.formats},
          {"width_mm", r.width_mm}, {"height_mm", r.height_mm}, {"dpi", r.dpi},
          {"x_min", num(r.x_min)},  {"x_max", num(r.x_max)},    {"y_min", num(r.y_min)},
          {"y_max", num(r.y_max)},  {"x_label", r.x_label},     {"y_label", r.y_label},
          {"title", r.title},       {"colors", r.colors}};
}

RenderSpec RenderFromJson(const nlohmann::json& j) {
  RenderSpec r;
  auto num = [&](const char* k) {
    return j.contains(k) && j[k].is_number() ? j[k].get<double>() : kNaN;
  };
  r.enabled = j.value("enabled", r.enabled);
  r.figures = j.value("figures", r.figures);
  r.formats = j.value("formats", r.formats);
  r.width_mm = j.value("width_mm", r.width_mm);
  r.height_mm = j.value("height_mm", r.height_mm);
  r.dpi = j.value("dpi", r.dpi);
  r.x_min = num("x_min"), r.x_max = num("x_max"), r.y_min = num("y_min"), r.y_max = num("y_max");
  r.x_label = j.value("x_label", r.x_label);
  r.y_label = j.value("y_label", r.y_label);
  r.title = j.value("title", r.title);
  r.colors = j.value("colors", r.colors);
  return r;
}

}  // namespace magpend::figures
