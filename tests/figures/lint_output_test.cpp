// The figure lint over every figure of an output folder: MAGPEND_LINT_OUT names the folder (the
// quick profile's, scripts/lint-figures); unset, the test is skipped. Any finding fails it, and
// every finding is printed. MAGPEND_LINT_PNG (optional) names a folder to save each figure to as
// <id>.png, for looking at.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "renderers/figures/figures.hpp"
#include "renderers/plot/output.hpp"

namespace magpend {
namespace {

namespace fs = std::filesystem;

TEST(FigureLintOverOutput, EveryFigureOfTheFolderIsClean) {
  const char* env = std::getenv("MAGPEND_LINT_OUT");
  if (env == nullptr || *env == '\0') GTEST_SKIP() << "MAGPEND_LINT_OUT is not set";
  const fs::path root = env;
  ASSERT_TRUE(fs::is_directory(root)) << root;
  std::vector<fs::path> results;
  for (const auto& e : fs::directory_iterator(root))
    if (fs::is_regular_file(e.path() / "result.json")) results.push_back(e.path() / "result.json");
  std::sort(results.begin(), results.end());
  ASSERT_FALSE(results.empty()) << "no result.json under " << root;
  std::map<std::string, int> per_rule;
  int figures = 0, findings = 0;
  for (const fs::path& p : results) {
    std::ifstream in(p);
    const nlohmann::json result = nlohmann::json::parse(in);
    const auto render = result.value("render", nlohmann::json::object());
    if (!render.value("enabled", true)) continue;
    const char* png = std::getenv("MAGPEND_LINT_PNG");
    nlohmann::json lint;
    try {
      const plot::Figure fig = figures::FigureOfResult(root, result);
      lint = figures::FigureLint(fig);
      if (png != nullptr && *png != '\0')
        plot::Save(fig, (fs::path(png) / (result.value("id", std::string()) + ".png")).string());
    } catch (const std::exception& e) {
      ADD_FAILURE() << p << ": " << e.what();
      continue;
    }
    ++figures;
    for (const auto& f : lint) {
      ++findings;
      ++per_rule[f["rule"].get<std::string>()];
      std::cout << result.value("id", std::string()) << "\t" << f["rule"].get<std::string>() << "\t"
                << f["message"].get<std::string>() << "\n";
    }
  }
  for (const auto& [rule, n] : per_rule) std::cout << "rule " << rule << ": " << n << "\n";
  std::cout << figures << " figures, " << findings << " findings\n";
  EXPECT_EQ(findings, 0);
}

}  // namespace
}  // namespace magpend
