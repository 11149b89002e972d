// index.hpp: an index of every experiment output under one folder.
//
// Reads `<dir>/*/result.json` (never re-running physics) and writes `<dir>/index.json` (one entry
// per experiment: id, title, paper figure, status, message, claims, data files and figures) and a
// plain, offline `<dir>/index.html` with the same table. Both are written atomically. Folders
// without a result.json are listed as incomplete.
//
//   IndexSummary s = WriteIndex("build/out");   // s.experiments, s.failed, s.incomplete
#pragma once

#include <filesystem>

namespace magpend {

struct IndexSummary {
  int experiments = 0;  // folders with a result.json
  int failed = 0;       // of which status != "ok"
  int incomplete = 0;   // folders without a result.json
};

// Throws FileError when the folder cannot be read or the index cannot be written.
IndexSummary WriteIndex(const std::filesystem::path& dir);

}  // namespace magpend
