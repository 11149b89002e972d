// manifest.hpp: the report folder's manifest.json: every file with its SHA-256, size, producer
// and inputs; and the copy of each experiment's artifacts into `experiments/<id>/`.
//
//   Manifest m;
//   CopyArtifacts(entries, report_dir, &m);
//   m.Add("index.html", html, "magpend report", ResultInputs(entries));
//   WriteFileAtomically(report_dir / "manifest.json", m.Json(header));
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/results.hpp"

namespace magpend::report {

class Manifest {
 public:
  // `content_sha256`, when given, is also written: for a result.json, the SHA-256 of its
  // content without the per-run provenance (StableResult), so that a rerun that computed the
  // same numbers reads as unchanged.
  void Add(const std::string& path, const std::string& bytes, const std::string& producer,
           nlohmann::json inputs, const std::string& content_sha256 = "");
  // `header` ({"schema": …, "profile": …}) with the files added as "files", as written.
  [[nodiscard]] std::string Json(nlohmann::json header) const;

 private:
  nlohmann::json files_ = nlohmann::json::array();
};

// Copies every experiment's artifacts (ArtifactsOf) to `report_dir/experiments/<id>/`, removing a
// stale copy first, and lists each copy in `manifest` (inputs: its spec and the composite's
// panels' results). Throws FileError when a copy cannot be written.
void CopyArtifacts(const std::vector<Entry>& entries, const std::filesystem::path& report_dir,
                   Manifest* manifest);

// "experiments/<id>/result.json" of every result read: what the page and the PDF are made from.
std::vector<std::string> ResultInputs(const std::vector<Entry>& entries);

}  // namespace magpend::report
