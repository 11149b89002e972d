// Figures from experiment outputs: what each figure kind draws, by value; files and composites.
#include <filesystem>
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "core/io/csv.hpp"
#include "pipeline/cli/runner.hpp"
#include "renderers/figures/figures.hpp"
#include "renderers/figures/panels.hpp"
#include "tests/testing/scratch_dir.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;

class Figures : public ::testing::Test {
 protected:
  RunOutcome Run(const std::string& yaml) { return RunExperiment(ParseSpec(yaml, "t.yaml"), dir_); }
  test::ScratchDir scratch_{"fig"};
  const fs::path dir_ = scratch_.path();
};

const char* kPotential = R"(id: pot
model: 1
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: potential, points: 201, theta_min_rad: -pi/2, theta_max_rad: pi/2}
render: {formats: [png, svg, pdf]}
)";

template <class T>
std::vector<const T*> ArtistsOf(const plot::Axes& ax) {
  std::vector<const T*> out;
  for (const auto& a : ax.artists())
    if (const T* t = std::get_if<T>(&a)) out.push_back(t);
  return out;
}

TEST_F(Figures, ThePotentialFigureDrawsTheCurveAndMarksEveryExtremum) {
  const RunOutcome o = Run(kPotential);
  ASSERT_TRUE(o.ok) << o.message;
  plot::Axes ax;
  {
    const RenderSpec rs = figures::RenderFromJson(o.result["render"]);
    figures::BuildPanel(o.directory, o.result, rs, rs.figures.at(0), &ax);
  }
  const auto lines = ArtistsOf<plot::Line>(ax);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]->x.size(), 201u);
  // U is drawn in mJ.
  const Table pot = ReadCsv(o.directory / "data" / "potential.csv");
  EXPECT_DOUBLE_EQ(lines[0]->y[100], pot.rows[100][1] * 1e3);
  const auto scatters = ArtistsOf<plot::Scatter>(ax);
  ASSERT_EQ(scatters.size(), 2u);
  EXPECT_EQ(scatters[0]->x.size(), 3u);  // three minima: tristable
  EXPECT_EQ(scatters[1]->x.size(), 2u);  // two maxima
  EXPECT_NE(ax.title.find("I<sub>1</sub> = 1 A"), std::string::npos) << ax.title;
}

TEST_F(Figures, EveryRequestedFormatIsWrittenAndListedInTheResult) {
  const RunOutcome o = Run(kPotential);
  ASSERT_TRUE(o.ok) << o.message;
  EXPECT_EQ(o.result["figures"], (nlohmann::json{"pot.png", "pot.svg", "pot.pdf"}));
  for (const char* f : {"pot.png", "pot.svg", "pot.pdf"})
    EXPECT_GT(fs::file_size(o.directory / f), 1000u) << f;
  const std::string cmd =
      "pdfinfo " + (o.directory / "pot.pdf").string() + " | grep -q 'Pages: *1'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

TEST_F(Figures, TheSweepFigureSplitsStableAndUnstableRootsAndDrawsTheApproximations) {
  const RunOutcome o = Run(R"(id: sweep
model: 1
drive: {kind: constant, current_1_a: 1}
analysis: {kind: equilibrium_sweep, from_a: 0.5, to_a: 1.5, count: 11}
render: {formats: [png]}
)");
  ASSERT_TRUE(o.ok) << o.message;
  plot::Axes ax;
  {
    const RenderSpec rs = figures::RenderFromJson(o.result["render"]);
    figures::BuildPanel(o.directory, o.result, rs, rs.figures.at(0), &ax);
  }
  const auto scatters = ArtistsOf<plot::Scatter>(ax);
  ASSERT_EQ(scatters.size(), 2u);
  EXPECT_EQ(scatters[0]->x.size(), 33u);  // 11 points × 3 stable roots (five equilibria, tristable)
  EXPECT_EQ(scatters[1]->x.size(), 22u);            // 11 points × 2 saddles
  EXPECT_EQ(ArtistsOf<plot::Line>(ax).size(), 5u);  // θa, θb, θo, θc, θd of Eq. (13)
  EXPECT_EQ(ax.x.label, "I<sub>2</sub> (A)");
}

TEST_F(Figures, TheEigenvalueFigureDrawsBothRealPartsOfEveryEquilibrium) {
  const RunOutcome o = Run(R"(id: eig
model: 1
drive: {kind: constant, current_1_a: 1}
analysis: {kind: equilibrium_sweep, from_a: 0.5, to_a: 1.5, count: 11}
render: {figure: eigenvalues, formats: [svg]}
)");
  ASSERT_TRUE(o.ok) << o.message;
  plot::Axes ax;
  {
    const RenderSpec rs = figures::RenderFromJson(o.result["render"]);
    figures::BuildPanel(o.directory, o.result, rs, rs.figures.at(0), &ax);
  }
  const auto scatters = ArtistsOf<plot::Scatter>(ax);
  ASSERT_EQ(scatters.size(), 2u);
  EXPECT_EQ(scatters[0]->x.size() + scatters[1]->x.size(), 2u * 55u);
  for (double re : scatters[0]->y) EXPECT_LT(re, 0.0);  // stable: both real parts negative
  EXPECT_TRUE(fs::exists(o.directory / "eig.svg"));
  EXPECT_FALSE(fs::exists(o.directory / "eig.png"));
}

TEST_F(Figures, ACompositeDrawsItsPanelsFromTheirOutputsAndFailsClearlyWithoutThem) {
  const ExperimentSpec comp = ParseSpec(R"(id: both
caption: "panels a and b"
compose: {panels: [pot, pot2], columns: 2}
render: {formats: [png]}
)",
                                        "c.yaml");
  RunOutcome missing = RunExperiment(comp, dir_);
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(missing.message.find("panel 'pot' has no result"), std::string::npos)
      << missing.message;
  ASSERT_TRUE(Run(kPotential).ok);
  std::string second = kPotential;
  second.replace(second.find("id: pot"), 7, "id: pot2");
  ASSERT_TRUE(Run(second).ok);
  const RunOutcome o = RunExperiment(comp, dir_);
  ASSERT_TRUE(o.ok) << o.message;
  EXPECT_EQ(o.result["caption"], "panels a and b");
  EXPECT_TRUE(fs::exists(dir_ / "both" / "both.png"));
  const nlohmann::json saved = nlohmann::json::parse(ReadFile(dir_ / "both" / "result.json"));
  EXPECT_EQ(saved["kind"], "composite");
  EXPECT_EQ(saved["figures"][0], "both.png");
}

