#include "core/io/table_schema.hpp"

#include <algorithm>
#include <cmath>

#include "core/io/atomic_file.hpp"

namespace magpend {

bool Tolerance::Within(double a, double b) const {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (a == b) return true;  // also equal infinities
  return std::abs(a - b) <= absolute + relative * std::max(std::abs(a), std::abs(b));
}

Tolerance TableSchema::ToleranceOf(const std::string& column) const {
  for (const auto& [name, t] : column_tolerances)
    if (name == column) return t;
  return tolerance;
}

TableSchema TableSchema::WithLeadingColumn(const std::string& column) const {
  TableSchema s = *this;
  s.columns.insert(s.columns.begin(), column);
  return s;
}

void CheckColumns(const Table& table, const TableSchema& schema, const std::string& file) {
  for (const std::string& c : schema.columns)
    if (std::find(table.columns.begin(), table.columns.end(), c) == table.columns.end())
      throw FileError(file + ": table '" + schema.name + "' has no column '" + c + "'");
}

Table ReadTable(const std::filesystem::path& file, const TableSchema& schema) {
  Table t = ReadCsv(file);
  CheckColumns(t, schema, file.string());
  return t;
}

}  // namespace magpend
