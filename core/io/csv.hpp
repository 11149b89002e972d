// csv.hpp: the numeric tables behind every figure, as CSV with a unit in every column name.
//
// Values are printed with 17 significant digits (round-trip exact for doubles); NaN is written as
// an empty cell so spreadsheet tools read a gap, not a number. Tables are written atomically.
//
//   Table t{"equilibria", {"i2_a", "theta_rad", "stable"}};
//   t.AddRow({0.5, 0.31, 1});
//   WriteCsv(t, dir / "data" / "equilibria.csv");
//   Table back = ReadCsv(dir / "data" / "equilibria.csv");
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace magpend {

struct Table {
  std::string name;                       // file stem, e.g. "equilibria"
  std::vector<std::string> columns;       // names with units, e.g. "theta_rad"
  std::vector<std::vector<double>> rows;  // each of columns.size() values
  std::string source;                     // the file it was read from ("" when built in memory)
  void AddRow(std::vector<double> row);   // asserts the width
};

std::string FormatCsv(const Table& table);
void WriteCsv(const Table& table, const std::filesystem::path& path);

// Reads a table written by WriteCsv (header of names, numeric cells, empty cell = NaN).
// Throws FileError naming the file and line for a ragged row or a non-numeric cell.
Table ReadCsv(const std::filesystem::path& path);

// Index of `name` in table.columns; throws FileError naming the table (and its file) when absent.
std::size_t ColumnIndex(const Table& table, const std::string& name);
// The values of one column.
std::vector<double> Column(const Table& table, const std::string& name);

}  // namespace magpend
