// forced_panels.cpp: the panels of a forced response from several initial states (Figs 9–12,
// 14–15) and of the rig's and the logs' runs, drawn the same way: phase portraits with strobe
// points, time series, and the spectrum with its peaks named; their 3-D kinds are drawn by
// scenes.cpp.
#include <algorithm>
#include <cmath>
#include <cstddef>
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

// The initial states of a forced response (its responses table): their ids, period codes and
// states.
struct Responses {
  std::vector<double> ics, codes, th0, v0;
};

Responses ReadResponses(const std::filesystem::path& dir, const nlohmann::json& result) {
  const Table resp = ReadTable(dir, result, tables::kResponses);
  return {Column(resp, "ic"), Column(resp, "period_code"), Column(resp, "theta0_rad"),
          Column(resp, "velocity0_rad_per_s")};
}

// The legend label of initial state k: (θ0, θ̇0) and, when driven, its period class ("still", "P2",
// "P>10/chaos"…).
std::string ResponseLabel(const Responses& s, std::size_t k) {
  const int code = static_cast<int>(s.codes[k]);
  std::string label = "(";
  label.append(Num(s.th0[k])).append(", ").append(Num(s.v0[k])).append(")");
  if (code < 0) return label;  // a run not driven
  label.append(": ");
  if (code == 0)
    label.append("still");
  else if (code == 11)
    label.append("P>10/chaos");
  else
    label.append("P").append(std::to_string(code));
  return label;
}

// The peaks of initial state `ic` up to 4f named above them (f, 2f, f/2…), `top` being the
// spectrum's largest amplitude.
void AddPeakNames(const Table& pk, double ic, double f, double top, plot::Axes* ax) {
  const auto pc =
      Select(pk, "ic", ic, {"frequency_hz", "amplitude_rad", "numerator", "denominator"});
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
    ax->Add(plot::Text{.markup = name,
                       .x = pc[0][j],
                       .y = pc[1][j] + 0.03 * top,
                       .h_align = pc[0][j] < 0.02 * f ? plot::HAlign::kLeft : plot::HAlign::kCenter,
                       .v_align = plot::VAlign::kBottom,
                       .placement = plot::Placement::kOptional});
  }
}

// The spectrum of initial state `ic` (the first one), up to 4f, with its peaks named.
void SpectrumPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                   ForcedSource source, const RenderSpec& r, double ic, plot::Axes* ax) {
  const Table sp = ReadTable(dir, result, tables::kSpectrum);
  const auto cols = Select(sp, "ic", ic, {"frequency_hz", "amplitude_rad"});
  const double f = result["drive"].value("frequency_hz", 1.0);
  std::vector<double> x, y;
  for (std::size_t j = 0; j < cols[0].size() && cols[0][j] <= 4.05 * f; ++j)
    x.push_back(cols[0][j]), y.push_back(cols[1][j]);
  ax->Add(plot::Line{.x = x, .y = y, .color = ResponseColor(r, 0), .width_pt = 0.8});
  const Table pk = ReadTable(dir, result, tables::kPeaks);
  double top = 0;
  for (double a : y) top = std::max(top, a);
  AddPeakNames(pk, ic, f, top, ax);
  ax->x.min = 0;
  ax->x.max = 4 * f;
  ax->y.min = 0;
  ax->y.max = 1.15 * top;
  ax->title = ForcedTitle(result, source);
  ApplyAxes(r, "frequency (Hz)", "amplitude of θ (rad)", ax);
}

// Every initial state's phase portrait (kind "phase_portrait", strobe points on top) or time
// series.
void ResponsesPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                    ForcedSource source, const RenderSpec& r, const std::string& kind,
                    const Responses& s, plot::Axes* ax) {
  const std::vector<double>& ics = s.ics;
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
      ax->Add(plot::Line{
          .x = tr[0], .y = tr[1], .color = c, .width_pt = 0.6, .label = ResponseLabel(s, k)});
      continue;
    }
    ax->Add(plot::Line{
        .x = tr[1], .y = tr[2], .color = c, .width_pt = 0.4, .label = ResponseLabel(s, k)});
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
  ax->title = ForcedTitle(result, source);
  if (kind == "time_series") {
    ax->x.margin = 0;
    ApplyAxes(r, "t (s)", "θ (rad)", ax);
  } else {
    ApplyAxes(r, "θ (rad)", "θ\u0307 (rad s<sup>−1</sup>)", ax);
  }
}

template <ForcedSource source>
void ForcedPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                 const RenderSpec& r, const std::string& kind, plot::Axes* ax) {
  const Responses s = ReadResponses(dir, result);
  if (kind == "spectrum")
    SpectrumPanel(dir, result, source, r, s.ics.front(), ax);
  else
    ResponsesPanel(dir, result, source, r, kind, s, ax);
}

constexpr PanelEntry kForcedPanels[] = {
    {"forced_response", "phase_portrait", ForcedPanel<ForcedSource::kSimulation>},
    {"forced_response", "spectrum", ForcedPanel<ForcedSource::kSimulation>},
    {"forced_response", "time_series", ForcedPanel<ForcedSource::kSimulation>},
    // The 3-D kinds (scenes.cpp).
    {"forced_response", "snapshot", ScenePanel},
    {"forced_response", "filmstrip", ScenePanel},
    {"forced_response", "multi_exposure", ScenePanel},
    {"forced_response", "attractor_3d", ScenePanel},
    {"rig", "phase_portrait", ForcedPanel<ForcedSource::kRig>},
    {"rig", "time_series", ForcedPanel<ForcedSource::kRig>},
    {"rig", "spectrum", ForcedPanel<ForcedSource::kRig>},
    {"logs", "phase_portrait", ForcedPanel<ForcedSource::kLogs>},
    {"logs", "time_series", ForcedPanel<ForcedSource::kLogs>},
    {"logs", "spectrum", ForcedPanel<ForcedSource::kLogs>},
};

}  // namespace
namespace detail {

std::span<const PanelEntry> ForcedPanels() { return kForcedPanels; }

// The title of a forced run, a rig run or a log: this family's kinds, and its drive.
std::string ForcedTitle(const nlohmann::json& result, ForcedSource source) {
  const nlohmann::json& d = result.value("drive", nlohmann::json::object());
  if (source == ForcedSource::kLogs) {
    if (!d.contains("frequency_hz")) return "logs: not driven";
    return "logs: f = " + Num(d.value("frequency_hz", 0.0)) +
           " Hz, I<sub>m</sub> = " + Num(d.value("amplitude_1_a", 0.0)) +
           " A, φ = " + AngleText(d.value("phase_rad", 0.0));
  }
  if (source == ForcedSource::kRig) {
    const std::string drive = SummaryOf<RigSummary>(result).drive;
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
}  // namespace magpend::figures
