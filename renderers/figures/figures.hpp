// figures.hpp: an experiment's outputs (result.json + data/*.csv) turned into plot Figures.
//
// Each analysis kind offers figure kinds (its descriptor, pipeline/kinds): equilibrium_sweep draws
// "equilibria" (θ of every equilibrium against the swept current, stable ● / unstable ×, with the
// paper's approximate roots Eq. (13) as dashed lines: Fig 2) or "eigenvalues" (real parts of both
// eigenvalues of each equilibrium: Fig 3); potential draws "potential" (U(θ) with minima ● and
// maxima ×: Fig 4); trajectory draws "time_series" or "phase_portrait". A panel is built only from
// the files of an output folder, so the same code draws a figure on its own and as one panel of a
// composite (the paper's multi-panel figures). Nothing here calls Cairo.
//
//   std::vector<std::string> files = RenderExperiment(dir, result_json, spec.render);
//   RenderComposite({dir_a, dir_b}, {"", ""}, 2, render, out_dir, "fig04");
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderers/figures/render_spec.hpp"
#include "renderers/plot/figure.hpp"

namespace magpend::figures {

// Fills `axes` with the figure `kind` of the experiment in `dir` whose result is `result` (the
// contents of dir/result.json, which may not be on disk yet), with `render`'s limits, labels and
// colours. Throws FileError or std::invalid_argument (unknown figure kind).
void BuildPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                const RenderSpec& render, const std::string& kind, plot::Axes* axes);

// Draws the experiment's figure (one panel per kind in render.figures, side by side) to
// dir/<id>.<format> for each format. Returns the file names written (relative to dir). Throws
// plot::PlotError, FileError or std::invalid_argument. `lint` (optional): the figure's
// FigureLint.
std::vector<std::string> RenderExperiment(const std::filesystem::path& dir,
                                          const nlohmann::json& result, const RenderSpec& render,
                                          nlohmann::json* lint = nullptr);

// One figure whose panels are figures of other experiments, row-major with `columns` per row and
// panel labels (a), (b)…; panel k draws kind panel_kinds[k] ("" = that experiment's first kind)
// with its own experiment's render settings (read back from its result.json "render"). Writes
// out_dir/<id>.<format>; returns the file names. `lint` (optional): the figure's FigureLint.
std::vector<std::string> RenderComposite(const std::vector<std::filesystem::path>& panel_dirs,
                                         const std::vector<std::string>& panel_kinds, int columns,
                                         const RenderSpec& render,
                                         const std::filesystem::path& out_dir,
                                         const std::string& id, nlohmann::json* lint = nullptr);

// True when figure kind `figure_kind` can draw an experiment of analysis kind `analysis_kind`.
bool HasFigure(const std::string& analysis_kind, const std::string& figure_kind);

// IsSceneFigure (the 3-D figure kinds) is in render_spec.hpp.
// The OpenGL that draws them, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6 (llvmpipe …)", for
// provenance. Throws scene::SceneError when no context can be created.
std::string SceneRenderer();

// The Figures that RenderExperiment and RenderComposite save, for drawing elsewhere (the report's
// PDF), and the figure of any finished result under out_root (an experiment or a composite).
plot::Figure ExperimentFigure(const std::filesystem::path& dir, const nlohmann::json& result,
                              const RenderSpec& render);
plot::Figure CompositeFigure(const std::vector<std::filesystem::path>& panel_dirs,
                             const std::vector<std::string>& panel_kinds, int columns,
                             const RenderSpec& render);
plot::Figure FigureOfResult(const std::filesystem::path& out_root, const nlohmann::json& result);

// The figure lint (plot/lint.hpp) of `fig` as result.json's "figure_lint": one object per finding,
// {"rule", "panel", "message", "a": [x, y, w, h], "b": [x, y, w, h]} in pt; [] when clean.
nlohmann::json FigureLint(const plot::Figure& fig);

// The RenderSpec as JSON for result.json (so a composite can rebuild the panel), and back.
nlohmann::json RenderToJson(const RenderSpec& render);
RenderSpec RenderFromJson(const nlohmann::json& j);

}  // namespace magpend::figures
