// identify_command.hpp: `magpend identify LOG...`: any pendulum's free decay, read as its owner
// has it, identified with the friction law the data supports (fits/free_decay.hpp), and a small
// report (docs/identify.md).
//
// The logs are read as `magpend fit` reads them (ReadAnyLog: magpend CSV, LVM, or a foreign table
// with the declared format). What each column was taken to be is said first. Into `out`:
//   identify.json   FreeDecayResult::ToJson plus "read" (how each log was read);
//   identify.png    the data and the fitted trajectory, the residual against the noise, and the
//                   decay envelope with every friction law's;
//   trace.csv       log, t_s, theta_data_rad, theta_model_rad, residual_rad (the chosen law);
//   index.html      the sentences, the tables and the figure, one page.
// Every file is written atomically.
//
//   IdentifyRequest q;  q.logs = {"decay.csv"};  q.table.time = "ms";  ...
//   IdentifyOutcome o = Identify(q);   // throws LogError / FileError for a bad log
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/io/lvm.hpp"
#include "core/io/table_log.hpp"
#include "fits/free_decay.hpp"

namespace magpend {

struct IdentifyRequest {
  std::vector<std::filesystem::path> logs;
  LvmChannels lvm;
  TableLogFormat table;
  FreeDecayOptions options;
  std::filesystem::path out;  // empty: no files
};

struct IdentifyOutcome {
  FreeDecayResult result;
  std::vector<std::string> read;                // per log: how it was read, in words
  std::vector<std::vector<std::string>> notes;  // per log, what the reader did (skipped lines,
                                                // wraps, the rate)
};

// Reads, identifies and (with request.out) writes the report. Throws LogError / FileError for a
// log that cannot be read, std::invalid_argument for bad options.
IdentifyOutcome Identify(const IdentifyRequest& request);

// The outcome for people: how the logs were read, the laws compared, the chosen parameters with
// their intervals, what the data does and does not determine.
std::string FormatIdentify(const IdentifyOutcome& outcome);

// The JSON of identify.json.
nlohmann::json IdentifyJson(const IdentifyOutcome& outcome);

}  // namespace magpend
