#include "reports/report.hpp"

#include <nlohmann/json.hpp>

#include "core/analysis/claims.hpp"
#include "core/io/atomic_file.hpp"
#include "core/version.hpp"
#include "reports/build_report.hpp"
#include "reports/html_writer.hpp"
#include "reports/manifest.hpp"
#include "reports/paper_text.hpp"
#include "reports/pdf_writer.hpp"
#include "reports/results.hpp"

namespace magpend {
namespace {

using report::Entry;

// The counts of the summary, and the profile of the runs ("full" unless one ran reduced).
std::string Count(const std::vector<Entry>& entries, const report::Claims& claims,
                  ReportSummary* s) {
  std::string profile = "full";
  for (const Entry& e : entries) {
    if (e.r.is_null()) {
      ++s->missing;
      continue;
    }
    ++s->experiments;
    if (!e.ok()) ++s->failed;
    if (e.r.value("profile", "full") != "full") profile = e.r.value("profile", "full");
  }
  for (const report::PaperFigure& f : report::PaperFigures())
    if (report::FigureGroup(entries, f.number).empty()) ++s->missing;
  for (int c = 1; c <= kClaimCount; ++c)
    for (const report::Side col : report::kSides)
      if (const std::string v = claims.Overall(c, col);
          v != "not computed" && v != "not applicable") {
        ++s->claims;
        break;
      }
  s->unread = claims.Unread();
  return profile;
}

}  // namespace

ReportSummary WriteReport(const ReportOptions& o) {
  namespace fs = std::filesystem;
  ReportSummary s;
  if (!fs::is_directory(o.out_dir)) throw FileError("no output folder " + o.out_dir.string());
  const std::vector<Entry> entries = report::LoadEntries(o.out_dir, o.roles);
  const report::Claims claims = report::CollectClaims(entries);
  const std::string profile = Count(entries, claims, &s);

  // The previous report's manifest stays beside the new one (`magpend compare` reads both).
  if (fs::is_regular_file(o.report_dir / "manifest.json"))
    WriteFileAtomically(o.report_dir / "manifest.previous.json",
                        ReadFile(o.report_dir / "manifest.json"));
  report::Manifest manifest;
  report::CopyArtifacts(entries, o.report_dir, &manifest);
  const report::Document doc = report::BuildReport(entries, claims, profile, o.out_dir);
  const nlohmann::json inputs = report::ResultInputs(entries);
  const std::string html = report::WriteHtml(doc);
  WriteFileAtomically(o.report_dir / "index.html", html);
  manifest.Add("index.html", html, "magpend report", inputs);
  if (o.pdf) {
    const std::string pdf = report::WritePdf(doc, &s.pdf_pages);
    WriteFileAtomically(o.report_dir / "report.pdf", pdf);
    manifest.Add("report.pdf", pdf, "magpend report", inputs);
  }
  WriteFileAtomically(o.report_dir / "manifest.json",
                      manifest.Json({{"schema", "magpend-manifest/1"},
                                     {"magpend_version", kVersion},
                                     {"git_revision", kGitRevision},
                                     {"profile", profile},
                                     {"experiments", s.experiments},
                                     {"failed", s.failed}}));
  return s;
}

}  // namespace magpend
