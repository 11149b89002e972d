// table_schema.hpp: the declared shape of a data table (name, columns in order, each name ending
// in its unit), shared by the code that writes a table and the code that reads it back.
//
// Writers start from the schema (`schema.Make()`), so a table's columns are declared once;
// readers check a table against its schema and look columns up by name, so a file that lacks a
// column is a clear error naming the file and the column, never a value read from the wrong place.
//
//   Table t = tables::kPeaks.Make();                     // columns as declared
//   const Table back = ReadTable(file, tables::kPeaks);  // FileError on a missing column
//   const auto theta = Column(back, "theta_rad");
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/io/csv.hpp"

namespace magpend {

// How far two values of one column may differ and still be the same result (`magpend compare`):
// |a − b| ≤ absolute + relative · max(|a|, |b|). Both zero: exact (classes, codes, labels,
// indices, flags). NaN equals NaN.
struct Tolerance {
  double absolute = 0;
  double relative = 0;
  [[nodiscard]] bool Exact() const { return absolute == 0 && relative == 0; }
  [[nodiscard]] bool Within(double a, double b) const;
};

// Deterministic floating-point results: differences beyond rounding are real changes.
constexpr Tolerance kNumericTolerance{1e-12, 1e-9};
constexpr Tolerance kExactTolerance{};

struct TableSchema {
  std::string name;                  // file stem: data/<name>.csv
  std::vector<std::string> columns;  // in order; each name ends in its unit (_rad, _hz, _a, …)
  bool by_default = true;            // written unless the spec's outputs.tables says otherwise
  std::string description;           // one line: what a row is
  Tolerance tolerance = kNumericTolerance;  // for every column not named below
  std::vector<std::pair<std::string, Tolerance>> column_tolerances{};  // per column

  // An empty table with these columns.
  [[nodiscard]] Table Make() const {
    Table t;
    t.name = name;
    t.columns = columns;
    return t;
  }
  // The tolerance of `column`: its own, else the table's.
  [[nodiscard]] Tolerance ToleranceOf(const std::string& column) const;
  // The same schema with `column` put first (a swept quantity, e.g. "i2_a").
  [[nodiscard]] TableSchema WithLeadingColumn(const std::string& column) const;
};

// Throws FileError naming `file` and the first column of `schema` that `table` lacks.
void CheckColumns(const Table& table, const TableSchema& schema, const std::string& file);
// Reads a CSV table and checks it against its schema.
Table ReadTable(const std::filesystem::path& file, const TableSchema& schema);

}  // namespace magpend
