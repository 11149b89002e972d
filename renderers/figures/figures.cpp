#include "renderers/figures/figures.hpp"

#include "core/analysis/tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "core/io/csv.hpp"
#include "core/io/format.hpp"
#include "renderers/figures/panels.hpp"
#include "renderers/plot/lint.hpp"
#include "renderers/plot/output.hpp"

namespace magpend::figures {
namespace {
using namespace detail;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Okabe–Ito vermillion and blue: unstable equilibria and the paper's approximations.
const plot::Rgba kUnstable = plot::FromHex(0xD55E00);
const plot::Rgba kApproximate = plot::FromHex(0x0072B2);

}  // namespace
namespace detail {

// "%g" with a true minus sign, for labels.
std::string Num(double v, int significant) { return DisplayNumber(v, significant); }

// An angle as π/k when it is one (k <= 12), else in rad.
std::string AngleText(double rad) {
  if (std::abs(rad) < 1e-12) return "0";
  for (int k = 1; k <= 12; ++k)
    if (std::abs(rad * k / 3.141592653589793 - 1.0) < 1e-9)
      return k == 1 ? "π" : "π/" + std::to_string(k);
  return Num(rad) + " rad";
}

Table ReadTable(const std::filesystem::path& dir, const nlohmann::json& result,
                const std::string& name) {
  for (const auto& t : result.value("tables", nlohmann::json::array()))
    if (t.value("name", "") == name) return ReadCsv(dir / t.value("file", ""));
  throw FileError("experiment '" + result.value("id", std::string("?")) + "' wrote no table '" +
                  name + "'");
}

Table ReadTable(const std::filesystem::path& dir, const nlohmann::json& result,
                const TableSchema& schema) {
  Table t = ReadTable(dir, result, schema.name);
  CheckColumns(t, schema, t.source);
  return t;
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

}  // namespace detail
namespace {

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
  ax->legend = plot::LegendLocation::kBest;
  ax->x.margin = 0.02;
  ax->title = CurrentsTitle(result, true);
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
  ax->title = CurrentsTitle(result, false);
  ApplyAxes(r, "θ (rad)", "U (mJ)", ax);
}

void TrajectoryPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                     const RenderSpec& r, bool phase, plot::Axes* ax) {
  const Table tr = ReadTable(dir, result, tables::kTrajectory);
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

}  // namespace
namespace detail {

// The paper's colours for several initial states (Fig 9: black, blue, magenta, green), then the
// cycle.
plot::Rgba ResponseColor(const RenderSpec& r, std::size_t k) {
  static const plot::Rgba kPaper[] = {plot::colors::kBlack, plot::FromHex(0x0072B2),
                                      plot::FromHex(0xCC79A7), plot::FromHex(0x009E73)};
  return SeriesColor(r, k, k < 4 ? kPaper[k] : plot::CycleStyle(static_cast<int>(k)).color);
}

// Rows of `table` whose column `key` equals `value`, as columns.
std::vector<std::vector<double>> Select(const Table& t, const std::string& key, double value,
                                        const std::vector<std::string>& columns) {
  const std::size_t kc = ColumnIndex(t, key);
  std::vector<std::size_t> idx;
  for (const auto& c : columns) idx.push_back(ColumnIndex(t, c));
  std::vector<std::vector<double>> out(columns.size());
  for (const auto& row : t.rows)
    if (row[kc] == value)
      for (std::size_t j = 0; j < idx.size(); ++j) out[j].push_back(row[idx[j]]);
  return out;
}

std::string ForcedTitle(const nlohmann::json& result) {
  const nlohmann::json& d = result.value("drive", nlohmann::json::object());
  if (result["analysis"].value("kind", "") == "logs") {
    if (!d.contains("frequency_hz")) return "logs: not driven";
    return "logs: f = " + Num(d.value("frequency_hz", 0.0)) +
           " Hz, I<sub>m</sub> = " + Num(d.value("amplitude_1_a", 0.0)) +
           " A, φ = " + AngleText(d.value("phase_rad", 0.0));
  }
  if (result["analysis"].value("kind", "") == "rig") {
    const std::string drive = result["analysis"]["summary"].value("drive", "");
    if (drive == "none") return "virtual rig: free decays";
    if (drive == "ramp") return "virtual rig: quasi-static current ramp";
    return "rig: f = " + Num(d.value("frequency_hz", 0.0)) +
           " Hz, I<sub>m</sub> = " + Num(d.value("amplitude_1_a", 0.0)) +
           " A, φ = " + AngleText(d.value("phase_rad", 0.0));
  }
  const double phase = d.value("phase_rad", 0.0);
  const std::string phi = AngleText(phase);
  return "f = " + Num(d.value("frequency_hz", 0.0)) +
         " Hz, I<sub>m</sub> = " + Num(d.value("amplitude_1_a", 0.0)) + " A, φ = " + phi;
}

}  // namespace detail
namespace {

void ForcedPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                 const RenderSpec& r, const std::string& kind, plot::Axes* ax) {
  const Table resp = ReadTable(dir, result, tables::kResponses);
  const auto ics = Column(resp, "ic"), codes = Column(resp, "period_code");
  const auto th0 = Column(resp, "theta0_rad"), v0 = Column(resp, "velocity0_rad_per_s");
  auto label = [&](std::size_t k) {
    const int code = static_cast<int>(codes[k]);
    if (code < 0) return "(" + Num(th0[k]) + ", " + Num(v0[k]) + ")";  // a run not driven
    const std::string cls = code == 0    ? "still"
                            : code == 11 ? "P>10/chaos"
                                         : "P" + std::to_string(code);
    return "(" + Num(th0[k]) + ", " + Num(v0[k]) + "): " + cls;
  };
  if (kind == "spectrum") {
    // The first initial state's spectrum, up to 4f, with its peaks named.
    const Table sp = ReadTable(dir, result, tables::kSpectrum);
    const auto cols = Select(sp, "ic", ics.front(), {"frequency_hz", "amplitude_rad"});
    const double f = result["drive"].value("frequency_hz", 1.0);
    std::vector<double> x, y;
    for (std::size_t j = 0; j < cols[0].size() && cols[0][j] <= 4.05 * f; ++j)
      x.push_back(cols[0][j]), y.push_back(cols[1][j]);
    ax->Add(plot::Line{.x = x, .y = y, .color = ResponseColor(r, 0), .width_pt = 0.8});
    const Table pk = ReadTable(dir, result, tables::kPeaks);
    const auto pc = Select(pk, "ic", ics.front(),
                           {"frequency_hz", "amplitude_rad", "numerator", "denominator"});
    double top = 0;
    for (double a : y) top = std::max(top, a);
    // Labels by prominence: the tallest peak first; PlaceLabels keeps those that fit (the peaks
    // table lists them all).
    std::vector<std::size_t> order(pc[0].size());
    for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return pc[1][a] > pc[1][b]; });
    for (std::size_t j : order) {
      if (pc[0][j] > 4.05 * f || pc[1][j] < 0.05 * top) continue;
      const int num = static_cast<int>(pc[2][j]), den = static_cast<int>(pc[3][j]);
      std::string name = num == 0 && den == 1 && pc[0][j] > 0.5 * f / 6 ? Num(pc[0][j]) : "";
      if (name.empty())
        name = num == 0   ? "0"
               : den == 1 ? (num == 1 ? "f" : std::to_string(num) + "f")
                          : (num == 1 ? "" : std::to_string(num)) + "f/" + std::to_string(den);
      // A label at 0 Hz would be centred on the axis and half clipped: start it there instead.
      ax->Add(
          plot::Text{.markup = name,
                     .x = pc[0][j],
                     .y = pc[1][j] + 0.03 * top,
                     .h_align = pc[0][j] < 0.02 * f ? plot::HAlign::kLeft : plot::HAlign::kCenter,
                     .v_align = plot::VAlign::kBottom,
                     .placement = plot::Placement::kOptional});
    }
    ax->x.min = 0;
    ax->x.max = 4 * f;
    ax->y.min = 0;
    ax->y.max = 1.15 * top;
    ax->title = ForcedTitle(result);
    ApplyAxes(r, "frequency (Hz)", "amplitude of θ (rad)", ax);
    return;
  }
  const Table pt = ReadTable(dir, result, tables::kPortrait);
  const Table st = ReadTable(dir, result, tables::kStrobe);
  // Portraits and time series show the last kShownPeriods drive periods of the window (a whole
  // periodic orbit, and a chaotic one still readable); strobe points are all drawn.
  constexpr double kShownPeriods = 20;
  const bool driven = result["drive"].contains("frequency_hz");
  const double shown_s =
      driven ? kShownPeriods / result["drive"].value("frequency_hz", 1.0) : INFINITY;
  std::vector<double> all_v;
  for (std::size_t k = 0; k < ics.size(); ++k) {
    const plot::Rgba c = ResponseColor(r, k);
    auto tr = Select(pt, "ic", ics[k], {"t_s", "theta_rad", "velocity_rad_per_s"});
    const double t_end = tr[0].empty() ? 0 : tr[0].back();
    std::size_t first = 0;
    while (first < tr[0].size() && tr[0][first] < t_end - shown_s) ++first;
    for (auto& col : tr) col.erase(col.begin(), col.begin() + static_cast<std::ptrdiff_t>(first));
    all_v.insert(all_v.end(), tr[kind == "time_series" ? 1 : 2].begin(),
                 tr[kind == "time_series" ? 1 : 2].end());
    if (kind == "time_series") {
      ax->Add(plot::Line{.x = tr[0], .y = tr[1], .color = c, .width_pt = 0.6, .label = label(k)});
      continue;
    }
    ax->Add(plot::Line{.x = tr[1], .y = tr[2], .color = c, .width_pt = 0.4, .label = label(k)});
  }
  if (kind != "time_series") {
    for (std::size_t k = 0; k < ics.size(); ++k) {  // on top of every trajectory
      const auto sp = Select(st, "ic", ics[k], {"theta_rad", "velocity_rad_per_s"});
      ax->Add(plot::Scatter{.x = sp[0],
                            .y = sp[1],
                            .shape = plot::MarkerShape::kCircle,
                            .size_pt = 2.4,
                            .color = plot::FromHex(0xD55E00),
                            .label = k == 0 ? "strobe points t = kT" : ""});
    }
  }
  ax->legend = plot::LegendLocation::kBest;
  ax->title = ForcedTitle(result);
  if (kind == "time_series") {
    ax->x.margin = 0;
    ApplyAxes(r, "t (s)", "θ (rad)", ax);
  } else {
    ApplyAxes(r, "θ (rad)", "θ\u0307 (rad s<sup>−1</sup>)", ax);
  }
}

