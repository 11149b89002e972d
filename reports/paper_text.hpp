// paper_text.hpp: the report's texts about the paper, in one place: the paper's figures (number and
// what each shows, docs/model.md §4) and what the paper leaves open with the reading taken
// (docs/model.md §3). The claims' statements are magpend::ClaimStatement
// (core/analysis/claims.hpp).
//
// Texts use the notation of Scripted (document.hpp) for scripts: "I_{2}" is I with subscript 2.
//
//   for (const PaperFigure& f : PaperFigures()) Scripted(f.what);
#pragma once

#include <span>

namespace magpend::report {

// The document the report cites for the paper's claims (§5) and the readings taken (§3).
inline constexpr const char* kModelDocument = "docs/model.md";

struct PaperFigure {
  int number;
  const char* what;  // Scripted notation
  // Why the figure has no model-2 or no experiment column ("not applicable: …" where neither
  // can answer, "not computed: …" where one could but is not built); nullptr where it has one.
  const char* model_two_absent = nullptr;
  const char* experiment_absent = nullptr;
};
// Figs 1–21 in order.
std::span<const PaperFigure> PaperFigures();

struct Reading {
  const char* open;   // what the paper leaves open
  const char* taken;  // the reading taken
  const char* where;  // the report's anchor that shows it
};
std::span<const Reading> Readings();

}  // namespace magpend::report
