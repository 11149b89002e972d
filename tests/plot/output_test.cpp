// File outputs: PNG, SVG and PDF parse, are deterministic, and are written atomically.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "renderers/plot/output.hpp"
#include "tests/testing/scratch_dir.hpp"

namespace magpend::plot {
namespace {

namespace fs = std::filesystem;

// A figure touching every artist kind and every text path (markup, rotation, colorbar, legend).
Figure Sample() {
  Figure fig({.width_mm = 120, .height_mm = 60}, 1, 2);
  Axes& a = fig.At(0, 0);
  std::vector<double> t, th, lo, hi;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(i * 0.05);
    th.push_back(std::sin(t.back()));
    lo.push_back(th.back() - 0.2);
    hi.push_back(th.back() + 0.2);
  }
  a.Add(FilledBand{.x = t, .y_low = lo, .y_high = hi, .label = "band"});
  a.Add(Line{.x = t, .y = th, .label = "θ"});
  a.Add(Stem{.x = {1, 2, 3}, .y = {0.5, -0.5, 0.25}, .label = "stem"});
  a.Add(Scatter{.x = {4, 5}, .y = {0.1, -0.1}, .shape = MarkerShape::kCross, .label = "×"});
  a.Add(Text{.markup = "I<sub>1</sub> = 1 A", .x = 0.05, .y = 0.05, .coords = Coords::kAxes});
  a.x.label = "t (s)";
  a.y.label = "θ\u0307 (rad s<sup>\u22121</sup>)";
  a.legend = LegendLocation::kUpperRight;
  a.grid = true;
  Axes& b = fig.At(0, 1);
  b.Add(Heatmap{
      .nx = 3, .ny = 2, .values = {0, 1, 2, 3, 4, 5}, .y_min = 1, .y_max = 100, .label = "value"});
  b.colorbar.show = true;
  b.y.scale = Scale::kLog;
  b.y.min = 0.1, b.y.max = 100;
  return fig;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Quote(const fs::path& p) {
  std::string s = "'";
  s.append(p.string());
  s.append("'");
  return s;
}

TEST(Output, RenderingTwiceGivesIdenticalBytesInEveryFormat) {
  const Figure fig = Sample();
  for (OutputFormat f : {OutputFormat::kPng, OutputFormat::kSvg, OutputFormat::kPdf}) {
    const std::string a = RenderToBytes(fig, f);
    const std::string b = RenderToBytes(fig, f);
    EXPECT_GT(a.size(), 500u);
    EXPECT_TRUE(a == b) << "format " << static_cast<int>(f);
  }
}

TEST(Output, SvgBytesDoNotDependOnWhatWasDrawnBefore) {
  // cairo numbers SVG surfaces process-wide; the renderer renumbers them per document.
  const std::string first = RenderToBytes(Sample(), OutputFormat::kSvg);
  (void)RenderToBytes(Sample(), OutputFormat::kPdf);
  (void)RenderToBytes(Sample(), OutputFormat::kSvg);
  EXPECT_TRUE(first == RenderToBytes(Sample(), OutputFormat::kSvg));
  EXPECT_NE(first.find("id=\"surface1\""), std::string::npos);
}

TEST(Output, PngBytesDecodeToTheRasterDrawn) {
  const Figure fig = Sample();
  const RasterImage direct = RenderToRaster(fig);
  const RasterImage decoded = DecodePng(RenderToBytes(fig, OutputFormat::kPng));
  EXPECT_EQ(direct.width, decoded.width);
  EXPECT_EQ(direct.height, decoded.height);
  EXPECT_TRUE(direct.pixels == decoded.pixels);
}

TEST(Output, PdfHasOnePageAndRendersWithPoppler) {
  const test::ScratchDir scratch("plot");
  const fs::path pdf = scratch / "sample.pdf";
  Save(Sample(), pdf);
  const fs::path info = scratch / "pdfinfo.txt";
  ASSERT_EQ(std::system(("pdfinfo " + Quote(pdf) + " > " + Quote(info)).c_str()), 0);
  const std::string text = Slurp(info);
  EXPECT_NE(text.find("\nPages:           1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("magpend"), std::string::npos) << text;
  const fs::path stem = scratch / "poppler";
  ASSERT_EQ(
      std::system(("pdftoppm -png -r 72 -singlefile " + Quote(pdf) + " " + Quote(stem)).c_str()),
      0);
  const RasterImage page = ReadPng(stem.string() + ".png");
  EXPECT_NEAR(page.width, 120 / 25.4 * 72, 2);
  EXPECT_NEAR(page.height, 60 / 25.4 * 72, 2);
}

TEST(Output, SvgIsWellFormedXml) {
  const test::ScratchDir scratch("plot");
  const std::string svg = RenderToBytes(Sample(), OutputFormat::kSvg);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  const fs::path path = scratch / "sample.svg";
  Save(Sample(), path);
  if (fs::exists("/usr/bin/xmllint")) {
    EXPECT_EQ(std::system(("/usr/bin/xmllint --noout " + Quote(path)).c_str()), 0);
  }
}

TEST(Output, SaveChoosesTheFormatByExtensionAndLeavesNoTemporaryFile) {
  const test::ScratchDir scratch("plot");
  const fs::path dir = scratch / "nested/deeper";
  for (const char* name : {"f.png", "f.SVG", "f.pdf"}) {
    const fs::path p = dir / name;
    Save(Sample(), p);
    const std::string bytes = Slurp(p);
    ASSERT_GT(bytes.size(), 8u);
    if (p.extension() == ".png") {
      EXPECT_EQ(bytes.substr(1, 3), "PNG");
    }
    if (p.extension() == ".SVG") {
      EXPECT_EQ(bytes.substr(0, 5), "<?xml");
    }
    if (p.extension() == ".pdf") {
      EXPECT_EQ(bytes.substr(0, 5), "%PDF-");
    }
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(Output, UnknownExtensionIsAnError) {
  const test::ScratchDir scratch("plot");
  EXPECT_THROW(Save(Sample(), scratch / "f.jpg"), PlotError);
  EXPECT_FALSE(fs::exists(scratch / "f.jpg"));
}

TEST(Output, InvalidFigureIsAnErrorThatSaysWhy) {
  Figure fig;
  fig.At(0, 0).Add(Line{.x = {1, 2, 3}, .y = {1, 2}});
  try {
    RenderToBytes(fig, OutputFormat::kPng);
    FAIL() << "no throw";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("differ in length"), std::string::npos) << e.what();
  }
}

TEST(Output, HeatmapAtZeroOnALogAxisIsAnError) {
  Figure fig;
  fig.At(0, 0).y.scale = Scale::kLog;
  fig.At(0, 0).Add(Heatmap{.nx = 1, .ny = 1, .values = {1}});
  EXPECT_THROW(RenderToBytes(fig, OutputFormat::kPng), PlotError);
}

TEST(Output, MalformedMarkupIsAnErrorNamingTheText) {
  Figure fig;
  fig.At(0, 0).x.label = "I<sub>1 (A)";
  try {
    RenderToBytes(fig, OutputFormat::kSvg);
    FAIL() << "no throw";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("I<sub>1 (A)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace magpend::plot

namespace magpend::plot {
namespace {

TEST(Output, ADenseScatterInAPdfIsAnImageThatLooksLikeThePng) {
  // 60 000 markers (above the rasterisation threshold) on the left half of [0, 1]²: the PDF embeds
  // them as an image; rendered back by poppler it shows ink on the left and paper on the right.
  Figure fig({.width_mm = 60, .height_mm = 45, .dpi = 144});
  Scatter s{.shape = MarkerShape::kCircle, .size_pt = 2.0, .color = colors::kBlack};
  for (int k = 0; k < 60000; ++k) {
    s.x.push_back(0.05 + 0.35 * (k % 300) / 300.0);
    s.y.push_back(0.05 + 0.9 * (k / 300) / 200.0);
  }
  fig.At(0, 0).Add(s);
  fig.At(0, 0).x.min = 0, fig.At(0, 0).x.max = 1, fig.At(0, 0).y.min = 0, fig.At(0, 0).y.max = 1;
  const test::ScratchDir scratch("plot");
  const fs::path pdf = scratch / "dense.pdf";
  Save(fig, pdf);
  EXPECT_LT(fs::file_size(pdf), 400000u) << "markers should be one image, not 60 000 paths";
  const fs::path stem = scratch / "dense";
  ASSERT_EQ(
      std::system(("pdftoppm -png -r 144 -singlefile " + Quote(pdf) + " " + Quote(stem)).c_str()),
      0);
  const RasterImage got = ReadPng(stem.string() + ".png");
  const FigureLayout lay = ComputeLayout(fig);
  const auto pixel = [&](double x, double y) {
    const Point p = lay.axes[0].ToFigure(x, y);
    return got.At(static_cast<int>(p.x_pt * 2), static_cast<int>(p.y_pt * 2)) & 0xFFFFFF;
  };
  EXPECT_EQ(pixel(0.2, 0.5), 0x000000u);
  EXPECT_EQ(pixel(0.75, 0.5), 0xFFFFFFu);
}

}  // namespace
}  // namespace magpend::plot
