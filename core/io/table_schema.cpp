#include "core/io/table_schema.hpp"

#include <algorithm>

#include "core/io/atomic_file.hpp"

namespace magpend {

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
