// orbit_panels.cpp: the panels of periodic orbits (pipeline/kinds/orbits and curves): the orbits
// found by shooting and their Floquet multipliers, a branch continued in one parameter with its
// bifurcation points, and the curves of folds and period doublings over (Im1 = Im2, f), each
// optionally drawn over the experiment it is compared with.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/analysis/summaries/curves.hpp"
#include "core/analysis/summaries/orbits.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv.hpp"
#include "core/io/json_file.hpp"
#include "renderers/figures/panels.hpp"

namespace magpend::figures {
namespace {
using namespace detail;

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
nlohmann::json DrawnOverResult(const std::filesystem::path& dir,
                               const std::optional<std::string>& over_id, const std::string& table,
                               std::filesystem::path* odir) {
  const std::string over = over_id.value_or("");
  if (over.empty()) return nullptr;
  *odir = dir.parent_path() / over;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(*odir / "result.json", ec)) return nullptr;
  std::optional<nlohmann::json> o = TryParseJson(ReadFile(*odir / "result.json"));
  if (!o || !HasTable(*o, table)) return nullptr;
  return *o;
}

// Beneath a continued branch, over its range [lo − pad, hi + pad]: the brute-force maxima of the
// bifurcation experiment `over` (its result `o`, in `odir`), pale, one colour per branch of it.
void AddBruteForceMaxima(const std::filesystem::path& odir, const nlohmann::json& o,
                         const std::string& param, const std::string& over, double lo, double hi,
                         double pad, plot::Axes* ax) {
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

// Where branch b > 0 was switched onto: " from the PD at <the cascade's b − 1st `at`>"; "" for
// branch 0 and a branch the cascade does not list.
std::string CascadeOrigin(const nlohmann::json& cascade, int b) {
  std::string where;
  if (b > 0 && std::size_t(b - 1) < cascade.size()) {
    char at[32];
    std::snprintf(at, sizeof at, "%.4f", cascade[std::size_t(b - 1)].value("at", 0.0));
    where = std::string(" from the PD at ").append(at);
  }
  return where;
}

// One branch's points (`rows` of the branch table) as runs of equal stability, stable solid and
// unstable dashed, the first run of each stability named `name`, stable or unstable.
void AddStabilityRuns(const std::vector<std::size_t>& rows, const std::vector<double>& x,
                      const std::vector<double>& y, const std::vector<double>& st, plot::Rgba ink,
                      double width_pt, const std::string& name, plot::Axes* ax) {
  bool stable_named = false, unstable_named = false;
  for (std::size_t i = 0; i < rows.size();) {
    std::size_t e = i;
    while (e + 1 < rows.size() && st[rows[e + 1]] == st[rows[i]]) ++e;
    // Runs share their end points so the curve is unbroken.
    plot::Line line{.color = ink, .width_pt = width_pt};
    for (std::size_t j = i; j <= std::min(e + 1, rows.size() - 1); ++j) {
      line.x.push_back(x[rows[j]]);
      line.y.push_back(y[rows[j]]);
    }
    const bool stable = st[rows[i]] > 0.5;
    line.dash = stable ? plot::Dash::kSolid : plot::Dash::kDashed;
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
}

// The mirror images (θ, θ̇) → (−θ, −θ̇) of one branch's orbits (`rows`), dotted, as their −θ_min;
// the first one drawn is named (*named).
void AddMirrorOrbits(const std::vector<std::size_t>& rows, const std::vector<double>& x,
                     const std::vector<double>& ymin, plot::Rgba color, bool* named,
                     plot::Axes* ax) {
  plot::Line mirror{.color = color, .width_pt = 0.6, .dash = plot::Dash::kDotted};
  if (!*named) {
    mirror.label = "mirror orbits (θ, θ̇) → (−θ, −θ̇): −θ<sub>min</sub>";
    *named = true;
  }
  for (const std::size_t k : rows) {
    mirror.x.push_back(x[k]);
    mirror.y.push_back(-ymin[k]);
  }
  ax->Add(mirror);
}

// Every branch of the continuation (columns x, y, st of the branch table `br`), each in its own
// colour, with its orbits' mirror images where the equation has that symmetry.
void AddBranches(const Table& br, const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<double>& st, const nlohmann::json& result,
                 const nlohmann::json& cascade, const RenderSpec& r, const std::string& param,
                 bool amplitude, plot::Axes* ax) {
  // Branch 0 is the one continued from the start; branches k > 0 were switched onto at a period
  // doubling (the summary's cascade lists where), each in its own colour.
  const auto bi = Column(br, "branch"), per = Column(br, "period");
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
    const std::string name = (amplitude ? "continued orbit, period " : "period ") +
                             std::to_string(period) + CascadeOrigin(cascade, b);
    AddStabilityRuns(rows, x, y, st, ink, b == 0 ? 1.0 : 0.8, name, ax);
    if (mirrored && !amplitude)  // a mirror orbit has the same θm
      AddMirrorOrbits(rows, x, ymin, b == 0 ? plot::colors::kGrey : ink, &mirror_named, ax);
  }
}

// The bifurcation points of a continued branch (its events table), one marker per kind, each
// named with its parameter value; `ycol`: the branch's plotted column.
void AddBranchEvents(const std::filesystem::path& dir, const nlohmann::json& result,
                     const std::string& param, const std::string& ycol, plot::Axes* ax) {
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

// The continued branch: max θ over the orbit's period against the parameter, stable solid and
// unstable dashed, bifurcation points marked and named; beneath it, when the spec names one with
// `over`, the brute-force maxima of that bifurcation experiment over the branch's range.
void BranchPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                 const RenderSpec& r, const std::string&, plot::Axes* ax) {
  const ContinuationSummary sum = SummaryOf<ContinuationSummary>(result);
  const std::string param = sum.parameter;
  const Table br = ReadTable(dir, result, tables::ContinuationBranch(param));
  // Over a harmonic balance (Fig 13) the branch is drawn as its f/2 amplitude θm, as the balance
  // and the simulations beneath it are; otherwise as max θ over the brute-force maxima.
  std::filesystem::path bdir;
  const nlohmann::json bal = DrawnOverResult(dir, sum.over, "balance", &bdir);
  const bool amplitude = !bal.is_null();
  const std::string ycol = amplitude ? "theta_half_rad" : "theta_max_rad";
  const auto x = Column(br, param), y = Column(br, ycol), st = Column(br, "stable");
  if (x.empty())
    throw FileError("experiment '" + result.value("id", std::string("?")) +
                    "': the branch has no points");
  const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
  const double lo = *lo_it, hi = *hi_it, pad = 0.02 * std::max(hi - lo, 1e-9);
  const std::string over = sum.over.value_or("");
  std::filesystem::path odir;
  const nlohmann::json o = DrawnOverResult(dir, sum.over, "maxima", &odir);
  if (amplitude) BalancePanel(bdir, bal, r, ax);
  if (!o.is_null()) AddBruteForceMaxima(odir, o, param, over, lo, hi, pad, ax);
  AddBranches(br, x, y, st, result, sum.cascade, r, param, amplitude, ax);
  if (HasTable(result, "branch_events")) AddBranchEvents(dir, result, param, ycol, ax);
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
  const BifurcationCurvesSummary sum = SummaryOf<BifurcationCurvesSummary>(result);
  std::filesystem::path odir;
  const nlohmann::json o = DrawnOverResult(dir, sum.over, "map", &odir);
  const bool drawn_over = !o.is_null();
  if (drawn_over) PeriodMapPanel(odir, o, r, ax);
  const Table pts = ReadTable(dir, result, tables::kCurvePoints);
  const auto curve = Column(pts, "curve"), kind = Column(pts, "kind"), per = Column(pts, "period"),
             f = Column(pts, "frequency_hz"), a = Column(pts, "amplitude_a");
  // The box the curves were followed in: a curve's last step may end past it; it is cut there.
  const nlohmann::json& fb = sum.frequency_hz;
  const nlohmann::json& ab = sum.amplitude_a;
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

// The multipliers of a continued branch's bifurcation points (its events table) inside the view,
// one marker per kind.
void AddEventMultipliers(const std::filesystem::path& dir, const nlohmann::json& result,
                         const std::string& param, plot::Axes* ax) {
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

// The multipliers of every point of a continued branch (stable, unstable) and of its bifurcation
// points.
void BranchMultipliers(const std::filesystem::path& dir, const nlohmann::json& result,
                       const RenderSpec& r, plot::Axes* ax) {
  const ContinuationSummary sum = SummaryOf<ContinuationSummary>(result);
  const std::string& param = sum.parameter;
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
  if (HasTable(result, "branch_events")) AddEventMultipliers(dir, result, param, ax);
  ax->title = DriveTitle(result, param) + ", " + ParameterLabel(param) + " " +
              Num(sum.covered[0].get<double>(), 4) + "–" + Num(sum.covered[1].get<double>(), 4);
}

// The multipliers of every orbit found by shooting, one series per period and stability.
void OrbitMultipliers(const std::filesystem::path& dir, const nlohmann::json& result,
                      const RenderSpec& r, plot::Axes* ax) {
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

// Floquet multipliers in the complex plane with the unit circle: every point of a continued
// branch (stable, unstable) and its bifurcation points (`branch`); or every orbit found by
// shooting.
template <bool branch>
void MultipliersPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                      const RenderSpec& r, const std::string&, plot::Axes* ax) {
  UnitCircle(ax);
  if (branch)
    BranchMultipliers(dir, result, r, ax);
  else
    OrbitMultipliers(dir, result, r, ax);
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

constexpr PanelEntry kOrbitPanels[] = {
    {"periodic_orbit", "multipliers", MultipliersPanel<false>},
    {"periodic_orbit", "orbit", OrbitPanel},
    {"periodic_orbit", "orbits_on_attractor", OrbitsOnAttractorPanel},
    {"periodic_orbit", "multiplier_moduli", MultiplierModuliPanel},
    {"continuation", "branch", BranchPanel},
    {"continuation", "multipliers", MultipliersPanel<true>},
    {"bifurcation_curves", "curves", CurvesPanel},
};

}  // namespace
namespace detail {

std::span<const PanelEntry> OrbitPanels() { return kOrbitPanels; }

}  // namespace detail
}  // namespace magpend::figures
