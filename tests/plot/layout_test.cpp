#include "renderers/plot/layout.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace magpend::plot {
namespace {

Figure UnitFigure() {
  Figure fig({.width_mm = 80, .height_mm = 60, .dpi = 100});
  Axes& ax = fig.At(0, 0);
  ax.x.min = 0.0;
  ax.x.max = 10.0;
  ax.y.min = 0.0;
  ax.y.max = 1.0;
  return fig;
}

TEST(AxesLayout, DataCornersMapToThePlotCorners) {
  const FigureLayout lay = ComputeLayout(UnitFigure());
  const AxesLayout& a = lay.axes[0];
  EXPECT_DOUBLE_EQ(a.ToFigure(0.0, 0.0).x_pt, a.plot.x_pt);
  EXPECT_DOUBLE_EQ(a.ToFigure(0.0, 0.0).y_pt, a.plot.bottom());  // y up in data, down on the page
  EXPECT_DOUBLE_EQ(a.ToFigure(10.0, 1.0).x_pt, a.plot.right());
  EXPECT_DOUBLE_EQ(a.ToFigure(10.0, 1.0).y_pt, a.plot.y_pt);
  EXPECT_DOUBLE_EQ(a.ToFigure(5.0, 0.5).x_pt, a.plot.x_pt + a.plot.width_pt / 2);
  EXPECT_NEAR(lay.pixels_per_point, 100.0 / 72.0, 1e-12);
  EXPECT_NEAR(lay.width_pt, 80.0 * 72.0 / 25.4, 1e-9);
}

TEST(AxesLayout, LogAxisPutsTheGeometricMeanInTheMiddle) {
  Figure fig = UnitFigure();
  fig.At(0, 0).x.scale = Scale::kLog;
  fig.At(0, 0).x.min = 1.0;
  fig.At(0, 0).x.max = 100.0;
  const AxesLayout a = ComputeLayout(fig).axes[0];
  EXPECT_NEAR(a.XToFigure(10.0), a.plot.x_pt + a.plot.width_pt / 2, 1e-9);
  EXPECT_TRUE(std::isnan(a.XToFigure(-1.0)));
}

TEST(AxesLayout, AutoLimitsAddAMarginAroundTheData) {
  Figure fig({.width_mm = 80, .height_mm = 60});
  fig.At(0, 0).Add(Line{.x = {0, 10}, .y = {-1, 1}});
  const AxesLayout a = ComputeLayout(fig).axes[0];
  EXPECT_NEAR(a.x_lo, -0.5, 1e-12);
  EXPECT_NEAR(a.x_hi, 10.5, 1e-12);
  EXPECT_NEAR(a.y_lo, -1.1, 1e-12);
  EXPECT_NEAR(a.y_hi, 1.1, 1e-12);
}

TEST(AxesLayout, HeatmapLimitsAreTight) {
  Figure fig({.width_mm = 80, .height_mm = 60});
  fig.At(0, 0).Add(Heatmap{.nx = 2, .ny = 2, .values = {0, 1, 2, 3}, .x_min = -1, .x_max = 3});
  const AxesLayout a = ComputeLayout(fig).axes[0];
  EXPECT_EQ(a.x_lo, -1.0);
  EXPECT_EQ(a.x_hi, 3.0);
  EXPECT_EQ(a.y_lo, 0.0);
  EXPECT_EQ(a.y_hi, 1.0);
}

TEST(AxesLayout, EqualAspectGivesOneDataUnitTheSameLengthOnBothAxes) {
  Figure fig({.width_mm = 120, .height_mm = 60});
  Axes& ax = fig.At(0, 0);
  ax.equal_aspect = true;
  ax.x.min = -1, ax.x.max = 1, ax.y.min = -1, ax.y.max = 1;
  const AxesLayout a = ComputeLayout(fig).axes[0];
  EXPECT_NEAR(a.plot.width_pt, a.plot.height_pt, 1e-9);
}

// A crowded figure: long scientific tick labels, long axis labels, titles, colorbars, 2×2 panels.
Figure CrowdedFigure(double font_size_pt = 10) {
  Figure fig({.width_mm = 160, .height_mm = 110, .font_size_pt = font_size_pt}, 2, 2);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) {
      Axes& ax = fig.At(r, c);
      ax.x.label = "angular velocity θ\u0307 (rad s<sup>\u22121</sup>)";
      ax.y.label = "current I<sub>1</sub> (A)";
      ax.title = "Panel title";
      ax.Add(Line{.x = {-123456.0, 987654.0}, .y = {-0.000123, 0.000456}});
      if (c == 1) {
        ax.Add(Heatmap{.nx = 2,
                       .ny = 1,
                       .values = {0, 7},
                       .x_min = 0,
                       .x_max = 1e5,
                       .mapping = Heatmap::Mapping::kCategorical,
                       .label = "period"});
        ax.colorbar.show = true;
      }
      if (r == 1) ax.x.scale = Scale::kLog, ax.x.min = 1e-3, ax.x.max = 1e7;
    }
  }
  return fig;
}

