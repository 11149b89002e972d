// panels.hpp: what the panel builders of renderers/figures share (internal to it): the helpers of
// panels.cpp, the colours of several families, the panels one family draws beneath another's, and
// the panel table, split by family of analysis kinds: each family's file lists its (analysis kind,
// figure kind) pairs with their builders, and figures.cpp looks a pair up in every family's list.
#pragma once

#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/csv.hpp"
#include "core/io/table_schema.hpp"
#include "renderers/figures/render_spec.hpp"
#include "renderers/plot/color.hpp"
#include "renderers/plot/figure.hpp"

namespace magpend::figures::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Okabe–Ito vermillion and blue: unstable equilibria and the paper's approximations.
inline const plot::Rgba kUnstable = plot::FromHex(0xD55E00);
inline const plot::Rgba kApproximate = plot::FromHex(0x0072B2);
// Okabe–Ito bluish green: the experiment's falling ramp (vermillion: its rising one).
inline const plot::Rgba kFalling = plot::FromHex(0x009E73);

// "%g" (that many significant digits) with a true minus sign, for labels.
std::string Num(double v, int significant = 6);
// An angle as π/k when it is one (k <= 12), else in rad.
std::string AngleText(double rad);
// The table `name` that the experiment wrote. Throws FileError.
Table ReadTable(const std::filesystem::path& dir, const nlohmann::json& result,
                const std::string& name);
// The same, checked against its schema (core/analysis/tables.hpp): a missing column is a
// FileError naming the file.
Table ReadTable(const std::filesystem::path& dir, const nlohmann::json& result,
                const TableSchema& schema);
bool HasTable(const nlohmann::json& result, const std::string& name);
// The constant currents of the drive as a panel title, e.g. "I₁ = −1 A, I₂ = 1 A"; with `swept`
// (current_1_a or current_2_a, a sweep's parameter) only the other one.
std::string CurrentsTitle(const nlohmann::json& result, const std::string& swept = "");
// Series `index` of a figure kind: the spec's colour when it names one, else `fallback`.
plot::Rgba SeriesColor(const RenderSpec& r, std::size_t index, plot::Rgba fallback);
// The colour of initial state k of a forced response (Fig 9's black, blue, magenta, green…).
plot::Rgba ResponseColor(const RenderSpec& r, std::size_t k);
// Rows of `table` whose column `key` equals `value`, as columns.
std::vector<std::vector<double>> Select(const Table& t, const std::string& key, double value,
                                        const std::vector<std::string>& columns);
// Whose responses a forced panel draws: a simulation (forced_response), the virtual rig's runs or
// a user's logs.
enum class ForcedSource { kSimulation, kRig, kLogs };
// "f = 1.35 Hz, Im = 1 A, φ = 0" (and the rig's and logs' variants); forced_panels.cpp.
std::string ForcedTitle(const nlohmann::json& result,
                        ForcedSource source = ForcedSource::kSimulation);
// The axis labels (the spec's when it names them, else these), the spec's limits and title.
void ApplyAxes(const RenderSpec& r, const std::string& x_label, const std::string& y_label,
               plot::Axes* ax);
// `c` at 35 % opacity (unstable points beside their stable ones).
plot::Rgba Faded(plot::Rgba c);

// Panels that another family draws beneath its own: the harmonic balance beside simulations
// (Fig 13; bifurcation_panels.cpp) under a continued branch, and the period map (Figs 6–7;
// map_panels.cpp) under the curves of bifurcations.
void BalancePanel(const std::filesystem::path& dir, const nlohmann::json& result,
                  const RenderSpec& r, plot::Axes* ax);
void PeriodMapPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                    const RenderSpec& r, plot::Axes* ax);

// Each (analysis kind, figure kind) pair that can be drawn, and the builder that draws it.
using PanelBuilder = void (*)(const std::filesystem::path&, const nlohmann::json&,
                              const RenderSpec&, const std::string&, plot::Axes*);

struct PanelEntry {
  const char* analysis;
  const char* figure;
  PanelBuilder build;
};

// The families' rows of the panel table, each defined in its file; PanelFamilies (figures.cpp)
// lists them, and BuildPanel looks a pair up in every one.
std::span<const PanelEntry> ConstantPanels();     // constant_panels.cpp
std::span<const PanelEntry> TrajectoryPanels();   // trajectory_panels.cpp
std::span<const PanelEntry> ForcedPanels();       // forced_panels.cpp
std::span<const PanelEntry> FitPanels();          // fit_panels.cpp
std::span<const PanelEntry> BifurcationPanels();  // bifurcation_panels.cpp
std::span<const PanelEntry> OrbitPanels();        // orbit_panels.cpp
std::span<const PanelEntry> MapPanels();          // map_panels.cpp
std::span<const PanelEntry> QuasiStaticPanels();  // quasi_static_panels.cpp
std::span<const PanelEntry> SteppedSinePanels();  // stepped_sine_panels.cpp
std::span<const PanelEntry> ScenePanels();        // scenes.cpp

using PanelFamily = std::span<const PanelEntry> (*)();
std::span<const PanelFamily> PanelFamilies();

}  // namespace magpend::figures::detail

namespace magpend::figures {

// The 3-D figure kinds and the signal-flow diagram (scenes.cpp): `kind` of IsSceneFigure.
void ScenePanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
                const std::string& kind, plot::Axes* ax);
// The animation of render.scene.animation: `<id>.webp` in dir; returns its name. Throws.
std::string WriteSceneAnimation(const std::filesystem::path& dir, const nlohmann::json& result,
                                const RenderSpec& r);

}  // namespace magpend::figures
