// trajectory_panels.cpp: the panels of the analysis kind `trajectory` (pipeline/kinds/trajectory):
// its time series and phase portrait; its 3-D kinds are drawn by scenes.cpp.
#include <span>
#include <string>

#include "core/analysis/tables.hpp"
#include "core/io/csv.hpp"
#include "renderers/figures/panels.hpp"

namespace magpend::figures {
namespace {
using namespace detail;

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

void Trajectory(const std::filesystem::path& d, const nlohmann::json& j, const RenderSpec& r,
                const std::string& f, plot::Axes* ax) {
  TrajectoryPanel(d, j, r, f == "phase_portrait", ax);
}

constexpr PanelEntry kTrajectoryPanels[] = {
    {"trajectory", "time_series", Trajectory},
    {"trajectory", "phase_portrait", Trajectory},
    // The 3-D kinds (scenes.cpp).
    {"trajectory", "snapshot", ScenePanel},
    {"trajectory", "filmstrip", ScenePanel},
    {"trajectory", "multi_exposure", ScenePanel},
};

}  // namespace
namespace detail {

std::span<const PanelEntry> TrajectoryPanels() { return kTrajectoryPanels; }

}  // namespace detail
}  // namespace magpend::figures