// A fit over its data: the first log's first seconds of encoder θ (dots) and the fitted model
// (line, segment by segment), or the residual model − data in mrad over every log, with the RMS
// residual against the quantisation noise in the title.
void FitPanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
              bool residual, plot::Axes* ax) {
  const Table tr = ReadTable(dir, result, tables::kFitTrace);
  const auto& sm = result["analysis"]["summary"];
  char buf[160];
  std::snprintf(buf, sizeof buf, "residual %.3g mrad rms (noise %.3g)",
                1e3 * sm.value("rms_residual_rad", 0.0), 1e3 * sm.value("noise_rad", 0.0));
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

void BifurcationPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                      const RenderSpec& r, const std::string& kind, plot::Axes* ax) {
  const std::string param = result["analysis"]["summary"].value("parameter", "frequency_hz");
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
  // The paper's EQUAT16 has one positive root here, drawn as its solid curve (NaN breaks gaps).
  const auto paper = Select(bal, "kind", 1, {"amplitude_a", "theta_m_rad"});
  ax->Add(plot::Line{.x = paper[0],
                     .y = paper[1],
                     .color = SeriesColor(r, 2, kApproximate),
                     .width_pt = 1.2,
                     .label = "EQUAT16 (paper, solid)"});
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

// Figs 6–7: the period class over (Im, f), the paper's colours, the settings under the title;
// `code` in the map table's order (frequency-major).
void PeriodClassPanel(const nlohmann::json& result, const std::vector<double>& code,
                      const std::string& window, const RenderSpec& r, plot::Axes* ax) {
  const nlohmann::json& sum = result["analysis"]["summary"];
  const auto& g = sum["grid"];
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
                Num(sum["initial_state"][0]).c_str(), Num(sum["initial_state"][1]).c_str(),
                window.c_str(), Num(sum.value("tolerance_rad", 0.0)).c_str());
  ax->title = "φ = " + AngleText(sum.value("phase_rad", 0.0)) +
              ", α = " + AngleText(sum.value("alpha_rad", 0.0)) + "\n" + settings;
  ApplyAxes(r, "I<sub>m1</sub> = I<sub>m2</sub> (A)", "f (Hz)", ax);
}

void PeriodMapPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                    const RenderSpec& r, plot::Axes* ax) {
  const Table map = ReadTable(dir, result, tables::kPeriodMap);
  const nlohmann::json& sum = result["analysis"]["summary"];
  PeriodClassPanel(result, Column(map, "period_code"),
                   std::to_string(sum.value("transient_periods", 0)) + " + " +
                       std::to_string(sum.value("sample_periods", 0)) + " T",
                   r, ax);
}

// The attractor map: the class after the long transient where the fixed one left a cell
// unclassified; the cells that settled only then are marked.
void AttractorMapPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                       const RenderSpec& r, plot::Axes* ax) {
  const Table map = ReadTable(dir, result, tables::kAttractorMap);
  const nlohmann::json& sum = result["analysis"]["summary"];
  const int cap =
      sum.value("attractor_map", nlohmann::json::object()).value("settle_cap_periods", 0);
  PeriodClassPanel(result, Column(map, "period_code"),
                   "up to " + std::to_string(cap) + " + " +
                       std::to_string(sum.value("sample_periods", 0)) + " T",
                   r, ax);
  ax->title += "\n<span size='small'>(where class 11 after " +
               std::to_string(sum.value("transient_periods", 0)) + " T)</span>";
  const auto f = Column(map, "frequency_hz"), a = Column(map, "amplitude_a"),
             late = Column(map, "settled_late");
  // Mid grey shows on every class a settled cell can have (white, black, the colours).
  plot::Scatter s{
      .shape = plot::MarkerShape::kCircle,
      .size_pt = 1.6,
      .color = plot::FromHex(0x808080),
      .label = "settled after " + std::to_string(sum.value("transient_periods", 0)) + " T"};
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
  const nlohmann::json& sum = result["analysis"]["summary"];
  const bool rising = f == "sine_map_up";
  char window[96];
  std::snprintf(window, sizeof window, "%s s + %d T a visit",
                Num(sum.value("settle_s", 0.0)).c_str(), sum.value("sample_periods", 0));
  PeriodClassPanel(result, Column(map, rising ? "period_code_up" : "period_code_down"), window, r,
                   ax);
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
  const nlohmann::json& sum = result["analysis"]["summary"];
  const auto& g = sum["grid"];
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
    palette.names.push_back("none in " + Num(sum.value("max_time_s", 0.0)) + " s");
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
  ax->title = CurrentsTitle(result, false);
  ApplyAxes(r, "θ<sub>0</sub> (rad)", "θ\u0307<sub>0</sub> (rad/s)", ax);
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
  ax->title = CurrentsTitle(result, false);
  ApplyAxes(r, "Re λ (s<sup>−1</sup>)", "Im λ (s<sup>−1</sup>)", ax);
}

