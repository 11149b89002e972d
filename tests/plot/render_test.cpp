// Pixel tests: what the layout says is where the pixels are.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "renderers/plot/output.hpp"

namespace magpend::plot {
namespace {

Figure UnitAxes() {
  Figure fig({.width_mm = 60, .height_mm = 50, .dpi = 150});
  Axes& ax = fig.At(0, 0);
  ax.x.min = 0, ax.x.max = 1, ax.y.min = 0, ax.y.max = 1;
  return fig;
}

std::uint32_t PixelAt(const RasterImage& img, const FigureLayout& lay, Point p) {
  const int x = static_cast<int>(std::floor(p.x_pt * lay.pixels_per_point));
  const int y = static_cast<int>(std::floor(p.y_pt * lay.pixels_per_point));
  return img.At(x, y);
}

constexpr RenderOptions kNoText{.draw_text = false};

TEST(Pixels, HorizontalLineLandsOnItsMappedRow) {
  Figure fig = UnitAxes();
  fig.At(0, 0).Add(Line{.x = {0, 1}, .y = {0.5, 0.5}, .color = Rgba{1, 0, 0, 1}, .width_pt = 3});
  const FigureLayout lay = ComputeLayout(fig);
  const RasterImage img = RenderToRaster(fig, kNoText);
  const AxesLayout& a = lay.axes[0];
  for (double x : {0.1, 0.5, 0.9}) {
    EXPECT_EQ(PixelAt(img, lay, a.ToFigure(x, 0.5)), 0xffff0000u) << x;
    EXPECT_EQ(PixelAt(img, lay, a.ToFigure(x, 0.6)), 0xffffffffu) << x;
    EXPECT_EQ(PixelAt(img, lay, a.ToFigure(x, 0.4)), 0xffffffffu) << x;
  }
}

TEST(Pixels, CheckerboardHeatmapShowsFourColoursAtQuadrantCentres) {
  Figure fig = UnitAxes();
  CategoricalPalette four{{Rgba{1, 0, 0, 1}, Rgba{0, 1, 0, 1}, Rgba{0, 0, 1, 1}, Rgba{1, 1, 0, 1}},
                          {"r", "g", "b", "y"}};
  fig.At(0, 0).Add(Heatmap{.nx = 2,
                           .ny = 2,
                           .values = {0, 1, 2, 3},
                           .mapping = Heatmap::Mapping::kCategorical,
                           .palette = four});
  const FigureLayout lay = ComputeLayout(fig);
  const RasterImage img = RenderToRaster(fig, kNoText);
  const AxesLayout& a = lay.axes[0];
  EXPECT_EQ(PixelAt(img, lay, a.ToFigure(0.25, 0.25)), 0xffff0000u);  // values[0]: bottom-left
  EXPECT_EQ(PixelAt(img, lay, a.ToFigure(0.75, 0.25)), 0xff00ff00u);  // values[1]: bottom-right
  EXPECT_EQ(PixelAt(img, lay, a.ToFigure(0.25, 0.75)), 0xff0000ffu);  // values[2]: top-left
  EXPECT_EQ(PixelAt(img, lay, a.ToFigure(0.75, 0.75)), 0xffffff00u);  // values[3]: top-right
}

TEST(Pixels, ContinuousHeatmapUsesViridisEnds) {
  Figure fig = UnitAxes();
  fig.At(0, 0).Add(Heatmap{.nx = 2, .ny = 1, .values = {-3.0, 5.0}});
  const FigureLayout lay = ComputeLayout(fig);
  const RasterImage img = RenderToRaster(fig, kNoText);
  EXPECT_EQ(PixelAt(img, lay, lay.axes[0].ToFigure(0.25, 0.5)), ToArgb32(Viridis().At(0.0)));
  EXPECT_EQ(PixelAt(img, lay, lay.axes[0].ToFigure(0.75, 0.5)), ToArgb32(Viridis().At(1.0)));
}

TEST(Pixels, FilledCircleMarkerHasItsColourAtTheCentre) {
  Figure fig = UnitAxes();
  fig.At(0, 0).Add(Scatter{.x = {0.3},
                           .y = {0.7},
                           .shape = MarkerShape::kCircle,
                           .size_pt = 8,
                           .color = Rgba{0, 0, 1, 1}});
  const FigureLayout lay = ComputeLayout(fig);
  const RasterImage img = RenderToRaster(fig, kNoText);
  EXPECT_EQ(PixelAt(img, lay, lay.axes[0].ToFigure(0.3, 0.7)), 0xff0000ffu);
  EXPECT_EQ(PixelAt(img, lay, lay.axes[0].ToFigure(0.5, 0.7)), 0xffffffffu);
}

TEST(Pixels, FilledBandCoversTheRegionBetweenItsCurves) {
  Figure fig = UnitAxes();
  fig.At(0, 0).Add(FilledBand{
      .x = {0, 1}, .y_low = {0.2, 0.2}, .y_high = {0.4, 0.4}, .color = Rgba{0, 1, 0, 1}});
  const FigureLayout lay = ComputeLayout(fig);
  const RasterImage img = RenderToRaster(fig, kNoText);
  EXPECT_EQ(PixelAt(img, lay, lay.axes[0].ToFigure(0.5, 0.3)), 0xff00ff00u);
  EXPECT_EQ(PixelAt(img, lay, lay.axes[0].ToFigure(0.5, 0.5)), 0xffffffffu);
}

TEST(Pixels, ArtistsAreClippedToThePlotArea) {
  Figure fig = UnitAxes();
  fig.At(0, 0).Add(Line{.x = {-1, 2}, .y = {0.5, 0.5}, .color = Rgba{1, 0, 0, 1}, .width_pt = 3});
  const FigureLayout lay = ComputeLayout(fig);
  const RasterImage img = RenderToRaster(fig, kNoText);
  const Point outside{lay.axes[0].plot.right() + 2.0, lay.axes[0].YToFigure(0.5)};
  EXPECT_EQ(PixelAt(img, lay, outside), 0xffffffffu);
}

TEST(Pixels, EquivalentConstructionsGiveIdenticalPngBytes) {
  // Fixed limits vs the same limits found from the data with no margin; one Scatter of two points
  // vs two Scatters of one.
  Figure a = UnitAxes();
  a.At(0, 0).Add(Scatter{.x = {0.2, 0.8}, .y = {0.2, 0.8}});
  Figure b({.width_mm = 60, .height_mm = 50, .dpi = 150});
  b.At(0, 0).x.margin = 0.0;
  b.At(0, 0).y.margin = 0.0;
  b.At(0, 0).Add(Line{.x = {0, 1}, .y = {0, 1}, .color = colors::kTransparent});
  b.At(0, 0).Add(Scatter{.x = {0.2}, .y = {0.2}});
  b.At(0, 0).Add(Scatter{.x = {0.8}, .y = {0.8}});
  EXPECT_EQ(RenderToBytes(a, OutputFormat::kPng, kNoText),
            RenderToBytes(b, OutputFormat::kPng, kNoText));
}

TEST(Pixels, ImageSizeFollowsMillimetresAndDpi) {
  const RasterImage img = RenderToRaster(UnitAxes());
  EXPECT_EQ(img.width, static_cast<int>(std::lround(60 / 25.4 * 150)));
  EXPECT_EQ(img.height, static_cast<int>(std::lround(50 / 25.4 * 150)));
}

// Not a benchmark (no timing assertion): a million-point line and a megapixel heatmap render.
TEST(Scale, MillionPointLineAndMegapixelHeatmapRender) {
  Figure fig({.width_mm = 160, .height_mm = 80, .dpi = 200}, 1, 2);
  Line line;
  const std::size_t n = 1'000'000;
  line.x.resize(n);
  line.y.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    line.x[i] = static_cast<double>(i) * 1e-4;
    line.y[i] = std::sin(line.x[i]) * std::exp(-line.x[i] / 50);
  }
  fig.At(0, 0).Add(std::move(line));
  Heatmap h{.nx = 1000, .ny = 1000};
  h.values.resize(h.nx * h.ny);
  for (std::size_t j = 0; j < h.ny; ++j)
    for (std::size_t i = 0; i < h.nx; ++i)
      h.values[j * h.nx + i] = std::sin(i * 0.01) * std::cos(j * 0.02);
  fig.At(0, 1).Add(std::move(h));
  fig.At(0, 1).colorbar.show = true;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string png = RenderToBytes(fig, OutputFormat::kPng);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("render_ms", std::to_string(ms));
  std::printf("1e6-point line + 1000x1000 heatmap → PNG in %.0f ms\n", ms);
  EXPECT_GT(png.size(), 1000u);
}

}  // namespace
}  // namespace magpend::plot

