#include "core/io/csv.hpp"

#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/io/number.hpp"
#include "core/io/text_encoding.hpp"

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

Table ReadCsv(const std::filesystem::path& path) {
  const std::string text = ReadFile(path);
  Table t;
  t.name = path.stem().string();
  t.source = path.string();
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = s.find(',', start);
      cells.push_back(
          s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) return cells;
      start = comma + 1;
    }
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no == 1) {
      t.columns = split(line);
      continue;
    }
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != t.columns.size()) {
      throw FileError(path.string() + ":" + std::to_string(line_no) + ": " +
                      std::to_string(cells.size()) + " cells, the header has " +
                      std::to_string(t.columns.size()));
    }
    std::vector<double> row;
    row.reserve(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (cells[c].empty()) {
        row.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      const std::optional<double> v = ParseNumber(cells[c]);
      if (!v) {
        throw FileError(path.string() + ":" + std::to_string(line_no) + ": column '" +
                        t.columns[c] + "': '" + PrintableUtf8(cells[c]) + "' is not a number");
      }
      row.push_back(*v);
    }
    t.rows.push_back(std::move(row));
  }
  if (t.columns.empty()) throw FileError(path.string() + ": empty file, expected a header line");
  return t;
}

std::size_t ColumnIndex(const Table& table, const std::string& name) {
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    if (table.columns[c] == name) return c;
  throw FileError((table.source.empty() ? "" : table.source + ": ") + "table '" + table.name +
                  "' has no column '" + name + "'");
}

std::vector<double> Column(const Table& table, const std::string& name) {
  const std::size_t c = ColumnIndex(table, name);
  std::vector<double> v;
  v.reserve(table.rows.size());
  for (const auto& row : table.rows) v.push_back(row[c]);
  return v;
}

}  // namespace magpend
