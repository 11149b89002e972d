// The report end to end: tiny specs run into a folder, then index.html, report.pdf and
// manifest.json are written from it; failures show as boxes; the make rules and the quick profile.
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"
#include "fits/trajectory_fit.hpp"
#include "pipeline/cli/make_rules.hpp"
#include "pipeline/cli/runner.hpp"
#include "pipeline/kinds/registry.hpp"
#include "pipeline/spec/profile.hpp"
#include "pipeline/spec/spec.hpp"
#include "reports/build_report.hpp"
#include "reports/html_writer.hpp"
#include "reports/report.hpp"
#include "reports/sha256.hpp"
#include "tests/testing/scratch_dir.hpp"
#include "tests/testing/synthetic_log.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;

class Report : public ::testing::Test {
 protected:
  RunOutcome Run(const std::string& yaml) {
    return RunExperiment(ParseSpec(yaml, "t.yaml"), dir_ / "out");
  }
  test::ScratchDir scratch_{"report"};
  const fs::path dir_ = scratch_.path();
};

const char* kPotential = R"(id: fig04a
paper_figure: "4a"
title: "Potential"
caption: "Shape of the potential."
model: 1
drive: {kind: constant, current_1_a: -1, current_2_a: -1}
analysis: {kind: potential, points: 401}
render: {formats: [png, svg], width_mm: 60, height_mm: 45, dpi: 100}
)";

// A trajectory whose drive pushes it off: escapes, so the run fails with a message.
const char* kFailing = R"(id: fig05a
paper_figure: "5a"
model: 2
drive: {kind: constant, current_1_a: 0, current_2_a: 0}
solver: {max_steps: 3}
analysis: {kind: trajectory, initial_state: [0.5, 0], duration_s: 50}
render: {formats: [png]}
)";

