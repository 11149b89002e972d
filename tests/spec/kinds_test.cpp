// Walks every registered analysis kind: a sample spec reads back as that kind, the quick profile
// cuts it and keeps it valid, its tables are declared with unique names and columns, it draws at
// least one figure kind that the renderers know, its claims are the paper's, and its drive need is
// enforced. A kind added without its descriptor, sample or figure fails here.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/analysis/claims.hpp"
#include "pipeline/kinds/registry.hpp"
#include "pipeline/spec/profile.hpp"
#include "pipeline/spec/spec.hpp"
#include "renderers/figures/figures.hpp"

namespace magpend {
namespace {

const char* kConstant = "drive: {kind: constant, current_1_a: 1, current_2_a: -1}\n";
const char* kSine = "drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1.8}\n";

ExperimentSpec Sample(const std::string& kind) {
  return ParseSpec("id: sample_" + kind + "\n" + FindKind(kind)->sample,
                   "sample_" + kind + ".yaml");
}

TEST(Kinds, EveryKindHasASampleThatReadsBackAsItself) {
  const std::vector<std::string> names = AnalysisKindNames();
  EXPECT_EQ(names.size(), std::variant_size_v<AnalysisSpec>);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const std::string& kind : names) {
    SCOPED_TRACE(kind);
    ASSERT_NE(FindKind(kind)->sample, nullptr);
    const ExperimentSpec s = Sample(kind);
    EXPECT_EQ(AnalysisKindName(s.analysis), kind);
    ASSERT_NE(FindKind(kind), nullptr);
    EXPECT_EQ(&Info(s.analysis), FindKind(kind));
  }
}

TEST(Kinds, QuickProfileKeepsEveryKindValid) {
  for (const std::string& kind : AnalysisKindNames()) {
    SCOPED_TRACE(kind);
    ExperimentSpec s = Sample(kind);
    std::string why;
    ASSERT_TRUE(ApplyProfile("quick", &s, &why)) << why;
    EXPECT_EQ(s.profile, "quick");
    EXPECT_EQ(AnalysisKindName(s.analysis), kind);
  }
}

TEST(Kinds, EveryKindDeclaresItsTablesWithUniqueNamesAndColumns) {
  for (const std::string& kind : AnalysisKindNames()) {
    SCOPED_TRACE(kind);
    const ExperimentSpec s = Sample(kind);
    const std::vector<TableSchema> tables = AnalysisTables(s.analysis);
    ASSERT_FALSE(tables.empty());
    std::set<std::string> names;
    for (const TableSchema& t : tables) {
      EXPECT_TRUE(names.insert(t.name).second) << "table '" << t.name << "' twice";
      EXPECT_FALSE(t.columns.empty()) << t.name;
      EXPECT_EQ(std::set<std::string>(t.columns.begin(), t.columns.end()).size(), t.columns.size())
          << t.name;
    }
    // The spec writes exactly the tables written by default.
    std::vector<std::string> by_default;
    for (const TableSchema& t : tables)
      if (t.by_default) by_default.push_back(t.name);
    EXPECT_EQ(s.tables, by_default);
  }
}

TEST(Kinds, EveryKindDrawsAtLeastOneFigureTheRenderersKnow) {
  for (const std::string& kind : AnalysisKindNames()) {
    SCOPED_TRACE(kind);
    const std::vector<std::string> figures = FigureKinds(kind);
    ASSERT_FALSE(figures.empty());
    for (const std::string& f : figures) EXPECT_TRUE(figures::HasFigure(kind, f)) << f;
    EXPECT_EQ(Sample(kind).render.figures, std::vector<std::string>{figures.front()});
  }
}

TEST(Kinds, ClaimsAreThePapersTwelve) {
  for (const std::string& kind : AnalysisKindNames())
    for (int c : FindKind(kind)->claims) {
      EXPECT_GE(c, 1) << kind;
      EXPECT_LE(c, kClaimCount) << kind;
      EXPECT_STRNE(ClaimStatement(c), "") << kind;
    }
}

TEST(Kinds, TheDriveAKindNeedsIsEnforced) {
  for (const std::string& kind : AnalysisKindNames()) {
    SCOPED_TRACE(kind);
    const DriveNeed need = FindKind(kind)->drive;
    if (need == DriveNeed::kAny || need == DriveNeed::kFromLogs) continue;
    std::string text = FindKind(kind)->sample;
    const std::string wrong = need == DriveNeed::kConstant ? kSine : kConstant;
    const std::string right = need == DriveNeed::kConstant ? kConstant : kSine;
    text.replace(text.find(right), right.size(), wrong);
    try {
      ParseSpec("id: wrong_drive\n" + text, "wrong_drive.yaml");
      ADD_FAILURE() << "a wrong drive was accepted";
    } catch (const SpecError& e) {
      EXPECT_NE(std::string(e.what()).find("needs a"), std::string::npos) << e.what();
    }
  }
}

TEST(Kinds, EveryKindDeclaresItsSummaryAndTheCheckRefusesAnyOther) {
  const auto schemas = SummarySchemas();
  ASSERT_EQ(schemas.size(), AnalysisKindNames().size());
  for (const auto& [kind, schema] : schemas) {
    SCOPED_TRACE(kind);
    EXPECT_EQ(schema["additionalProperties"], false);
    EXPECT_FALSE(schema["properties"].empty());
    for (const auto& [key, p] : schema["properties"].items())
      EXPECT_FALSE(p.value("description", std::string()).empty()) << key;
    for (const auto& key : schema["required"]) EXPECT_TRUE(schema["properties"].contains(key));
    // The runner's check of a run's summary: an empty object lacks a required key, an
    // undeclared key is refused, both by name.
    const AnalysisSpec spec = Sample(kind).analysis;
    const std::string empty = SummaryMismatch(spec, nlohmann::json::object());
    if (!schema["required"].empty()) {
      EXPECT_NE(empty.find("lacks its key"), std::string::npos) << empty;
    }
    const std::string extra = SummaryMismatch(spec, {{"no_such_key", 1}});
    EXPECT_NE(extra.find("kind " + kind), std::string::npos) << extra;
  }
}

}  // namespace
}  // namespace magpend
