#include "io/csv.hpp"

#include <cassert>
#include <cmath>
#include <cstdio>

#include "io/atomic_file.hpp"

namespace magpend {

void Table::AddRow(std::vector<double> row) {
  assert(row.size() == columns.size());
  rows.push_back(std::move(row));
}

std::string FormatCsv(const Table& table) {
  std::string out;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (c) out += ',';
    out += table.columns[c];
  }
  out += '\n';
  char buf[32];
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out += ',';
      if (std::isfinite(row[c])) {
        std::snprintf(buf, sizeof buf, "%.17g", row[c]);
        out += buf;
      }
    }
    out += '\n';
  }
  return out;
}

void WriteCsv(const Table& table, const std::filesystem::path& path) {
  WriteFileAtomically(path, FormatCsv(table));
}

}  // namespace magpend
