// figures.cpp: the figure of an experiment or a composite from the panel builders of the
// families of analysis kinds (*_panels.cpp, scenes.cpp), found by (analysis kind, figure kind);
// saving it, its lint, and the render settings as JSON.
#include "renderers/figures/figures.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "core/io/json_file.hpp"
#include "renderers/figures/panels.hpp"
#include "renderers/plot/lint.hpp"
#include "renderers/plot/output.hpp"

namespace magpend::figures {
namespace {
using namespace detail;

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

// The families of analysis kinds, each with its rows of the panel table in its own file. The
// analysis kinds' descriptors (pipeline/kinds) list their figure kinds; a test checks that every
// listed (analysis kind, figure kind) pair is in one of them.
constexpr PanelFamily kFamilies[] = {
    ConstantPanels,     // equilibria, equilibrium_sweep, potential
    TrajectoryPanels,   // trajectory
    ForcedPanels,       // forced_response, rig, logs
    FitPanels,          // fit
    BifurcationPanels,  // bifurcation, harmonic_balance
    OrbitPanels,        // periodic_orbit, continuation, bifurcation_curves
    MapPanels,          // period_map, basins, stepped_sine_map
    QuasiStaticPanels,  // equilibrium_ramp, small_oscillations
    SteppedSinePanels,  // stepped_sine
    ScenePanels,        // rig_view
};

const PanelEntry* FindPanel(const std::string& analysis, const std::string& figure) {
  for (const PanelFamily family : kFamilies)
    for (const PanelEntry& e : family())
      if (analysis == e.analysis && figure == e.figure) return &e;
  return nullptr;
}

}  // namespace

std::span<const PanelFamily> detail::PanelFamilies() { return kFamilies; }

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
    const nlohmann::json result = ReadJsonObject(panel_dirs[k] / "result.json");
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
