// `magpend compare`: two runs of one small spec compare equal; a deliberately changed parameter
// is found in result.json, the data tables and the figure; exit codes 0, 1, 2.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/analysis/tables.hpp"
#include "core/io/atomic_file.hpp"
#include "pipeline/cli/runner.hpp"
#include "pipeline/kinds/registry.hpp"
#include "pipeline/spec/spec.hpp"
#include "reports/compare.hpp"
#include "reports/report.hpp"
#include "tests/testing/scratch_dir.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;

std::string Potential(const std::string& alpha) {
  return R"(id: pot
title: "Potential"
model: 1
parameters: {alpha_rad: )" +
         alpha + R"(}
drive: {kind: constant, current_1_a: 1, current_2_a: 1}
analysis: {kind: potential, points: 201}
render: {formats: [png], width_mm: 50, height_mm: 40, dpi: 80}
)";
}

class Compare : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(RunExperiment(ParseSpec(Potential("pi/6"), "pot.yaml"), dir_ / "a").ok);
    ASSERT_TRUE(RunExperiment(ParseSpec(Potential("pi/6"), "pot.yaml"), dir_ / "same").ok);
    ASSERT_TRUE(RunExperiment(ParseSpec(Potential("pi/5"), "pot.yaml"), dir_ / "b").ok);
  }
  static int Exit(const std::string& args) {
    const std::string cmd = std::string(MAGPEND_BINARY) + " compare " + args + " >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  const report::FileComparison* File(const report::Comparison& c, const std::string& path) {
    for (const auto& f : c.files)
      if (f.path == path) return &f;
    return nullptr;
  }
  test::ScratchDir scratch_{"compare"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(Compare, TwoRunsOfOneSpecAreTheSame) {
  const report::Comparison c = report::CompareFolders(dir_ / "a", dir_ / "same");
  EXPECT_FALSE(c.Changed()) << c.Text();
  EXPECT_TRUE(c.changes.empty());
  ASSERT_NE(File(c, "pot/result.json"), nullptr);
  EXPECT_GT(File(c, "pot/result.json")->compared, 20U);
  EXPECT_EQ(Exit((dir_ / "a").string() + " " + (dir_ / "same").string()), 0);
}

TEST_F(Compare, FindsAChangedParameterInTheResultTheTablesAndTheFigure) {
  const report::Comparison c =
      report::CompareFolders(dir_ / "a", dir_ / "b", {.diff_dir = dir_ / "diff"});
  EXPECT_TRUE(c.Changed());
  for (const char* f : {"pot/result.json", "pot/data/potential.csv", "pot/pot.png"}) {
    ASSERT_NE(File(c, f), nullptr) << f;
    EXPECT_EQ(File(c, f)->status, "changed") << f;
  }
  bool alpha = false;
  for (const report::Change& ch : c.changes)
    alpha = alpha || ch.where == "parameters.alpha_rad.value";
  EXPECT_TRUE(alpha) << c.Text();
  EXPECT_TRUE(fs::is_regular_file(dir_ / "diff" / File(c, "pot/pot.png")->diff_image));
  EXPECT_NE(c.Text().find("changed beyond tolerance"), std::string::npos);
  EXPECT_TRUE(c.Json()["changed"].get<bool>());

  const std::string args = (dir_ / "a").string() + " " + (dir_ / "b").string();
  EXPECT_EQ(Exit(args + " --diff " + (dir_ / "d2").string()), 1);
  const auto j = nlohmann::json::parse(ReadFile(dir_ / "d2" / "compare.json"));
  EXPECT_TRUE(j["changed"].get<bool>());
  EXPECT_NE(ReadFile(dir_ / "d2" / "compare.html").find("pot/pot.png"), std::string::npos);
}

TEST_F(Compare, ListsVerdictsAndClassesAndAddedFiles) {
  auto r = nlohmann::json::parse(ReadFile(dir_ / "same" / "pot" / "result.json"));
  ASSERT_FALSE(r["claims"].empty());
  r["claims"][0]["verdict"] = "does not hold";
  WriteFileAtomically(dir_ / "same" / "pot" / "result.json", r.dump(2));
  WriteFileAtomically(dir_ / "same" / "pot" / "extra.txt", "x");
  fs::remove(dir_ / "same" / "pot" / "data" / "extrema.csv");
  const report::Comparison c = report::CompareFolders(dir_ / "a", dir_ / "same");
  EXPECT_TRUE(c.Changed());
  bool verdict = false;
  for (const report::Change& ch : c.changes)
    verdict = verdict || (ch.category == "verdict" && ch.new_value == "does not hold");
  EXPECT_TRUE(verdict) << c.Text();
  EXPECT_EQ(File(c, "pot/extra.txt")->status, "added");
  EXPECT_EQ(File(c, "pot/data/extrema.csv")->status, "removed");
}

TEST_F(Compare, ReportFoldersAndTheirManifests) {
  WriteReport(
      {.out_dir = dir_ / "a", .report_dir = dir_ / "ra", .pdf = false, .roles = ReportRoles()});
  WriteReport(
      {.out_dir = dir_ / "same", .report_dir = dir_ / "ra", .pdf = false, .roles = ReportRoles()});
  ASSERT_TRUE(fs::is_regular_file(dir_ / "ra" / "manifest.previous.json"));
  // A rerun that computed the same numbers: its result.json differs only in run time.
  EXPECT_FALSE(report::CompareManifests(dir_ / "ra" / "manifest.previous.json",
                                        dir_ / "ra" / "manifest.json")
                   .Changed());
  WriteReport(
      {.out_dir = dir_ / "b", .report_dir = dir_ / "rb", .pdf = false, .roles = ReportRoles()});
  EXPECT_TRUE(report::CompareFolders(dir_ / "ra", dir_ / "rb").Changed());
  EXPECT_FALSE(report::CompareFolders(dir_ / "ra", dir_ / "a").Changed());
}

TEST_F(Compare, BadInputExitsTwo) {
  EXPECT_EQ(Exit((dir_ / "a").string() + " " + (dir_ / "missing").string()), 2);
  EXPECT_EQ(Exit((dir_ / "a").string() + " " + dir_.string()), 2);  // no <id>/result.json
  EXPECT_THROW(report::CompareFolders(dir_ / "a", dir_ / "missing"), FileError);
}

TEST(Tolerances, CodesAndLabelsAreExactNumbersAreNot) {
  EXPECT_TRUE(tables::ToleranceOf("map", "period_code").Exact());
  EXPECT_TRUE(tables::ToleranceOf("basins", "label").Exact());
  EXPECT_TRUE(tables::ToleranceOf("points", "period_code").Exact());
  EXPECT_FALSE(tables::ToleranceOf("potential", "potential_j").Exact());
  EXPECT_TRUE(tables::ToleranceOf("potential", "theta_rad").Within(1.0, 1.0 + 1e-12));
  EXPECT_FALSE(tables::ToleranceOf("potential", "theta_rad").Within(1.0, 1.0 + 1e-6));
  EXPECT_TRUE(kExactTolerance.Within(std::nan(""), std::nan("")));
}

}  // namespace
}  // namespace magpend