TEST_F(Report, WritesThePageThePdfAndAManifestWhoseHashesMatch) {
  ASSERT_TRUE(Run(kPotential).ok);
  const RunOutcome bad = Run(kFailing);
  ASSERT_FALSE(bad.ok);
  ASSERT_TRUE(Run(R"(id: fig04
paper_figure: "4"
compose: {panels: [fig04a], columns: 1}
render: {formats: [png], width_mm: 80, height_mm: 60, dpi: 100}
)")
                  .ok);
  const ReportSummary s =
      WriteReport({.out_dir = dir_ / "out", .report_dir = dir_ / "report", .roles = ReportRoles()});
  EXPECT_EQ(s.experiments, 3);
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.missing, 19);  // paper figures with no experiment here
  EXPECT_GE(s.claims, 1);    // claim 1, from the potential
  EXPECT_GE(s.pdf_pages, 20);

  const std::string html = ReadFile(dir_ / "report" / "index.html");
  EXPECT_NE(html.find("Claims checklist"), std::string::npos);
  EXPECT_NE(html.find("id=\"claim-1\""), std::string::npos);
  EXPECT_NE(html.find("experiments/fig04a/fig04a.png"), std::string::npos);
  EXPECT_NE(html.find("experiments/fig04/fig04.png"), std::string::npos);
  // The failure is a visible box with the run's message, the missing figures boxes too.
  EXPECT_NE(html.find("class=\"failed\""), std::string::npos);
  EXPECT_NE(html.find("No experiment reproduces this figure"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  // The claims in words: three verdict columns, the potential's evidence read by a sentence and
  // no key of it on the page.
  EXPECT_TRUE(s.unread.empty()) << ::testing::PrintToString(s.unread);
  EXPECT_NE(html.find("<th scope=\"col\">experiment</th>"), std::string::npos);
  EXPECT_NE(html.find("Abstract"), std::string::npos);
  const auto result = nlohmann::json::parse(ReadFile(dir_ / "out" / "fig04a" / "result.json"));
  ASSERT_FALSE(result["claims"].empty());
  for (const auto& c : result["claims"]) {
    for (const auto& [key, value] : c["evidence"].items()) {
      if (key.find('_') != std::string::npos) {
        EXPECT_EQ(html.find(key), std::string::npos) << key;
      }
    }
  }
  EXPECT_EQ(html.find("EQUAT"), std::string::npos);

  const std::string pdf = ReadFile(dir_ / "report" / "report.pdf");
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  // Navigable: bookmarks, named destinations of the sections and figures, links, metadata.
  EXPECT_NE(pdf.find("/Outlines"), std::string::npos);
  EXPECT_NE(pdf.find("(Claims checklist)"), std::string::npos);
  EXPECT_NE(pdf.find("(Figure: "), std::string::npos);
  EXPECT_NE(pdf.find("/Subtype /Link"), std::string::npos);
  EXPECT_NE(pdf.find("/Author (The magpend developers)"), std::string::npos);
  if (std::system("command -v pdfinfo >/dev/null 2>&1") == 0) {
    const std::string dests = "pdfinfo -dests " + (dir_ / "report" / "report.pdf").string() +
                              " | grep -q '\"sec-claims\"'";
    EXPECT_EQ(std::system(dests.c_str()), 0);
  }
  const std::string cmd = "pdfinfo " + (dir_ / "report" / "report.pdf").string() + " >/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0);

  const auto manifest = nlohmann::json::parse(ReadFile(dir_ / "report" / "manifest.json"));
  int checked = 0;
  bool has_pdf = false;
  for (const auto& f : manifest["files"]) {
    const std::string bytes = ReadFile(dir_ / "report" / f["path"].get<std::string>());
    EXPECT_EQ(Sha256Hex(bytes), f["sha256"]) << f["path"];
    has_pdf |= f["path"] == "report.pdf";
    ++checked;
  }
  EXPECT_TRUE(has_pdf);
  EXPECT_GE(checked, 8);
  // Same results in, same report out.
  WriteReport({.out_dir = dir_ / "out", .report_dir = dir_ / "report2", .roles = ReportRoles()});
  EXPECT_EQ(ReadFile(dir_ / "report2" / "index.html"), html);
  EXPECT_EQ(ReadFile(dir_ / "report2" / "report.pdf"), pdf);
}

TEST_F(Report, MakeRulesFollowWhatEachSpecReads) {
  const ExperimentSpec a = ParseSpec(kPotential, "experiments/fig04a.yaml");
  const ExperimentSpec c = ParseSpec(R"(id: fig04
compose: {panels: ["fig04a:potential"], columns: 1}
)",
                                     "experiments/fig04.yaml");
  std::string why;
  const std::string mk = MakeRules({a, c}, {"experiments/fig04a.yaml", "experiments/fig04.yaml"},
                                   dir_ / "out", "quick", "build/magpend", &why);
  ASSERT_FALSE(mk.empty()) << why;
  const std::string out = (dir_ / "out").string();
  EXPECT_NE(mk.find(out + "/fig04/result.json: experiments/fig04.yaml $(MAGPEND) " + out +
                    "/fig04a/result.json"),
            std::string::npos)
      << mk;
  // Silent recipes that print one line each when they finish ("id: ok -> …"), for make -j.
  EXPECT_NE(mk.find("\t@$(MAGPEND) run --profile quick --out " + out + " experiments/fig04a.yaml"),
            std::string::npos)
      << mk;
  // Never run: forced. After a successful run: not forced.
  EXPECT_NE(mk.find("experiments/fig04a.yaml $(MAGPEND) magpend-force"), std::string::npos);
  ASSERT_TRUE(Run(kPotential).ok);
  const std::string after = MakeRules({a, c}, {"experiments/fig04a.yaml", "experiments/fig04.yaml"},
                                      dir_ / "out", "quick", "build/magpend", &why);
  EXPECT_EQ(after.find("experiments/fig04a.yaml $(MAGPEND) magpend-force"), std::string::npos);
  // A dependency outside the specs, and a path make cannot hold, are errors.
  EXPECT_TRUE(MakeRules({c}, {"experiments/fig04.yaml"}, dir_ / "out", "full", "m", &why).empty());
  EXPECT_NE(why.find("fig04a"), std::string::npos);
  EXPECT_TRUE(MakeRules({a}, {"my specs/fig04a.yaml"}, dir_ / "out", "full", "m", &why).empty());
  EXPECT_NE(why.find("spaces"), std::string::npos);
}

// The fit tables of the report, from a real fit's summary: the free parameters with both kinds of
// interval, the coil angles (held here), the log's offset, the interval method and the residual
// against the noise.
TEST(ReportFits, TheFitTableShowsOffsetCoilAnglesIntervalMethodAndResidualToNoise) {
  test::SyntheticRun run;
  run.offset_rad = 9.0;
  run.duration_s = 3.0;
  TrajectoryFitOptions o;
  o.free = {"beta"};
  o.segment_s = 1.0;
  o.intervals = "linearised";
  const TrajectoryFitResult r =
      FitTrajectories(ModelKind::kFitted, PaperParameters(), {test::MakeSyntheticLog(run)}, o);
  ASSERT_TRUE(r.ok) << r.message;
  // The summary as the fit kind writes it: the fit's own keys and the kind's (FitSummary).
  nlohmann::json summary = r.ToJson();
  summary["id"] = "fit_x";
  summary["sources"] = nlohmann::json::array();
  summary["against_rig_truth"] = nlohmann::json::object();
  report::Entry e;
  e.id = "fit_x";
  e.r = {{"status", "ok"}, {"model", "2"}, {"analysis", {{"kind", "fit"}, {"summary", summary}}}};
  e.role = report::RoleOf(ReportRoles(), "fit");
  const std::vector<report::Entry> entries = {e};
  const std::string html = report::WriteHtml(
      report::BuildReport(entries, report::CollectClaims(entries), "quick", "unused"));
  const auto at = html.find("fit_x");
  ASSERT_NE(at, std::string::npos);
  const std::string part = html.substr(at);
  for (const char* s : {"linearised", "α₁", "α₂", "(fixed)", "offset (rad)",
                        "Intervals: linearised", "× the encoder's noise"})
    EXPECT_NE(part.find(s), std::string::npos) << s;
  // The offset's value, 9 rad less a revolution and half a count (a flooring encoder).
  EXPECT_NEAR(r.offsets.at(0).offset.value, test::ExpectedOffset(run), 2e-4);
}

