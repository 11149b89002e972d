// log_options.hpp: the options that say how to read a log that is not magpend's own (LabVIEW
// LVM channels, a foreign CSV/TSV/text table; docs/logs.md), shared by `magpend fit` and
// `magpend identify`.
//
//   AddLogFormatOptions(sub, &lvm, &table);   // at declaration
//   CheckLogFormat(&lvm, &table);             // in the action: throws CLI::ValidationError
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/io/lvm.hpp"
#include "core/io/table_log.hpp"

namespace magpend::cli {

// Declares --lvm-angle … --lvm-counts-per-rev and the table options (--time-column …
// --skip-non-data) on `sub`, writing into *lvm and *table.
void AddLogFormatOptions(CLI::App* sub, LvmChannels* lvm, TableLogFormat* table);

// Checks the values the options gave and writes the delimiter and decimal separator by name
// (',' → comma); throws CLI::ValidationError naming the option.
void CheckLogFormat(LvmChannels* lvm, TableLogFormat* table);

// The log files given to `option`, each a regular file that exists (CheckLogFile), else a
// CLI::ValidationError naming the option and the file.
std::vector<std::filesystem::path> CheckedLogFiles(const std::string& option,
                                                   const std::vector<std::string>& files);

// `v` when it is a positive finite number, else a CLI::ValidationError naming the option.
double PositiveOption(const std::string& option, double v);

}  // namespace magpend::cli
