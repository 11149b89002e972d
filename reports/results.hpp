// results.hpp: the finished outputs a report reads, and the verdicts it combines.
//
// An Entry is one folder of the output folder: its result.json (null when missing or unreadable)
// and why it is not usable. Claims gathers every experiment's verdict per claim and combines them:
// all alike gives that verdict; holds and does-not-hold mixed give partly; "not computed" counts
// only when nothing else is there. Model 1 (with the experiment) and model 2
// are combined separately.
//
//   const std::vector<Entry> entries = LoadEntries("build/out", ReportRoles());
//   const Claims claims = CollectClaims(entries);
//   claims.Overall(3, /*model_two=*/false);   // "holds"
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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

// The evidence of a claim as short "key: value" text (numbers to 4 digits, nested levels flat).
std::string EvidenceText(const nlohmann::json& evidence);

struct ClaimRow {
  std::string id, label, verdict, evidence;
  bool model_two = false;
};

struct Claims {
  std::map<int, std::vector<ClaimRow>> rows;  // claim number → one row per experiment
  [[nodiscard]] std::string Overall(int claim, bool model_two) const;
};
Claims CollectClaims(const std::vector<Entry>& entries);
// Whether a claim of entry e counts for model 2: its own "model" when it names one (a composite
// comparing both models with the experiment gives one claim per model), else the entry's model.
bool ClaimOfModelTwo(const Entry& e, const nlohmann::json& claim);

// The claims that a figure's experiments compute, each with the verdicts combined.
struct GroupClaim {
  int claim;
  std::string model_one, model_two;
};
std::vector<GroupClaim> GroupClaims(const std::vector<const Entry*>& group);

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