// --- periodic orbits and continuation ---------------------------------------------------------

std::string ParameterLabel(const std::string& p) {
  if (p == "frequency_hz") return "f (Hz)";
  if (p == "amplitude_a") return "I<sub>m</sub> (A)";
  if (p == "phase_rad") return "φ (rad)";
  return "α (rad)";
}

// Marker, short name and legend name of a bifurcation point kind (0 fold, 1 branch point, 2
// period doubling, 3 Neimark–Sacker).
struct EventStyle {
  plot::MarkerShape shape;
  const char* tag;
  const char* name;
  plot::Rgba color;
};
EventStyle EventStyleOf(int kind) {
  switch (kind) {
    case 0:
      return {plot::MarkerShape::kTriangle, "F", "fold", plot::FromHex(0x009E73)};
    case 1:
      return {plot::MarkerShape::kSquare, "BP", "branch point", plot::FromHex(0xCC79A7)};
    case 2:
      return {plot::MarkerShape::kDiamond, "PD", "period doubling", plot::FromHex(0xD55E00)};
    default:
      return {plot::MarkerShape::kCircle, "NS", "Neimark–Sacker", plot::FromHex(0x56B4E9)};
  }
}

std::string DriveTitle(const nlohmann::json& result, const std::string& swept) {
  const nlohmann::json& d = result.value("drive", nlohmann::json::object());
  std::vector<std::string> parts;
  if (swept != "amplitude_a")
    parts.push_back("I<sub>m</sub> = " + Num(d.value("amplitude_1_a", 0.0)) + " A");
  if (swept != "frequency_hz") parts.push_back("f = " + Num(d.value("frequency_hz", 0.0)) + " Hz");
  if (swept != "alpha_rad")
    parts.push_back("α = " + AngleText(result["parameters"]["alpha_rad"].value("value", 0.0)));
  if (swept != "phase_rad") parts.push_back("φ = " + AngleText(d.value("phase_rad", 0.0)));
  std::string t;
  for (const auto& x : parts) t += (t.empty() ? "" : ", ") + x;
  return t;
}

// The result of the experiment that the summary's `over` names (a sibling folder of `dir`), when
// it has run and has `table`; null otherwise (the figure is then drawn without it). *odir: its
// folder.
nlohmann::json DrawnOverResult(const std::filesystem::path& dir, const nlohmann::json& result,
                               const std::string& table, std::filesystem::path* odir) {
  const std::string over = result["analysis"]["summary"].value("over", std::string());
  if (over.empty()) return nullptr;
  *odir = dir.parent_path() / over;
  std::ifstream in(*odir / "result.json");
  if (!in) return nullptr;
  nlohmann::json o = nlohmann::json::parse(in, nullptr, false);
  if (o.is_discarded() || !HasTable(o, table)) return nullptr;
  return o;
}