TEST(Profile, QuickCutsEverySweepAndKeepsTheSpecValid) {
  ExperimentSpec s = ParseSpec(R"(id: b
model: 1
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1}
analysis: {kind: bifurcation, parameter: frequency_hz, from: 0.5, to: 5, count: 400,
           transient_periods: 300, sample_periods: 64}
)",
                               "b.yaml");
  std::string why;
  ASSERT_TRUE(ApplyProfile("quick", &s, &why));
  EXPECT_EQ(s.profile, "quick");
  const auto& o = std::get<BifurcationAnalysis>(s.analysis).options;
  EXPECT_EQ(o.count, 48);
  EXPECT_LE(o.strobe.transient_periods, 80);
  EXPECT_GT(o.strobe.sample_periods, o.strobe.max_period);
  EXPECT_TRUE(o.IsValid(&why)) << why;
  EXPECT_FALSE(ApplyProfile("fast", &s, &why));
  EXPECT_NE(why.find("full, quick"), std::string::npos);
  ExperimentSpec full = ParseSpec(kPotential, "p.yaml");
  ASSERT_TRUE(ApplyProfile("full", &full, &why));
  EXPECT_EQ(std::get<PotentialAnalysis>(full.analysis).options.points, 401);
}

}  // namespace
}  // namespace magpend

namespace magpend {
namespace {

TEST_F(Report, MakeRerunsOnlyWhatAnEditTouches) {
  fs::create_directories(dir_ / "experiments");
  WriteFileAtomically(dir_ / "experiments" / "fig04a.yaml", kPotential);
  WriteFileAtomically(dir_ / "experiments" / "fig04.yaml",
                      "id: fig04\ncompose: {panels: [fig04a], columns: 1}\n"
                      "render: {formats: [png], width_mm: 60, height_mm: 40, dpi: 60}\n");
  WriteFileAtomically(dir_ / "experiments" / "other.yaml",
                      "id: other\nmodel: 1\ndrive: {kind: constant}\n"
                      "analysis: {kind: equilibria}\nrender: {enabled: false}\n");
  const std::vector<std::string> files = {"experiments/fig04a.yaml", "experiments/fig04.yaml",
                                          "experiments/other.yaml"};
  std::vector<ExperimentSpec> specs;
  for (const auto& f : files) specs.push_back(LoadSpec(dir_ / f));
  std::string why;
  const std::string mk = MakeRules(specs, files, dir_ / "out", "full", MAGPEND_BINARY, &why);
  ASSERT_FALSE(mk.empty()) << why;
  WriteFileAtomically(dir_ / "rules.mk", mk);
  auto make = [&](const std::string& flags) {
    const std::string cmd =
        "cd " + dir_.string() + " && make -s " + flags + " -f rules.mk all >/dev/null 2>&1";
    return WEXITSTATUS(std::system(cmd.c_str()));
  };
  ASSERT_EQ(make(""), 0);
  ASSERT_TRUE(fs::exists(dir_ / "out" / "fig04" / "fig04.png"));
  // The rules are regenerated after the runs (nothing is forced any more): all up to date.
  WriteFileAtomically(dir_ / "rules.mk",
                      MakeRules(specs, files, dir_ / "out", "full", MAGPEND_BINARY, &why));
  EXPECT_EQ(make("-q"), 0);
  const auto other_time = fs::last_write_time(dir_ / "out" / "other" / "result.json");
  // Editing the panel's spec reruns the panel and the composite, not the other spec.
  fs::last_write_time(dir_ / "experiments" / "fig04a.yaml",
                      fs::file_time_type::clock::now() + std::chrono::seconds(2));
  EXPECT_EQ(make("-q"), 1);
  ASSERT_EQ(make(""), 0);
  EXPECT_EQ(fs::last_write_time(dir_ / "out" / "other" / "result.json"), other_time);
  EXPECT_GT(fs::last_write_time(dir_ / "out" / "fig04" / "result.json"), other_time);
}

}  // namespace
}  // namespace magpend
