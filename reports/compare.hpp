// compare.hpp: what changed between two output folders, two report folders or two manifests
// (`magpend compare OLD NEW`, and `make report` against the previous report's manifest).
//
// Output folders (`<dir>/<id>/…`) and report folders (`<dir>/experiments/<id>/…`) are compared
// file by file under their experiments' root:
//   result.json     every number, with a tolerance by kind: integers (period codes, counts)
//                   exactly, fractions (basin fractions) to 1e-12, other numbers to
//                   kNumericTolerance; every string exactly (classes, verdicts, shapes);
//                   provenance that changes with every run (run times, host, revision) is skipped;
//   data/*.csv      every cell with its column's tolerance from the table schemas
//                   (core/analysis/tables: exact for codes, labels and indices);
//   *.png           pixel by pixel; a changed figure gets a difference image (with `diff_dir`);
//   anything else   bytes, listed when they differ but not counted as a change (SVG, PDF and
//                   WebP follow the PNG and the data they are drawn from).
// Files present on one side only are changes. Changed claim verdicts, classes and shapes, period
// codes and basin fractions are listed one by one, other numbers per file (count, largest
// difference, the first few places).
// Two manifest.json files are compared by their files' SHA-256 (a result.json by the SHA-256 of its
// content without the per-run provenance, when the manifests have it); as above, a page, PDF, SVG
// or WebP whose bytes differ is listed, not counted.
//
//   const report::Comparison c = report::CompareFolders("old/out", "new/out", {.diff_dir = "d"});
//   std::cout << c.Text();  if (c.Changed()) return 1;
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace magpend::report {

// One difference that is listed by name: a claim verdict, a class, a period code, a basin
// fraction, or any other value (category "number", "text", "structure").
struct Change {
  std::string file;      // relative to the experiments' root, e.g. "fig04d/result.json"
  std::string where;     // "claims[claim=3].verdict", "row 12, period_code"
  std::string category;  // "verdict" | "class" | "period code" | "basin fraction" | "number" | …
  std::string old_value, new_value;
};

struct FileComparison {
  std::string path;  // relative to the experiments' root
  std::string kind;  // "result" | "table" | "figure" | "bytes" | "hash"
  // "same" | "changed" | "added" | "removed" | "differs" (bytes only: listed, not a change)
  std::string status = "same";
  std::size_t compared = 0;  // values, cells or pixels compared
  std::size_t changed = 0;   // of which beyond tolerance
  double max_abs = 0;        // largest difference of a number beyond tolerance (0 for none)
  std::string note;          // e.g. "rows 40 → 48", "size 600×400 → 640×400"
  std::string diff_image;    // written difference image, relative to diff_dir ("" for none)
};

struct Comparison {
  std::string old_label, new_label;   // the folders or files as given
  std::vector<FileComparison> files;  // sorted by path
  std::vector<Change> changes;        // listed changes, in file order
  std::size_t omitted_changes = 0;    // beyond the per-file listing limit

  // Something changed beyond tolerance, or a file was added or removed.
  [[nodiscard]] bool Changed() const;
  // A summary table, then the listed changes, then the totals (for stdout).
  [[nodiscard]] std::string Text() const;
  [[nodiscard]] nlohmann::json Json() const;
  // One offline page: the summary, the changes, the difference images (paths relative to the
  // folder the page is written to: diff_dir).
  [[nodiscard]] std::string Html() const;
};

struct CompareOptions {
  std::filesystem::path diff_dir;    // difference images go to diff_dir/<path>; "" writes none
  std::size_t listed_per_file = 20;  // listed changes per file; the rest are counted
};

// A result.json's content without what changes with every run of the same spec (run times, host,
// git revision, version), as compact JSON: what the manifest's "content_sha256" hashes.
std::string StableResult(const nlohmann::json& result);

// Throws FileError when a folder is neither an output nor a report folder (no <id>/result.json
// under it), or when a result.json or a data table on either side does not parse.
Comparison CompareFolders(const std::filesystem::path& old_dir,
                          const std::filesystem::path& new_dir, const CompareOptions& options = {});

// Two manifest.json files: a file whose SHA-256 differs is changed. Throws FileError when either
// is not a manifest.
Comparison CompareManifests(const std::filesystem::path& old_manifest,
                            const std::filesystem::path& new_manifest);

}  // namespace magpend::report