// The continued branch: max θ over the orbit's period against the parameter, stable solid and
// unstable dashed, bifurcation points marked and named; beneath it, when the spec names one with
// `over`, the brute-force maxima of that bifurcation experiment over the branch's range.
void BranchPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                 const RenderSpec& r, const std::string&, plot::Axes* ax) {
  const nlohmann::json& sum = result["analysis"]["summary"];
  const std::string param = sum.value("parameter", "frequency_hz");
  const Table br = ReadTable(dir, result, tables::ContinuationBranch(param));
  // Over a harmonic balance (Fig 13) the branch is drawn as its f/2 amplitude θm, as the balance
  // and the simulations beneath it are; otherwise as max θ over the brute-force maxima.
  std::filesystem::path bdir;
  const nlohmann::json bal = DrawnOverResult(dir, result, "balance", &bdir);
  const bool amplitude = !bal.is_null();
  const std::string ycol = amplitude ? "theta_half_rad" : "theta_max_rad";
  const auto x = Column(br, param), y = Column(br, ycol), st = Column(br, "stable");
  if (x.empty())
    throw FileError("experiment '" + result.value("id", std::string("?")) +
                    "': the branch has no points");
  const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
  const double lo = *lo_it, hi = *hi_it, pad = 0.02 * std::max(hi - lo, 1e-9);
  const std::string over = sum.value("over", std::string());
  std::filesystem::path odir;
  const nlohmann::json o = DrawnOverResult(dir, result, "maxima", &odir);
  if (amplitude) BalancePanel(bdir, bal, r, ax);
  if (!o.is_null()) {
    const Table mx = ReadTable(odir, o, tables::BifurcationMaxima(param));
    const char* names[] = {"brute force, fixed initial state", "brute force, increasing",
                           "brute force, decreasing"};
    const plot::Rgba colors[] = {plot::FromHex(0xA0A0A0), plot::FromHex(0x8FB8DE),
                                 plot::FromHex(0xE8B48F)};
    for (int b : {2, 1, 0}) {
      auto c = Select(mx, "branch", b, {param, "theta_max_rad"});
      plot::Scatter s{.shape = plot::MarkerShape::kCircle,
                      .size_pt = 0.9,
                      .color = colors[b],
                      .label = std::string(names[b]) + " (" + over + ")"};
      for (std::size_t k = 0; k < c[0].size(); ++k)
        if (c[0][k] >= lo - pad && c[0][k] <= hi + pad) {
          s.x.push_back(c[0][k]);
          s.y.push_back(c[1][k]);
        }
      if (!s.x.empty()) ax->Add(s);
    }
  }
  // Branch 0 is the one continued from the start; branches k > 0 were switched onto at a period
  // doubling (the summary's cascade lists where), each in its own colour.
  const auto bi = Column(br, "branch"), per = Column(br, "period");
  const nlohmann::json cascade = sum.value("cascade", nlohmann::json::array());
  const nlohmann::json& drive = result.value("drive", nlohmann::json::object());
  const bool equal =
      std::abs(drive.value("amplitude_1_a", 0.0) - drive.value("amplitude_2_a", 1.0)) < 1e-12;
  // In phase with equal amplitudes the equation is unchanged by (θ, θ̇) → (−θ, −θ̇)
  // (docs/model.md §1): the orbit's mirror image is an orbit too, with the same multipliers, and
  // its θ_max is this one's −θ_min.
  const bool mirrored =
      param != "phase_rad" && equal && std::abs(drive.value("phase_rad", 1.0)) < 1e-12;
  const auto ymin = Column(br, "theta_min_rad");
  int branches = 0;
  for (double b : bi) branches = std::max(branches, int(b) + 1);
  bool mirror_named = false;
  for (int b = 0; b < branches; ++b) {
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < bi.size(); ++k)
      if (int(bi[k]) == b) rows.push_back(k);
    if (rows.empty()) continue;
    const int period = int(per[rows.front()]);
    const plot::Rgba ink = b == 0
                               ? SeriesColor(r, 0, plot::colors::kBlack)
                               : SeriesColor(r, std::size_t(b), plot::CycleStyle(b % 7 + 1).color);
    std::string where;
    if (b > 0 && std::size_t(b - 1) < cascade.size()) {
      char at[32];
      std::snprintf(at, sizeof at, "%.4f", cascade[std::size_t(b - 1)].value("at", 0.0));
      where = std::string(" from the PD at ").append(at);
    }
    bool stable_named = false, unstable_named = false;
    for (std::size_t i = 0; i < rows.size();) {
      std::size_t e = i;
      while (e + 1 < rows.size() && st[rows[e + 1]] == st[rows[i]]) ++e;
      // Runs share their end points so the curve is unbroken.
      plot::Line line{.color = ink, .width_pt = b == 0 ? 1.0 : 0.8};
      for (std::size_t j = i; j <= std::min(e + 1, rows.size() - 1); ++j) {
        line.x.push_back(x[rows[j]]);
        line.y.push_back(y[rows[j]]);
      }
      const bool stable = st[rows[i]] > 0.5;
      line.dash = stable ? plot::Dash::kSolid : plot::Dash::kDashed;
      const std::string name =
          (amplitude ? "continued orbit, period " : "period ") + std::to_string(period) + where;
      if (stable && !stable_named) {
        line.label = name + ", stable";
        stable_named = true;
      } else if (!stable && !unstable_named) {
        line.label = name + ", unstable";
        unstable_named = true;
      }
      if (line.x.size() >= 2) ax->Add(line);
      i = e + 1;
    }
    if (mirrored && !amplitude) {  // a mirror orbit has the same θm
      plot::Line mirror{.color = b == 0 ? plot::colors::kGrey : ink,
                        .width_pt = 0.6,
                        .dash = plot::Dash::kDotted};
      if (!mirror_named) {
        mirror.label = "mirror orbits (θ, θ̇) → (−θ, −θ̇): −θ<sub>min</sub>";
        mirror_named = true;
      }
      for (const std::size_t k : rows) {
        mirror.x.push_back(x[k]);
        mirror.y.push_back(-ymin[k]);
      }
      ax->Add(mirror);
    }
  }
  if (HasTable(result, "branch_events")) {
    const Table ev = ReadTable(dir, result, tables::ContinuationEvents(param));
    const auto kind = Column(ev, "kind"), ex = Column(ev, param), ey = Column(ev, ycol);
    for (int kd = 0; kd < 4; ++kd) {
      const EventStyle es = EventStyleOf(kd);
      plot::Scatter s{.shape = es.shape, .size_pt = 4.5, .color = es.color, .label = es.name};
      for (std::size_t k = 0; k < kind.size(); ++k)
        if (int(kind[k]) == kd) {
          s.x.push_back(ex[k]);
          s.y.push_back(ey[k]);
          ax->Add(plot::Text{.markup = std::string(es.tag) + " " + Num(ex[k], 4),
                             .x = ex[k],
                             .y = ey[k],
                             .h_align = plot::HAlign::kLeft,
                             .v_align = plot::VAlign::kBottom,
                             .size_pt = 6.5,
                             .color = es.color,
                             .placement = plot::Placement::kOptional});
        }
      if (!s.x.empty()) ax->Add(s);
    }
  }
  ax->legend = plot::LegendLocation::kBest;
  ax->title = DriveTitle(result, param);
  ApplyAxes(r, ParameterLabel(param), amplitude ? "θ<sub>m</sub> (rad)" : "θ<sub>max</sub> (rad)",
            ax);
}

// Curves of folds and period doublings over (Im1 = Im2, f): beneath them, when the spec names
// one with `over`, that period map; fold curves solid, period-doubling curves dashed, one colour
// per orbit period, each with a dark edge so that it shows on every class colour.
void CurvesPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                 const RenderSpec& r, const std::string&, plot::Axes* ax) {
  const nlohmann::json& sum = result["analysis"]["summary"];
  std::filesystem::path odir;
  const nlohmann::json o = DrawnOverResult(dir, result, "map", &odir);
  const bool drawn_over = !o.is_null();
  if (drawn_over) PeriodMapPanel(odir, o, r, ax);
  const Table pts = ReadTable(dir, result, tables::kCurvePoints);
  const auto curve = Column(pts, "curve"), kind = Column(pts, "kind"), per = Column(pts, "period"),
             f = Column(pts, "frequency_hz"), a = Column(pts, "amplitude_a");
  // The box the curves were followed in: a curve's last step may end past it; it is cut there.
  const nlohmann::json fb = sum.value("frequency_hz", nlohmann::json::array({0.0, 1e9}));
  const nlohmann::json ab = sum.value("amplitude_a", nlohmann::json::array({0.0, 1e9}));
  const double x0 = ab[0], x1 = ab[1], y0 = fb[0], y1 = fb[1];
  const auto inside = [&](double x, double y) { return x >= x0 && x <= x1 && y >= y0 && y <= y1; };
  // Inks legible on the legend's white and, with their dark edge, on every class colour.
  static const std::uint32_t kInks[] = {0xFF7F0E, 0xE6C200, 0x17BECF, 0x9EDA6B, 0xF781BF, 0xC9A0FF};
  std::set<std::pair<int, int>> named;
  for (std::size_t i = 0; i < curve.size();) {
    std::size_t e = i;
    while (e < curve.size() && curve[e] == curve[i]) ++e;
    const int k = int(kind[i]), n = int(per[i]);
    const plot::Rgba ink = plot::FromHex(kInks[std::size_t(std::max(n, 1) - 1) % 6]);
    const plot::Dash dash = k == 0 ? plot::Dash::kSolid : plot::Dash::kDashed;
    // Runs inside the box, each cut at the box where it leaves (linear between curve points).
    std::vector<std::pair<std::vector<double>, std::vector<double>>> runs(1);
    for (std::size_t j = i; j < e; ++j) {
      const bool in = inside(a[j], f[j]);
      if (j > i && in != inside(a[j - 1], f[j - 1])) {
        // The crossing on the segment (j − 1, j): the largest t keeping the point inside.
        double lo = 0.0, hi = 1.0;
        for (int it = 0; it < 40; ++it) {
          const double t = 0.5 * (lo + hi);
          const bool tin =
              inside(a[j - 1] + t * (a[j] - a[j - 1]), f[j - 1] + t * (f[j] - f[j - 1]));
          ((tin == inside(a[j - 1], f[j - 1])) ? lo : hi) = t;
        }
        const double t = 0.5 * (lo + hi);
        runs.back().first.push_back(a[j - 1] + t * (a[j] - a[j - 1]));
        runs.back().second.push_back(f[j - 1] + t * (f[j] - f[j - 1]));
        if (!in) runs.emplace_back();
      }
      if (in) {
        runs.back().first.push_back(a[j]);
        runs.back().second.push_back(f[j]);
      }
    }
    for (auto& run : runs) {
      if (run.first.size() < 2) continue;
      plot::Line edge{
          .x = run.first, .y = run.second, .color = plot::colors::kBlack, .width_pt = 2.2};
      plot::Line line{.x = run.first, .y = run.second, .color = ink, .width_pt = 1.1, .dash = dash};
      if (named.insert({k, n}).second)
        line.label =
            std::string(k == 0 ? "fold" : "period doubling") + ", period " + std::to_string(n);
      ax->Add(edge);
      ax->Add(line);
    }
    i = e;
  }
  ax->legend = plot::LegendLocation::kBest;
  if (!drawn_over) {
    const nlohmann::json& d = result.value("drive", nlohmann::json::object());
    ax->title = "φ = " + AngleText(d.value("phase_rad", 0.0)) +
                ", α = " + AngleText(result["parameters"]["alpha_rad"].value("value", 0.0));
    ApplyAxes(r, "I<sub>m1</sub> = I<sub>m2</sub> (A)", "f (Hz)", ax);
  }
}