namespace magpend::plot {
namespace {

// Every inked pixel outside the plot frame and its ticks belongs to a measured text box: what the
// layout measured is what the PNG draws, sub- and superscripts included.
TEST(Pixels, TextInkStaysInsideItsMeasuredBox) {
  Figure fig({.width_mm = 70, .height_mm = 50, .dpi = 200});
  Axes& ax = fig.At(0, 0);
  ax.Add(Line{.x = {0, 1e-4}, .y = {1e5, 3e5}});
  ax.x.label = "I<sub>1</sub> (A)";
  ax.y.label = "θ\u0307 (rad s<sup>\u22121</sup>)";
  ax.title = "I<sub>2</sub><sup>2</sup> = 1 A<sup>2</sup>";
  const FigureLayout lay = ComputeLayout(fig);
  const RasterImage img = RenderToRaster(fig);
  const AxesLayout& a = lay.axes[0];
  const double s = lay.pixels_per_point;
  auto inside = [&](const Rect& r, double px, double py, double slack_px) {
    return px >= r.x_pt * s - slack_px && px <= r.right() * s + slack_px &&
           py >= r.y_pt * s - slack_px && py <= r.bottom() * s + slack_px;
  };
  const Rect frame{a.plot.x_pt - a.tick_length_pt, a.plot.y_pt, a.plot.width_pt + a.tick_length_pt,
                   a.plot.height_pt + a.tick_length_pt};
  int stray = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (img.At(x, y) == 0xffffffffu) continue;
      const double px = x + 0.5, py = y + 0.5;
      if (inside(frame, px, py, 2.0)) continue;
      bool in_text = false;
      for (const PlacedText& t : a.texts) in_text = in_text || inside(t.box, px, py, 1.0);
      if (!in_text && stray < 5) ADD_FAILURE() << "stray ink at pixel " << x << "," << y;
      stray += !in_text;
    }
  }
  EXPECT_EQ(stray, 0);
  if (stray > 0) {
    for (const PlacedText& t : a.texts)
      ADD_FAILURE() << t.role << " box px " << t.box.x_pt * s << "," << t.box.y_pt * s << " "
                    << t.box.width_pt * s << "x" << t.box.height_pt * s;
    Save(fig, std::filesystem::temp_directory_path() / "plot_text_ink.png");
  }
}

}  // namespace
}  // namespace magpend::plot
