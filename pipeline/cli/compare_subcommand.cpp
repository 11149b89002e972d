// `magpend compare OLD NEW [--diff DIR] [--json]`: what changed between two output folders, two
// report folders or two manifest.json files (reports/compare.hpp says what is compared how).
// Exit 0 when nothing changed beyond tolerance, 1 when something did, 2 on bad input.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "core/io/atomic_file.hpp"
#include "pipeline/cli/commands.hpp"
#include "reports/compare.hpp"

namespace magpend::cli {
namespace {

struct CompareArgs {
  std::string old_path, new_path, diff_dir;
  bool json = false;
};

int Compare(const CompareArgs& a) {
  namespace fs = std::filesystem;
  const bool manifests = fs::is_regular_file(a.old_path) && fs::is_regular_file(a.new_path);
  const report::Comparison c =
      manifests ? report::CompareManifests(a.old_path, a.new_path)
                : report::CompareFolders(a.old_path, a.new_path, {.diff_dir = a.diff_dir});
  if (!a.diff_dir.empty()) {
    WriteFileAtomically(fs::path(a.diff_dir) / "compare.json", c.Json().dump(2) + "\n");
    WriteFileAtomically(fs::path(a.diff_dir) / "compare.html", c.Html());
  }
  if (a.json)
    std::cout << c.Json().dump(2) << "\n";
  else
    std::cout << c.Text();
  return c.Changed() ? kComputationFailed : kOk;
}

}  // namespace

Command AddCompareCommand(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Compare two output folders, two report folders or two manifest.json files: numbers of "
      "result.json and the data tables within tolerance, classes, period codes, basin fractions "
      "and verdicts exactly, figures by pixels, files added or removed. Exit 0 same, 1 changed, "
      "2 bad input");
  compare->add_option("old", a->old_path, "the earlier folder (or manifest.json)")
      ->type_name("PATH")
      ->required();
  compare->add_option("new", a->new_path, "the later folder (or manifest.json)")
      ->type_name("PATH")
      ->required();
  compare
      ->add_option("--diff", a->diff_dir,
                   "write DIR/compare.json, DIR/compare.html and a difference image of "
                   "every changed figure")
      ->type_name("DIR");
  compare->add_flag("--json", a->json, "print the comparison as JSON instead of a table");
  return {compare, [a] { return Compare(*a); }};
}

}  // namespace magpend::cli