constexpr double kMultiplierView = 3.0;

// The unit circle of the complex plane.
void UnitCircle(plot::Axes* ax) {
  plot::Line c{.color = plot::colors::kGrey, .width_pt = 0.6, .label = "|μ| = 1"};
  for (int k = 0; k <= 256; ++k) {
    c.x.push_back(std::cos(2 * 3.141592653589793 * k / 256));
    c.y.push_back(std::sin(2 * 3.141592653589793 * k / 256));
  }
  ax->Add(c);
  ax->equal_aspect = true;
}

// Floquet multipliers in the complex plane with the unit circle: every point of a continued
// branch (stable, unstable) and its bifurcation points; or every orbit found by shooting.
void MultipliersPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                      const RenderSpec& r, const std::string&, plot::Axes* ax) {
  UnitCircle(ax);
  const std::string kind = result["analysis"].value("kind", std::string());
  const nlohmann::json& sum = result["analysis"]["summary"];
  if (kind == "continuation") {
    const std::string param = sum.value("parameter", "frequency_hz");
    const Table br = ReadTable(dir, result, tables::ContinuationBranch(param));
    const auto st = Column(br, "stable");
    plot::Scatter s{.shape = plot::MarkerShape::kCircle,
                    .size_pt = 1.6,
                    .color = SeriesColor(r, 0, plot::colors::kBlack),
                    .label = "μ of a stable orbit"};
    plot::Scatter u{.shape = plot::MarkerShape::kCross,
                    .size_pt = 2.2,
                    .color = SeriesColor(r, 1, kUnstable),
                    .stroke_pt = 0.5,
                    .label = "μ of an unstable orbit"};
    // Strongly unstable orbits have |μ| in the hundreds: the plane is drawn to |μ| = 3 and the
    // rest is counted in the legend.
    int beyond = 0;
    for (const char* m : {"mu1", "mu2"}) {
      const auto re = Column(br, std::string(m) + "_real");
      const auto im = Column(br, std::string(m) + "_imag");
      for (std::size_t k = 0; k < re.size(); ++k) {
        if (std::hypot(re[k], im[k]) > kMultiplierView) {
          ++beyond;
          continue;
        }
        plot::Scatter& t = st[k] > 0.5 ? s : u;
        t.x.push_back(re[k]);
        t.y.push_back(im[k]);
      }
    }
    if (beyond > 0) u.label += " (" + std::to_string(beyond) + " with |μ| > 3 not shown)";
    if (!s.x.empty()) ax->Add(s);
    if (!u.x.empty()) ax->Add(u);
    if (HasTable(result, "branch_events")) {
      const Table ev = ReadTable(dir, result, tables::ContinuationEvents(param));
      const auto ek = Column(ev, "kind");
      for (int kd = 0; kd < 4; ++kd) {
        const EventStyle es = EventStyleOf(kd);
        plot::Scatter e{.shape = es.shape,
                        .size_pt = 4.5,
                        .color = es.color,
                        .label = std::string("at a ") + es.name};
        for (const char* m : {"mu1", "mu2"}) {
          const auto re = Column(ev, std::string(m) + "_real"),
                     im = Column(ev, std::string(m) + "_imag");
          for (std::size_t k = 0; k < re.size(); ++k)
            if (int(ek[k]) == kd && std::hypot(re[k], im[k]) <= kMultiplierView) {
              e.x.push_back(re[k]);
              e.y.push_back(im[k]);
            }
        }
        if (!e.x.empty()) ax->Add(e);
      }
    }
    ax->title = DriveTitle(result, param) + ", " + ParameterLabel(param) + " " +
                Num(sum["covered"][0].get<double>(), 4) + "–" +
                Num(sum["covered"][1].get<double>(), 4);
  } else {
    const Table orbits = ReadTable(dir, result, tables::kOrbits);
    const Table mu = ReadTable(dir, result, tables::kOrbitMultipliers);
    const auto id = Column(orbits, "orbit"), per = Column(orbits, "period"),
               st = Column(orbits, "stable");
    // One series per period and stability (a search inside chaos finds hundreds of orbits).
    int style = 0;
    for (int n = 1; n <= 10; ++n)
      for (const bool stable : {true, false}) {
        int count = 0, beyond = 0;
        plot::Scatter sc{.shape = stable ? plot::MarkerShape::kCircle : plot::MarkerShape::kCross,
                         .size_pt = 4.0,
                         .stroke_pt = 0.8};
        for (std::size_t k = 0; k < id.size(); ++k) {
          if (int(per[k]) != n || (st[k] > 0.5) != stable) continue;
          ++count;
          const auto c = Select(mu, "orbit", id[k], {"real", "imag"});
          for (std::size_t i = 0; i < c[0].size(); ++i) {
            if (std::hypot(c[0][i], c[1][i]) > kMultiplierView) {
              ++beyond;
              continue;
            }
            sc.x.push_back(c[0][i]);
            sc.y.push_back(c[1][i]);
          }
        }
        if (count == 0) continue;
        sc.color = SeriesColor(r, std::size_t(style), plot::CycleStyle(style).color);
        ++style;
        sc.label = "period " + std::to_string(n) + (stable ? ", stable" : ", unstable");
        if (count > 1) sc.label += " (" + std::to_string(count) + " orbits)";
        if (beyond > 0) sc.label += ", " + std::to_string(beyond) + " μ with |μ| > 3 not shown";
        ax->Add(sc);
      }
    ax->title = DriveTitle(result, "");
  }
  ax->legend = plot::LegendLocation::kBest;
  ApplyAxes(r, "Re μ", "Im μ", ax);
}