TEST_F(Figures, SpecColoursReplaceTheSeriesColoursInOrder) {
  std::string yaml = kPotential;
  yaml.replace(yaml.find("render: {formats: [png, svg, pdf]}"), 34,
               "render: {formats: [png], colors: ['#112233', '#ff0000']}");
  const RunOutcome o = Run(yaml);
  ASSERT_TRUE(o.ok) << o.message;
  plot::Axes ax;
  {
    const RenderSpec rs = figures::RenderFromJson(o.result["render"]);
    figures::BuildPanel(o.directory, o.result, rs, rs.figures.at(0), &ax);
  }
  EXPECT_EQ(ArtistsOf<plot::Line>(ax)[0]->color, plot::FromHex(0x112233));
  EXPECT_EQ(ArtistsOf<plot::Scatter>(ax)[1]->color, plot::FromHex(0xFF0000));
}

TEST_F(Figures, RenderSettingsSurviveTheRoundTripThroughResultJson) {
  RenderSpec r;
  r.figures = {"eigenvalues"};
  r.x_min = -1;
  r.y_label = "λ";
  r.formats = {"pdf"};
  const RenderSpec back = figures::RenderFromJson(figures::RenderToJson(r));
  EXPECT_EQ(back.figures, std::vector<std::string>{"eigenvalues"});
  EXPECT_EQ(back.x_min, -1);
  EXPECT_TRUE(std::isnan(back.x_max));
  EXPECT_EQ(back.y_label, "λ");
  EXPECT_EQ(back.formats, std::vector<std::string>{"pdf"});
}

// The panel table is split by family of analysis kinds (renderers/figures/*_panels.cpp): a pair
// in two families' tables would be drawn by the first one found alone.
TEST(FigurePanels, EachPairOfAnalysisAndFigureKindIsInOneFamilysTableOnly) {
  std::set<std::pair<std::string, std::string>> pairs;
  std::size_t rows = 0;
  for (const figures::detail::PanelFamily family : figures::detail::PanelFamilies())
    for (const figures::detail::PanelEntry& e : family()) {
      ++rows;
      EXPECT_TRUE(pairs.insert({e.analysis, e.figure}).second) << e.analysis << ", " << e.figure;
      EXPECT_NE(e.build, nullptr) << e.analysis << ", " << e.figure;
      EXPECT_TRUE(figures::HasFigure(e.analysis, e.figure)) << e.analysis << ", " << e.figure;
    }
  EXPECT_EQ(rows, pairs.size());
  EXPECT_FALSE(pairs.empty());
}

}  // namespace
}  // namespace magpend
