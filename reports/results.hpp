// results.hpp: the finished outputs a report reads, and the verdicts it combines.
//
// An Entry is one folder of the output folder: its result.json (null when missing or unreadable)
// and why it is not usable. Claims gathers every experiment's verdict per claim and combines them:
// all alike gives that verdict; holds and does-not-hold mixed give partly; "not computed" counts
// only when nothing else is there. Model 1, model 2 and the experiment are combined separately,
// each a column of the checklist; each verdict comes with its reading in words (claim_text.hpp).
//
//   const std::vector<Entry> entries = LoadEntries("build/out", ReportRoles());
//   const Claims claims = CollectClaims(entries);
//   claims.Overall(3, Side::kModelOne);   // "holds"
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/claim_text.hpp"
#include "reports/kind_roles.hpp"

namespace magpend::report {

struct Entry {
  std::string id;
  std::filesystem::path dir;
  nlohmann::json r;     // result.json; null when missing or unreadable
  std::string problem;  // why there is no usable result ("" when read)
  int figure = 0;       // paper figure number, 0 when none
  std::string panel;    // "a", "b,d", "" (the figure itself)
  Role role;            // how its analysis kind is presented (kind_roles.hpp)

  [[nodiscard]] bool ok() const;
  // A multi-panel figure (result.json "kind": "composite"), not one analysis.
  [[nodiscard]] bool Composite() const;
  // "composite", the analysis kind ("fit", "rig", "logs", "rig_view", …) or "".
  [[nodiscard]] std::string Kind() const;
  [[nodiscard]] bool ModelTwo() const;
  // "model 1", "model 2, fitted parameters", "experiment (virtual rig)", "composite"…
  [[nodiscard]] std::string Label() const;
  [[nodiscard]] std::string Title() const;
};

// Every folder of `out`, sorted by name, each with the role of its kind in `roles`. Throws
// FileError when `out` cannot be listed.
std::vector<Entry> LoadEntries(const std::filesystem::path& out,
                               const std::vector<KindRole>& roles);

// The combined verdict of several experiments on one claim.
std::string Combine(const std::vector<std::string>& verdicts);

// The three sources the report sets side by side; every claim has a verdict in each.
enum class Side { kModelOne, kModelTwo, kExperiment };
inline constexpr Side kSides[] = {Side::kModelOne, Side::kModelTwo, Side::kExperiment};
const char* SideName(Side c);  // "model 1", "model 2", "experiment"

// Which column a claim of entry e counts for: the claim's own "model" when it names one (a
// composite comparing the experiment with each model gives one claim per model); the experiment
// for a run of the rig or of logs; a composite's panels' column; else the entry's model.
Side SideOf(const Entry& e, const nlohmann::json& claim, const std::vector<Entry>& entries);
// The entry's column (SideOf without a claim).
Side SideOf(const Entry& e, const std::vector<Entry>& entries);

// Why claim `c` does not apply to a column, or "" when it does.
std::string NotApplicable(int claim, Side column);

struct ClaimRow {
  std::string id, verdict;
  ClaimReading reading;
  Side side = Side::kModelOne;
};

struct Claims {
  std::map<int, std::vector<ClaimRow>> rows;  // claim number → one row per experiment
  // The verdicts of the column's experiments combined; "not applicable" where it does not apply.
  [[nodiscard]] std::string Overall(int claim, Side column) const;
  // Where the claim fails in the column: (experiment id, its phrase) for each experiment whose
  // verdict is not "holds" (one that computed nothing only when no other decides the column).
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> Failures(int claim,
                                                                          Side column) const;
  // Failures as text: "fig02a: fails for …; fig03a: …", at most `limit`, then "and N more".
  [[nodiscard]] std::string Where(int claim, Side column, std::size_t limit = 2) const;
  // The evidence keys that no reading uses (claim_text.hpp), as "id: claim n: key".
  [[nodiscard]] std::vector<std::string> Unread() const;
};
Claims CollectClaims(const std::vector<Entry>& entries);

// The claims that a figure's experiments compute, each with the verdicts of the three columns.
struct GroupClaim {
  int claim;
  std::string verdict[3];  // by Side
  std::string where[3];
};
std::vector<GroupClaim> GroupClaims(const std::vector<const Entry*>& group,
                                    const std::vector<Entry>& entries);

// The experiments of paper figure `n`: the figure itself (no panel letter) first, then panels by
// id.
std::vector<const Entry*> FigureGroup(const std::vector<Entry>& entries, int n);
// The first finished model-1 run with the paper's parameters and σ identified (Table 1 as used).
const Entry* TableOneSource(const std::vector<Entry>& entries);
std::vector<const Entry*> FitEntries(const std::vector<Entry>& entries);

// Everything a report copies from an experiment's folder: figures shown on the page (not SVG or
// PDF copies), data tables, result.json and its small files (fit.json, truth.json; not raw logs).
std::vector<std::string> ArtifactsOf(const Entry& e);
// The entry's first figure whose name ends in `ext` (".png"), "" when none.
std::string FigureFile(const Entry& e, const std::string& ext);

}  // namespace magpend::report
