// report.hpp: the report: model 1, model 2 and the experiment side by side, for every figure of
// the paper, with the claims checklist, the parameters, provenance and a manifest.
//
// Reads only the finished outputs `<out>/<id>/result.json` (+ data, figures), never re-running
// physics, and writes to `<report>/`:
//   index.html     one offline page (no network fonts or scripts, readable on a phone): a table
//                  of contents, the claims checklist, the parameters (Table 1, σ as identified,
//                  the fits with 95 % intervals), a section per paper figure (caption, claims,
//                  model 1, model 2, experiment, agreement numbers; panel letters kept), what
//                  goes beyond the paper, and provenance; a failed or missing computation is a
//                  visible box with its reason;
//   report.pdf     the same as a paginated document with vector figures (Cairo and Pango);
//   manifest.json  every file of the folder with its SHA-256, producer and inputs (the one it
//                  replaces is kept as manifest.previous.json, not listed in the new one);
//   experiments/<id>/  the figures, data tables and result.json the pages link to.
// Every verdict is the one an experiment computed (result.json "claims"); the checklist only
// combines them (the rules: results.hpp). All files are written atomically.
//
//   ReportSummary s = WriteReport({.out_dir = "build/out", .report_dir = "build/report"});
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "reports/kind_roles.hpp"

namespace magpend {

struct ReportOptions {
  std::filesystem::path out_dir = "build/out";        // the runs' folders
  std::filesystem::path report_dir = "build/report";  // written here
  bool pdf = true;                                    // also report.pdf
  std::vector<report::KindRole> roles;  // how each kind is presented (pipeline: ReportRoles())
};

struct ReportSummary {
  int experiments = 0;  // results read
  int failed = 0;       // of which status != ok
  int missing = 0;      // paper figures with no experiment, or folders without a result
  int claims = 0;       // claim numbers with a computed verdict
  int pdf_pages = 0;
  // Evidence keys that no sentence of the report reads (reports/claim_text.hpp), "id: claim n:
  // key": their numbers are missing from the report's prose.
  std::vector<std::string> unread;
};

// Throws FileError when the output folder cannot be read or the report cannot be written.
ReportSummary WriteReport(const ReportOptions& options);

}  // namespace magpend