// The orbits found by shooting in the phase plane, their strobe points marked.
void OrbitPanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
                const std::string&, plot::Axes* ax) {
  const Table orbits = ReadTable(dir, result, tables::kOrbits);
  const Table samples = ReadTable(dir, result, tables::kOrbitSamples);
  const auto id = Column(orbits, "orbit"), per = Column(orbits, "period"),
             st = Column(orbits, "stable");
  for (std::size_t k = 0; k < id.size(); ++k) {
    const auto c = Select(samples, "orbit", id[k], {"theta_rad", "velocity_rad_per_s", "strobe"});
    const plot::Rgba color = SeriesColor(r, k, plot::CycleStyle(static_cast<int>(k)).color);
    ax->Add(plot::Line{.x = c[0],
                       .y = c[1],
                       .color = color,
                       .width_pt = 0.8,
                       .dash = st[k] > 0.5 ? plot::Dash::kSolid : plot::Dash::kDashed,
                       .label = "period " + std::to_string(int(per[k])) +
                                (st[k] > 0.5 ? ", stable" : ", unstable")});
    plot::Scatter s{.shape = plot::MarkerShape::kCircle, .size_pt = 3.5, .color = color};
    for (std::size_t i = 0; i < c[2].size(); ++i)
      if (c[2][i] > 0.5) {
        s.x.push_back(c[0][i]);
        s.y.push_back(c[1][i]);
      }
    ax->Add(s);
  }
  ax->legend = plot::LegendLocation::kBest;
  ax->title = DriveTitle(result, "");
  ApplyAxes(r, "θ (rad)", "θ̇ (rad/s)", ax);
}

// Okabe–Ito bluish green: the experiment's falling ramp (vermillion: its rising one).
const plot::Rgba kFalling = plot::FromHex(0x009E73);

plot::Rgba Faded(plot::Rgba c) {
  c.a = 0.35;
  return c;
}

// The models' labels, from the agreement of the experiment's result.
std::vector<std::string> ModelLabels(const nlohmann::json& result) {
  std::vector<std::string> out;
  for (const auto& m : result["analysis"]["summary"].value("agreement", nlohmann::json::array()))
    out.push_back(m.value("model", std::string("model")));
  return out;
}

// The compared models' equilibria (stable: dots; unstable: faded crosses) or, for `quantity`
// "re"/"hz", their stable equilibria's slowest real part or frequency.
void ModelEquilibriaSeries(const std::filesystem::path& dir, const nlohmann::json& result,
                           const RenderSpec& r, const std::string& quantity, plot::Axes* ax) {
  const Table eq = ReadTable(dir, result, tables::kModelEquilibria);
  const auto model = Column(eq, "model"), c = Column(eq, "current_a"), th = Column(eq, "theta_rad"),
             st = Column(eq, "stable"), re1 = Column(eq, "eig1_re_per_s"),
             re2 = Column(eq, "eig2_re_per_s"), im1 = Column(eq, "eig1_im_per_s"),
             im2 = Column(eq, "eig2_im_per_s");
  const std::vector<std::string> labels = ModelLabels(result);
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

std::string SweptLabel(const nlohmann::json& result) {
  return result["analysis"]["summary"].value("parameter", "") == "current_1_a"
             ? "I<sub>1</sub> (A)"
             : "I<sub>2</sub> (A)";
}

std::string HeldTitle(const nlohmann::json& result) {
  const auto& sm = result["analysis"]["summary"];
  const bool coil_1 = sm.value("parameter", "") == "current_1_a";
  return std::string(coil_1 ? "I<sub>2</sub> = " : "I<sub>1</sub> = ") +
         Num(sm.value("held_current_a", 0.0)) +
         " A, experiment: " + (sm.value("source", "") == "rig" ? "virtual rig" : "logs");
}

// Fig 2's experiment: the ramp's settled windows (rising ▲, falling ◆) and its jumps (dashed)
// over the models' equilibria.
void RampPanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
               const std::string&, plot::Axes* ax) {
  ModelEquilibriaSeries(dir, result, r, "theta", ax);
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
  ax->title = HeldTitle(result);
  ApplyAxes(r, SweptLabel(result), "θ (rad)", ax);
}

// Figs 8 and 13's experiment: a stepped sine read from the log (source 0) and the models simulated
// through the same protocol (sources 1..), in one sweep direction (maxima_up / maxima_down: the
// local maxima of θ against f) or both (amplitude: θm against Im over the balance curves).
std::string SteppedTitle(const nlohmann::json& result) {
  const auto& sm = result["analysis"]["summary"];
  const nlohmann::json& d = result.value("drive", nlohmann::json::object());
  const bool freq = sm.value("parameter", "") == "frequency_hz";
  const std::string fixed = freq ? "I<sub>m</sub> = " + Num(d.value("amplitude_1_a", 0.0)) + " A"
                                 : "f = " + Num(d.value("frequency_hz", 0.0)) + " Hz";
  return fixed + ", α = " + AngleText(result["parameters"]["alpha_rad"].value("value", 0.0)) +
         ", φ = " + AngleText(d.value("phase_rad", 0.0));
}

std::vector<std::string> SteppedSources(const nlohmann::json& result) {
  std::vector<std::string> out;
  for (const auto& s : result["analysis"]["summary"].value("sources", nlohmann::json::array()))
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
  const bool freq = result["analysis"]["summary"].value("parameter", "") == "frequency_hz";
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
  const bool freq = result["analysis"]["summary"].value("parameter", "") == "frequency_hz";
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
        .color = SeriesColor(r, 5, kApproximate), .width_pt = 1.0, .label = "EQUAT16 (paper)"};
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

// Fig 3's experiment: the free decays' fitted σ (decay_rates) or ω/2π (decay_frequencies) over the
// models' stable equilibria's.
void DecayPanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
                const std::string& f, plot::Axes* ax) {
  const bool rates = f == "decay_rates";
  ModelEquilibriaSeries(dir, result, r, rates ? "re" : "hz", ax);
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
  ax->title = HeldTitle(result);
  ApplyAxes(r, SweptLabel(result),
            rates ? "Re λ (s<sup>−1</sup>) of stable equilibria" : "Im λ / 2π (Hz)", ax);
}

// The orbits found from close returns, as their strobe points over the strobe points of the
// trajectory searched (the chaotic attractor's section): one colour and marker per period, large
// circles for stable orbits.
void OrbitsOnAttractorPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                            const RenderSpec& r, const std::string&, plot::Axes* ax) {
  if (!HasTable(result, "strobe"))
    throw FileError("experiment '" + result.value("id", std::string("?")) +
                    "': orbits_on_attractor needs search: close_returns (the strobe table)");
  const Table strobe = ReadTable(dir, result, tables::kStrobe);
  const auto sc = Select(strobe, "ic", 0, {"theta_rad", "velocity_rad_per_s"});
  ax->Add(plot::Scatter{
      .x = sc[0],
      .y = sc[1],
      .shape = plot::MarkerShape::kCircle,
      .size_pt = 0.8,
      .color = plot::FromHex(0xB0B0B0),
      .label = "strobe points of the trajectory searched (" + std::to_string(sc[0].size()) + ")"});
  const Table orbits = ReadTable(dir, result, tables::kOrbits);
  const Table samples = ReadTable(dir, result, tables::kOrbitSamples);
  const auto id = Column(orbits, "orbit"), per = Column(orbits, "period"),
             st = Column(orbits, "stable");
  constexpr plot::MarkerShape kShapes[] = {
      plot::MarkerShape::kCircle,  plot::MarkerShape::kSquare, plot::MarkerShape::kTriangle,
      plot::MarkerShape::kDiamond, plot::MarkerShape::kCross,  plot::MarkerShape::kPlus};
  for (int n = 1; n <= 10; ++n) {  // kMaxOrbitPeriod
    for (const bool stable : {false, true}) {
      int count = 0;
      // Unstable orbits: a shape per period; stable ones (if any): large circles.
      plot::Scatter s{.shape = stable ? plot::MarkerShape::kCircle : kShapes[(n - 1) % 6],
                      .size_pt = stable ? 5.0 : 3.6,
                      .color = SeriesColor(r, std::size_t(n), plot::CycleStyle(n % 7 + 1).color),
                      .stroke_pt = 0.7};
      for (std::size_t k = 0; k < id.size(); ++k) {
        if (int(per[k]) != n || (st[k] > 0.5) != stable) continue;
        ++count;
        const auto c =
            Select(samples, "orbit", id[k], {"theta_rad", "velocity_rad_per_s", "strobe"});
        // The strobe points of one period (the last sample closes the orbit: not drawn twice).
        int drawn = 0;
        for (std::size_t i = 0; i < c[2].size() && drawn < n; ++i)
          if (c[2][i] > 0.5) {
            s.x.push_back(c[0][i]);
            s.y.push_back(c[1][i]);
            ++drawn;
          }
      }
      if (count == 0) continue;
      s.label = "period " + std::to_string(n) + ", " + std::to_string(count) +
                (stable ? " stable" : " unstable") + (count == 1 ? " orbit" : " orbits");
      ax->Add(s);
    }
  }
  ax->legend = plot::LegendLocation::kBest;
  ax->title = DriveTitle(result, "");
  ApplyAxes(r, "θ (rad)", "θ̇ (rad/s)", ax);
}

