// build_report.hpp: the report's Document, built once from the results for both writers.
//
// In order: the title and the run it reports, the contents, the claims checklist, the parameters
// (Table 1 as used, σ as identified, the fits to the rig's logs, the readings taken), a section
// per paper figure (the claims it bears on, its experiments as cards, panels folded), what goes
// beyond the paper, and provenance. Every verdict is the one an experiment computed; the
// checklist only combines them (results.hpp).
//
//   const Document doc = BuildReport(entries, CollectClaims(entries), "quick", "build/out");
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "reports/document.hpp"
#include "reports/results.hpp"

namespace magpend::report {

// `out_dir` is where the PDF's vector figures read their data.
Document BuildReport(const std::vector<Entry>& entries, const Claims& claims,
                     const std::string& profile, const std::filesystem::path& out_dir);

// One experiment as a card: heading, failure, figure, reading, claims, agreement, files.
Group EntryCard(const Entry& e, const std::filesystem::path& out_dir);

}  // namespace magpend::report
