// panels.hpp: helpers shared by the figure builders of figures.cpp and scenes.cpp (internal to
// renderers/figures).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/csv.hpp"
#include "core/io/table_schema.hpp"
#include "renderers/figures/render_spec.hpp"
#include "renderers/plot/figure.hpp"

namespace magpend::figures::detail {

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
// The constant currents of the drive as a panel title, e.g. "I₁ = −1 A, I₂ = 1 A".
std::string CurrentsTitle(const nlohmann::json& result, bool only_fixed);
// Series `index` of a figure kind: the spec's colour when it names one, else `fallback`.
plot::Rgba SeriesColor(const RenderSpec& r, std::size_t index, plot::Rgba fallback);
// The colour of initial state k of a forced response (Fig 9's black, blue, magenta, green…).
plot::Rgba ResponseColor(const RenderSpec& r, std::size_t k);
// Rows of `table` whose column `key` equals `value`, as columns.
std::vector<std::vector<double>> Select(const Table& t, const std::string& key, double value,
                                        const std::vector<std::string>& columns);
// "f = 1.35 Hz, Im = 1 A, φ = 0" (and the rig's and logs' variants).
std::string ForcedTitle(const nlohmann::json& result);

}  // namespace magpend::figures::detail

namespace magpend::figures {

void ScenePanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
                const std::string& kind, plot::Axes* ax);
// The animation of render.scene.animation: `<id>.webp` in dir; returns its name. Throws.
std::string WriteSceneAnimation(const std::filesystem::path& dir, const nlohmann::json& result,
                                const RenderSpec& r);

}  // namespace magpend::figures