// The largest |μ| of each orbit found, on a log scale against its period (the orbits of one
// period spread across ±0.3 of it), with |μ| = 1 drawn: how unstable the orbits are.
void MultiplierModuliPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                           const RenderSpec& r, const std::string&, plot::Axes* ax) {
  const Table orbits = ReadTable(dir, result, tables::kOrbits);
  const auto per = Column(orbits, "period"), st = Column(orbits, "stable"),
             mu = Column(orbits, "max_abs_multiplier");
  int max_period = 1;
  for (double p : per) max_period = std::max(max_period, int(p));
  for (const bool stable : {false, true}) {
    plot::Scatter s{
        .shape = stable ? plot::MarkerShape::kCircle : plot::MarkerShape::kCross,
        .size_pt = 3.2,
        .color = stable ? SeriesColor(r, 0, plot::colors::kBlack) : SeriesColor(r, 1, kUnstable),
        .stroke_pt = 0.7,
        .label = stable ? "stable orbit" : "unstable orbit"};
    for (int n = 1; n <= max_period; ++n) {
      std::vector<std::size_t> rows;
      for (std::size_t k = 0; k < per.size(); ++k)
        if (int(per[k]) == n) rows.push_back(k);
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const std::size_t k = rows[i];
        if ((st[k] > 0.5) != stable || !(mu[k] > 0)) continue;
        s.x.push_back(n + 0.6 * ((double(i) + 0.5) / double(rows.size()) - 0.5));
        s.y.push_back(mu[k]);
      }
    }
    if (!s.x.empty()) ax->Add(s);
  }
  ax->Add(plot::Line{.x = {0.5, max_period + 0.5},
                     .y = {1.0, 1.0},
                     .color = plot::colors::kGrey,
                     .width_pt = 0.6,
                     .label = "|μ| = 1"});
  ax->y.scale = plot::Scale::kLog;
  ax->x.min = 0.5;
  ax->x.max = max_period + 0.5;
  ax->legend = plot::LegendLocation::kBest;
  ax->title = DriveTitle(result, "");
  ApplyAxes(r, "period n (drive periods)", "largest |μ|", ax);
}

// Each (analysis kind, figure kind) pair that can be drawn, and the builder that draws it. The
// analysis kinds' descriptors (pipeline/kinds) list their figure kinds; a test checks that every
// listed pair is here.
using PanelBuilder = void (*)(const std::filesystem::path&, const nlohmann::json&,
                              const RenderSpec&, const std::string&, plot::Axes*);

struct PanelEntry {
  const char* analysis;
  const char* figure;
  PanelBuilder build;
};

void Equilibria(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
                const std::string& f, plot::Axes* ax) {
  EquilibriaPanel(d, j, r, f == "eigenvalues", ax);
}
void Potential(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
               const std::string&, plot::Axes* ax) {
  PotentialPanel(d, j, r, ax);
}
void Trajectory(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
                const std::string& f, plot::Axes* ax) {
  TrajectoryPanel(d, j, r, f == "phase_portrait", ax);
}
void Fit(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
         const std::string& f, plot::Axes* ax) {
  FitPanel(d, j, r, f == "fit_residual", ax);
}
void Balance(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
             const std::string&, plot::Axes* ax) {
  BalancePanel(d, j, r, ax);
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

constexpr PanelEntry kPanels[] = {
    {"equilibria", "eigenvalue_plane", EigenvaluePlanePanel},
    {"equilibrium_sweep", "equilibria", Equilibria},
    {"equilibrium_sweep", "eigenvalues", Equilibria},
    {"potential", "potential", Potential},
    {"trajectory", "time_series", Trajectory},
    {"trajectory", "phase_portrait", Trajectory},
    {"trajectory", "snapshot", ScenePanel},
    {"trajectory", "filmstrip", ScenePanel},
    {"trajectory", "multi_exposure", ScenePanel},
    {"forced_response", "phase_portrait", ForcedPanel},
    {"forced_response", "spectrum", ForcedPanel},
    {"forced_response", "time_series", ForcedPanel},
    {"forced_response", "snapshot", ScenePanel},
    {"forced_response", "filmstrip", ScenePanel},
    {"forced_response", "multi_exposure", ScenePanel},
    {"forced_response", "attractor_3d", ScenePanel},
    {"rig", "phase_portrait", ForcedPanel},
    {"rig", "time_series", ForcedPanel},
    {"rig", "spectrum", ForcedPanel},
    {"logs", "phase_portrait", ForcedPanel},
    {"logs", "time_series", ForcedPanel},
    {"logs", "spectrum", ForcedPanel},
    {"fit", "fit_trace", Fit},
    {"fit", "fit_residual", Fit},
    {"bifurcation", "maxima", BifurcationPanel},
    {"bifurcation", "lyapunov", BifurcationPanel},
    {"bifurcation", "period", BifurcationPanel},
    {"harmonic_balance", "amplitude", Balance},
    {"periodic_orbit", "multipliers", MultipliersPanel},
    {"periodic_orbit", "orbit", OrbitPanel},
    {"periodic_orbit", "orbits_on_attractor", OrbitsOnAttractorPanel},
    {"periodic_orbit", "multiplier_moduli", MultiplierModuliPanel},
    {"continuation", "branch", BranchPanel},
    {"continuation", "multipliers", MultipliersPanel},
    {"bifurcation_curves", "curves", CurvesPanel},
    {"period_map", "period_map", PeriodMap},
    {"period_map", "attractor_map", PeriodMap},
    {"basins", "basins", Basins},
    {"equilibrium_ramp", "equilibrium_ramp", RampPanel},
    {"small_oscillations", "decay_rates", DecayPanel},
    {"small_oscillations", "decay_frequencies", DecayPanel},
    {"stepped_sine", "maxima_up", SteppedMaximaPanel},
    {"stepped_sine", "maxima_down", SteppedMaximaPanel},
    {"stepped_sine", "amplitude", SteppedAmplitudePanel},
    {"stepped_sine_map", "sine_map_up", SineMapPanel},
    {"stepped_sine_map", "sine_map_down", SineMapPanel},
    {"rig_view", "rig_view", ScenePanel},
    {"rig_view", "signal_flow", ScenePanel},
};

const PanelEntry* FindPanel(const std::string& analysis, const std::string& figure) {
  for (const PanelEntry& e : kPanels)
    if (analysis == e.analysis && figure == e.figure) return &e;
  return nullptr;
}

}  // namespace