TEST(Layout, TextBoxesLieInsideTheFigureAndOffEveryPlotArea) {
  for (double size : {6.0, 8.0, 10.0, 12.0, 14.0}) {
    SCOPED_TRACE(size);
    const FigureLayout lay = ComputeLayout(CrowdedFigure(size));
    const Rect page{0, 0, lay.width_pt, lay.height_pt};
    for (const AxesLayout& a : lay.axes) {
      ASSERT_FALSE(a.texts.empty());
      EXPECT_GT(a.plot.width_pt, 20.0);
      EXPECT_GT(a.plot.height_pt, 20.0);
      for (const PlacedText& t : a.texts) {
        EXPECT_TRUE(page.Contains(t.box)) << t.role << " " << t.markup;
        EXPECT_TRUE(a.cell.Contains(t.box)) << t.role << " " << t.markup;
        for (const AxesLayout& other : lay.axes) {
          EXPECT_FALSE(t.box.Intersects(other.plot)) << t.role << " " << t.markup;
          if (other.has_colorbar) {
            EXPECT_FALSE(t.box.Intersects(other.colorbar)) << t.role;
          }
        }
      }
    }
  }
}

TEST(Layout, TextBoxesOfAPanelDoNotOverlapEachOther) {
  for (double size : {6.0, 8.0, 10.0, 12.0, 14.0}) {
    SCOPED_TRACE(size);
    const FigureLayout lay = ComputeLayout(CrowdedFigure(size));
    for (const AxesLayout& a : lay.axes) {
      for (std::size_t i = 0; i < a.texts.size(); ++i) {
        for (std::size_t j = i + 1; j < a.texts.size(); ++j) {
          EXPECT_FALSE(a.texts[i].box.Intersects(a.texts[j].box))
              << a.texts[i].role << " '" << a.texts[i].markup << "' vs " << a.texts[j].role << " '"
              << a.texts[j].markup << "'";
        }
      }
    }
  }
}

// A two-line title wider than its plot (the period maps' settings line) stays clear of the panel
// label and inside its cell.
TEST(Layout, AWideTitleKeepsClearOfThePanelLabel) {
  Figure fig({.width_mm = 160, .height_mm = 80}, 1, 2);
  for (int c = 0; c < 2; ++c) {
    Axes& ax = fig.At(0, c);
    ax.title =
        "φ = 0, α = π/10\n<span size='small'>(θ<sub>0</sub>, θ\u0307<sub>0</sub>) = (0.57, 5), "
        "300 + 64 T, tol 0.001 rad</span>";
    ax.Add(Heatmap{
        .nx = 2, .ny = 2, .values = {0, 1, 2, 3}, .mapping = Heatmap::Mapping::kCategorical});
    ax.colorbar.show = true;
  }
  const FigureLayout lay = ComputeLayout(fig);
  for (const AxesLayout& a : lay.axes) {
    const PlacedText* title = nullptr;
    const PlacedText* panel = nullptr;
    for (const PlacedText& t : a.texts) {
      if (t.role == "title") title = &t;
      if (t.role == "panel") panel = &t;
    }
    ASSERT_NE(title, nullptr);
    ASSERT_NE(panel, nullptr);
    EXPECT_FALSE(title->box.Intersects(panel->box));
    EXPECT_TRUE(a.cell.Contains(title->box));
  }
}

TEST(Layout, CrowdedTickLabelsAreThinnedNotOverlapped) {
  Figure fig({.width_mm = 30, .height_mm = 30, .font_size_pt = 9});
  fig.At(0, 0).x.min = 123456.0;
  fig.At(0, 0).x.max = 123999.0;
  const AxesLayout a = ComputeLayout(fig).axes[0];
  std::size_t shown = 0;
  for (const PlacedText& t : a.texts) shown += t.role == "xtick";
  EXPECT_LT(shown, a.x_ticks.major.size());
  EXPECT_GE(shown, 1u);
}

TEST(Layout, PanelLabelsReadAThenBInRowMajorOrder) {
  Figure fig({}, 1, 2);
  const FigureLayout lay = ComputeLayout(fig);
  auto panel = [](const AxesLayout& a) {
    for (const PlacedText& t : a.texts)
      if (t.role == "panel") return t;
    return PlacedText{};
  };
  EXPECT_EQ(panel(lay.axes[0]).markup, "(a)");
  EXPECT_EQ(panel(lay.axes[1]).markup, "(b)");
  EXPECT_LT(panel(lay.axes[0]).box.x_pt, lay.axes[0].plot.x_pt);
}

TEST(Text, GreekAndCombiningDotMeasureWiderThanTheBareLetter) {
  const TextExtent bare = MeasureText("θ", "DejaVu Sans", {10.0, false});
  const TextExtent dotted =
      MeasureText("θ\u0307 (s<sup>\u22121</sup>)", "DejaVu Sans", {10.0, false});
  EXPECT_GT(bare.width_pt, 3.0);
  EXPECT_GT(dotted.width_pt, bare.width_pt);
  EXPECT_THROW(MeasureText("I<sub>1", "DejaVu Sans", {10.0, false}), std::invalid_argument);
}

}  // namespace
}  // namespace magpend::plot
