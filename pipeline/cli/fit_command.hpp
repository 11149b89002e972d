// fit_command.hpp: `magpend fit`: fit model 1 or 2 to one or more encoder logs from the command
// line, without a spec.
//
// Logs ending in .lvm are read as LabVIEW LVM with the request's channel map; any other as
// magpend's CSV log when it opens with "# magpend-log", else as a foreign table with the
// request's table format (core/io/table_log.hpp; without one, an error that says what the file
// looks like and which options to give). Parameters start from the paper preset with the request's
// overrides (σ for model 1 from the σ fit unless given); parameters not freed keep those values.
// The JSON is TrajectoryFitResult::ToJson: {"parameters": {"a": {"value", "ci95": [lo, hi], …}, …},
// "cost", "converged", "ok", "warnings", …}.
//
//   FitLogRequest q;  q.model = ModelKind::kFitted;  q.logs = {"run.csv"};  q.free = {"a", "b"};
//   TrajectoryFitResult r = FitLogs(q);   // throws LogError / FileError for a bad log
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/io/csv.hpp"
#include "core/io/lvm.hpp"
#include "core/io/table_log.hpp"
#include "fits/trajectory_fit.hpp"

namespace magpend {

struct FitLogRequest {
  ModelKind model = ModelKind::kFitted;
  std::vector<std::filesystem::path> logs;
  LvmChannels lvm;                          // for .lvm logs
  TableLogFormat table;                     // for foreign CSV/TSV/text logs
  std::map<std::string, double> overrides;  // ParameterFields() keys
  std::optional<double> sigma_nm_per_a;     // model 1 start; default: the σ fit
  std::optional<double> angle_offset_rad;   // every log's known offset; default: fitted
  TrajectoryFitOptions options;             // options.free: the freed parameters
};

// Reads one log: .lvm: LVM with `lvm`; a file that opens with "# magpend-log": magpend's CSV;
// otherwise a foreign table with `table` when given (TableLogFormat::Given), else a LogError
// that describes the file and names the options.
EncoderLog ReadAnyLog(const std::filesystem::path& file, const LvmChannels& lvm,
                      const TableLogFormat& table);
// Whether ReadAnyLog reads `file` as LVM: its extension is .lvm, in any case.
bool IsLvmFile(const std::filesystem::path& file);

// Reads the logs and fits. Throws LogError or FileError for an unreadable log and
// std::invalid_argument for bad parameters or a fitted window with too few samples of a log; a
// failed fit returns ok = false with its message.
TrajectoryFitResult FitLogs(const FitLogRequest& request);

// The fitted model over the data, every stride-th sample of each log: columns log, t_s,
// theta_data_rad, theta_model_rad.
Table FitTraceTable(const TrajectoryFitResult& fit, std::size_t stride);

// A plain-text table of a fit for people: estimates, intervals, residuals, warnings.
std::string FormatFit(const TrajectoryFitResult& fit);

}  // namespace magpend
