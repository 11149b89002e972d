// log_source.hpp: a log named by a spec: a rig experiment's runs, or a file (magpend's CSV, LVM
// with a channel map, or a foreign table with its format), with its angle offset when known. Read
// by spec/read_options, loaded by pipeline/cli/fit_command (LoadLogSources).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/io/lvm.hpp"
#include "core/io/table_log.hpp"

namespace magpend {

struct LogSource {
  std::string experiment;      // a rig experiment's id ...
  std::vector<int> runs;       // ... and which of its runs (empty: all)
  std::filesystem::path file;  // or a log file (relative to the spec's folder)
  LvmChannels lvm;             // for a .lvm file
  TableLogFormat table;        // for a foreign CSV/TSV/text file (core/io/table_log.hpp)
  // The log's known angle offset (θ_measured − θ), rad: fits hold it fixed, analyses subtract
  // it; without it fits identify the offset and analyses take θ_measured as it is.
  std::optional<double> angle_offset_rad;
};

// "" when `file` is a regular file with a UTF-8 path (or, with missing_ok, does not exist), else
// why not: a log is read whole, so a FIFO would wait for a writer and /dev/zero never end, and its
// path is written into result.json.
std::string CheckLogFile(const std::filesystem::path& file, bool missing_ok);
// "directory", "FIFO", "character device", …
const char* FileTypeName(std::filesystem::file_type t);

}  // namespace magpend