bool HasFigure(const std::string& analysis_kind, const std::string& figure_kind) {
  return FindPanel(analysis_kind, figure_kind) != nullptr;
}

void BuildPanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
                const std::string& f, plot::Axes* ax) {
  const std::string analysis =
      result.contains("analysis") ? result["analysis"].value("kind", std::string()) : std::string();
  const PanelEntry* e = FindPanel(analysis, f);
  if (e == nullptr)
    throw std::invalid_argument("unknown figure kind '" + f + "' of analysis '" + analysis + "'");
  e->build(dir, result, r, f, ax);
  // A figure of a reduced-resolution run says so on its face: a line under the panel's title,
  // outside the plot area, so no legend or picture covers it.
  const std::string profile = result.value("profile", std::string("full"));
  if (profile != "full")
    ax->title += std::string(ax->title.empty() ? "" : "\n") +
                 "<span size='smaller' foreground='#C0392B'><b>" + profile + " profile</b></span>";
}

plot::Figure ExperimentFigure(const std::filesystem::path& dir, const nlohmann::json& result,
                              const RenderSpec& r) {
  plot::Figure fig(Options(r), 1, static_cast<int>(r.figures.size()));
  for (std::size_t k = 0; k < r.figures.size(); ++k)
    BuildPanel(dir, result, r, r.figures[k], &fig.At(0, static_cast<int>(k)));
  // Panels of one experiment that show the same series share one legend, as a composite's do.
  plot::ShareIdenticalLegends(fig);
  plot::PlaceLabels(fig);
  return fig;
}

std::vector<std::string> RenderExperiment(const std::filesystem::path& dir,
                                          const nlohmann::json& result, const RenderSpec& r,
                                          nlohmann::json* lint) {
  const plot::Figure fig = ExperimentFigure(dir, result, r);
  if (lint != nullptr) *lint = FigureLint(fig);
  std::vector<std::string> files = SaveAll(fig, dir, result.value("id", std::string("figure")), r);
  if (r.scene.animation) files.push_back(WriteSceneAnimation(dir, result, r));
  return files;
}

plot::Figure CompositeFigure(const std::vector<std::filesystem::path>& panel_dirs,
                             const std::vector<std::string>& panel_kinds, int columns,
                             const RenderSpec& r) {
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
  for (int k = n; k < rows * cols; ++k) fig.At(k / cols, k % cols).visible = false;
  // Panels that show the same series (Fig 4's four currents, the rig's composites) get one legend
  // below them instead of one each.
  plot::ShareIdenticalLegends(fig);
  plot::PlaceLabels(fig);
  return fig;
}

std::vector<std::string> RenderComposite(const std::vector<std::filesystem::path>& panel_dirs,
                                         const std::vector<std::string>& panel_kinds, int columns,
                                         const RenderSpec& r, const std::filesystem::path& out_dir,
                                         const std::string& id, nlohmann::json* lint) {
  const plot::Figure fig = CompositeFigure(panel_dirs, panel_kinds, columns, r);
  if (lint != nullptr) *lint = FigureLint(fig);
  return SaveAll(fig, out_dir, id, r);
}

plot::Figure FigureOfResult(const std::filesystem::path& out_root, const nlohmann::json& result) {
  const RenderSpec r = RenderFromJson(result.value("render", nlohmann::json::object()));
  const std::string id = result.value("id", std::string());
  if (result.value("kind", "") != "composite") return ExperimentFigure(out_root / id, result, r);
  std::vector<std::filesystem::path> dirs;
  std::vector<std::string> kinds;
  for (const std::string& panel : result.value("panels", std::vector<std::string>{})) {
    const std::size_t colon = panel.find(':');
    dirs.push_back(out_root / panel.substr(0, colon));
    kinds.push_back(colon == std::string::npos ? "" : panel.substr(colon + 1));
  }
  return CompositeFigure(dirs, kinds, result.value("columns", 2), r);
}

nlohmann::json FigureLint(const plot::Figure& fig) {
  nlohmann::json out = nlohmann::json::array();
  auto box = [](const plot::Rect& r) {
    return nlohmann::json::array({r.x_pt, r.y_pt, r.width_pt, r.height_pt});
  };
  for (const plot::LintFinding& f : plot::LintFigure(fig, plot::ComputeLayout(fig)))
    out.push_back({{"rule", f.rule},
                   {"panel", f.panel},
                   {"message", f.message},
                   {"a", box(f.a)},
                   {"b", box(f.b)}});
  return out;
}

nlohmann::json RenderToJson(const RenderSpec& r) {
  auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
  return {{"enabled", r.enabled},
          {"figures", r.figures},
          {"formats", r.formats},
          {"width_mm", r.width_mm},
          {"height_mm", r.height_mm},
          {"dpi", r.dpi},
          {"x_min", num(r.x_min)},
          {"x_max", num(r.x_max)},
          {"y_min", num(r.y_min)},
          {"y_max", num(r.y_max)},
          {"x_label", r.x_label},
          {"y_label", r.y_label},
          {"title", r.title},
          {"colors", r.colors},
          {"scene",
           {{"azimuth_deg", num(r.scene.azimuth_deg)},
            {"elevation_deg", num(r.scene.elevation_deg)},
            {"fov_deg", r.scene.fov_deg},
            {"zoom", r.scene.zoom},
            {"focus", r.scene.focus},
            {"times_s", r.scene.times_s},
            {"frames", r.scene.frames},
            {"exposures", r.scene.exposures},
            {"response", r.scene.response},
            {"periods", r.scene.periods},
            {"supersample", r.scene.supersample},
            {"current_hints", r.scene.current_hints},
            {"animation", r.scene.animation},
            {"animation_frames", r.scene.animation_frames}}}};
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
  const nlohmann::json sc = j.value("scene", nlohmann::json::object());
  SceneView& v = r.scene;
  auto snum = [&](const char* k) {
    return sc.contains(k) && sc[k].is_number() ? sc[k].get<double>() : kNaN;
  };
  v.azimuth_deg = snum("azimuth_deg");
  v.elevation_deg = snum("elevation_deg");
  v.fov_deg = sc.value("fov_deg", v.fov_deg);
  v.zoom = sc.value("zoom", v.zoom);
  v.focus = sc.value("focus", v.focus);
  v.times_s = sc.value("times_s", v.times_s);
  v.frames = sc.value("frames", v.frames);
  v.exposures = sc.value("exposures", v.exposures);
  v.response = sc.value("response", v.response);
  v.periods = sc.value("periods", v.periods);
  v.supersample = sc.value("supersample", v.supersample);
  v.current_hints = sc.value("current_hints", v.current_hints);
  v.animation = sc.value("animation", v.animation);
  v.animation_frames = sc.value("animation_frames", v.animation_frames);
  return r;
}

}  // namespace magpend::figures
