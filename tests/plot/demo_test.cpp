// A two-panel figure in the paper's style, written to <tmp>/plotdemo.{png,pdf,svg} for a look.
#include <gtest/gtest.h>

#include <cmath>

#include "renderers/plot/output.hpp"

namespace magpend::plot {
namespace {

Figure DemoFigure() {
  Figure fig({.width_mm = 170, .height_mm = 70, .dpi = 200}, 1, 2);
  Axes& a = fig.At(0, 0);
  std::vector<double> t, w;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(i * 0.05);
    w.push_back(2.0 * std::exp(-t.back() / 8.0) * std::cos(2.1 * t.back()));
  }
  a.Add(Line{.x = t, .y = w, .label = "model 1"});
  std::vector<double> ts, ws, tx, wx;
  for (int i = 0; i <= 20; ++i) {
    ts.push_back(i * 1.0);
    ws.push_back(2.0 * std::exp(-ts.back() / 8.0) * std::cos(2.1 * ts.back()) + 0.08);
    tx.push_back(i * 1.0 + 0.5);
    wx.push_back(2.0 * std::exp(-tx.back() / 8.0) * std::cos(2.1 * tx.back()) - 0.08);
  }
  a.Add(Scatter{.x = ts,
                .y = ws,
                .shape = MarkerShape::kCircle,
                .size_pt = 3.5,
                .color = CycleStyle(1).color,
                .label = "rig ●"});
  a.Add(Scatter{.x = tx,
                .y = wx,
                .shape = MarkerShape::kCross,
                .size_pt = 4.5,
                .color = CycleStyle(2).color,
                .label = "model 2 ×"});
  a.x.label = "t (s)";
  a.y.label = "θ\u0307 (rad s<sup>\u22121</sup>)";
  a.legend = LegendLocation::kUpperRight;
  a.title = "I<sub>1</sub> = I<sub>2</sub> = 1 A";

  Axes& b = fig.At(0, 1);
  Heatmap h{.nx = 240,
            .ny = 160,
            .x_min = 0.5,
            .x_max = 6.0,
            .y_min = -1.5,
            .y_max = 1.5,
            .mapping = Heatmap::Mapping::kCategorical};
  h.values.resize(h.nx * h.ny);
  for (std::size_t j = 0; j < h.ny; ++j) {
    for (std::size_t i = 0; i < h.nx; ++i) {
      const double f = h.x_min + (i + 0.5) * (h.x_max - h.x_min) / h.nx;
      const double c = h.y_min + (j + 0.5) * (h.y_max - h.y_min) / h.ny;
      const double s = std::sin(f * 1.3) * c + 0.3 * std::cos(3 * c);
      int period = s < -0.8   ? 0
                   : s < -0.2 ? 1
                   : s < 0.2  ? 2
                   : s < 0.5  ? 3
                   : s < 0.7  ? 4
                   : s < 0.9  ? 7
                              : 20;
      int idx = PeriodCodeIndex(period);
      if (i == 100 && j > 60 && j < 70) idx = static_cast<int>(PeriodCode::kFailed);
      h.values[j * h.nx + i] = idx;
    }
  }
  h.label = "period";
  b.Add(std::move(h));
  b.colorbar.show = true;
  b.x.label = "f (Hz)";
  b.y.label = "I<sub>1</sub> (A)";
  return fig;
}

TEST(Demo, TwoPanelFigureRendersInAllFormats) {
  const Figure fig = DemoFigure();
  const auto dir = std::filesystem::temp_directory_path();
  Save(fig, dir / "plotdemo.png");
  Save(fig, dir / "plotdemo.pdf");
  Save(fig, dir / "plotdemo.svg");
  EXPECT_TRUE(std::filesystem::exists(dir / "plotdemo.png"));
  const FigureLayout lay = ComputeLayout(fig);
  const Rect page{0, 0, lay.width_pt, lay.height_pt};
  for (const AxesLayout& a : lay.axes) {
    for (const PlacedText& t : a.texts) {
      EXPECT_TRUE(page.Contains(t.box)) << t.markup;
      EXPECT_FALSE(t.box.Intersects(a.plot)) << t.markup;
    }
    if (a.has_legend) {
      EXPECT_TRUE(a.plot.Contains(a.legend));
    }
  }
}

}  // namespace
}  // namespace magpend::plot
