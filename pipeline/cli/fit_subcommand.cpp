// `magpend fit`: model 1 or 2 fitted to encoder logs from the command line (FitLogs,
// fit_command.hpp).
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/io/csv.hpp"
#include "core/io/format.hpp"
#include "core/model/fit_parameters.hpp"
#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/fit_command.hpp"

namespace magpend::cli {
namespace {

struct FitArgs {
  std::string model = "2", free, trace, intervals = "profile";
  std::vector<std::string> logs, sets;
  double sigma_nm_per_a = 0, offset_rad = 0;
  std::vector<double> window_s;
  double segment_s = TrajectoryFitOptions{}.segment_s;
  bool json = false;
  LvmChannels lvm;
  TableLogFormat table;
  CLI::Option* sigma_option = nullptr;
  CLI::Option* offset_option = nullptr;
};

// A positive finite number, or a ValidationError naming the option.
double Positive(const std::string& option, double v) {
  if (!std::isfinite(v) || v <= 0)
    throw CLI::ValidationError(option, FormatNumber(v, 6) + " is not a positive finite number");
  return v;
}

FitLogRequest ParseFitRequest(const FitArgs& o) {
  FitLogRequest q;
  ParseModel(o.model, &q.model);
  // Every input is checked here, before a log is read or a fit starts: a problem with one is
  // bad input (exit 2), not a failed fit.
  for (const auto& f : o.logs) {
    if (const std::string why = CheckLogFile(f, false); !why.empty())
      throw CLI::ValidationError("--log", why);
    q.logs.emplace_back(f);
  }
  q.lvm = o.lvm;
  Positive("--lvm-counts-per-rev", q.lvm.counts_per_rev);
  q.table = o.table;
  // The delimiter and decimal separator as characters, too.
  if (q.table.delimiter == ",") q.table.delimiter = "comma";
  if (q.table.delimiter == ";") q.table.delimiter = "semicolon";
  if (q.table.decimal == ".") q.table.decimal = "point";
  if (q.table.decimal == ",") q.table.decimal = "comma";
  for (const auto& [option, v] : {std::pair{"--counts-per-rev", q.table.counts_per_rev},
                                  std::pair{"--angle-resolution", q.table.angle_resolution},
                                  std::pair{"--sample-rate", q.table.sample_rate_hz}})
    if (v != 0) Positive(option, v);
  if (q.table.delimiter == "comma" && q.table.decimal == "comma")
    throw CLI::ValidationError("--decimal",
                               "comma with --delimiter comma is ambiguous ('1,5': one number or "
                               "two?)");
  std::stringstream names(o.free);
  for (std::string name; std::getline(names, name, ',');)
    if (!name.empty()) q.options.free.push_back(name);
  ParseOverrides(o.sets, &q.overrides);
  if (o.sigma_option->count() > 0) q.sigma_nm_per_a = Positive("--sigma", o.sigma_nm_per_a);
  q.options.segment_s = Positive("--segment", o.segment_s);
  q.options.intervals = o.intervals;
  if (o.offset_option->count() > 0) q.angle_offset_rad = o.offset_rad;
  if (!o.window_s.empty()) {
    const auto w = NumberPair("--window", o.window_s, "from,to in s, e.g. 2,20");
    q.options.from_s = w[0];
    q.options.to_s = w[1];
    if (!(q.options.from_s >= 0 && q.options.to_s > q.options.from_s))
      throw CLI::ValidationError(
          "--window",
          "expected 0 <= from < to, got " + FormatNumber(w[0], 6) + "," + FormatNumber(w[1], 6));
  }
  std::string why;
  if (!q.options.IsValid(&why)) throw CLI::ValidationError("--free", why);
  for (const auto& f : q.options.free)
    if (!FitParameterUsedBy(q.model, FitParameterIndex(f)))
      throw CLI::ValidationError("--free",
                                 "'" + f + "' is not a parameter of model " + ModelName(q.model));
  return q;
}

int FitAndPrint(const FitArgs& o) {
  const TrajectoryFitResult r = FitLogs(ParseFitRequest(o));
  if (!o.trace.empty() && !r.traces.empty()) WriteCsv(FitTraceTable(r, 1), o.trace);
  std::cout << (o.json ? r.ToJson().dump(2) + "\n" : FormatFit(r));
  if (!r.ok) std::cerr << "magpend: the fit failed: " << r.message << "\n";
  return r.ok ? kOk : kComputationFailed;
}

// A foreign CSV/TSV/text log's format (TableLogFormat; docs/logs.md).
void AddTableOptions(CLI::App* fit, TableLogFormat* t) {
  fit->add_option("--time-column", t->time,
                  "table: the time column, by header name or as #k (the k-th, from 1)");
  fit->add_option("--angle-column", t->angle, "table: the angle column, by name or as #k");
  fit->add_option("--current-1-column", t->current_1, "table: coil 1 current column (A)");
  fit->add_option("--current-2-column", t->current_2, "table: coil 2 current column (A)");
  fit->add_option("--angle-unit", t->angle_unit, "table: counts, deg or rad")
      ->check(CLI::IsMember({"counts", "deg", "rad"}))
      ->capture_default_str();
  fit->add_option("--time-unit", t->time_unit, "table: s or ms")
      ->check(CLI::IsMember({"s", "ms"}))
      ->capture_default_str();
  AddNumber(fit, "--counts-per-rev", &t->counts_per_rev,
            "table: encoder counts per revolution (needed for --angle-unit counts)");
  AddNumber(fit, "--angle-resolution", &t->angle_resolution,
            "table: the angle's step in its unit (default: read from the data)");
  AddNumber(fit, "--sample-rate", &t->sample_rate_hz,
            "table: the sample rate, Hz (needed without --time-column; else checked)");
  fit->add_option("--delimiter", t->delimiter,
                  "table: comma, semicolon, tab or whitespace (default: detected)")
      ->check(CLI::IsMember({"comma", "semicolon", "tab", "whitespace", ",", ";"}));
  fit->add_option("--decimal", t->decimal, "table: point or comma (default: detected)")
      ->check(CLI::IsMember({"point", "comma", ".", ","}));
  fit->add_option("--skip-lines", t->skip_lines, "table: lines to skip at the top")
      ->check(CLI::NonNegativeNumber);
  fit->add_flag("--skip-non-data", t->skip_non_data,
                "table: skip lines that are not data rows (firmware text, blank lines, comments), "
                "noted");
}

}  // namespace

Command AddFitCommand(CLI::App& app) {
  auto o = std::make_shared<FitArgs>();
  CLI::App* fit =
      app.add_subcommand("fit",
                         "Fit model 1 or 2 to encoder logs (magpend CSV, LabVIEW LVM or a "
                         "foreign CSV/TSV/text table)");
  fit->add_option("--model", o->model, "1 or 2")
      ->check(CLI::IsMember({"1", "2"}))
      ->capture_default_str();
  fit->add_option("--log", o->logs,
                  "log file(s): magpend log v1, .lvm, or a table read with the table options")
      ->required();
  fit->add_option("--free", o->free,
                  "parameters to fit, comma-separated: J, beta, C, gamma, Mc, Ms, vs, chi, alpha, "
                  "and a, b (model 2) or sigma, epsilon (model 1)")
      ->required();
  fit->add_option("--set", o->sets, "start value of a parameter, key=value (spec keys)");
  o->sigma_option = AddNumber(fit, "--sigma", &o->sigma_nm_per_a,
                              "model 1 start sigma in N m/A (default: fit to model 2)");
  AddNumber(fit, "--segment", &o->segment_s, "shooting segment length, s")->capture_default_str();
  AddNumbers(fit, "--window", &o->window_s, "fitted time window from,to in s (default: all)");
  fit->add_option("--trace", o->trace, "write data and fitted theta to this CSV");
  fit->add_flag("--json", o->json, "print JSON");
  o->offset_option = AddNumber(fit, "--angle-offset", &o->offset_rad,
                               "the logs' known angle offset (theta_measured - theta), rad: "
                               "held fixed (default: fitted for every log)");
  fit->add_option("--intervals", o->intervals, "profile (profile likelihood) or linearised")
      ->check(CLI::IsMember({"profile", "linearised"}))
      ->capture_default_str();
  fit->add_option("--lvm-angle", o->lvm.angle,
                  "LVM: the angle channel, by name or as #k (the k-th channel, from 1)");
  fit->add_option("--lvm-angle-unit", o->lvm.angle_unit, "LVM: counts, deg or rad")
      ->check(CLI::IsMember({"counts", "deg", "rad"}))
      ->capture_default_str();
  fit->add_option("--lvm-current-1", o->lvm.current_1,
                  "LVM: coil 1 current channel (A), by name or as #k");
  fit->add_option("--lvm-current-2", o->lvm.current_2,
                  "LVM: coil 2 current channel (A), by name or as #k");
  fit->add_option("--lvm-encoding", o->lvm.encoding,
                  "LVM: the channel names' encoding: utf-8, windows-1250 (Central Europe) or "
                  "windows-1252 (Western Europe)")
      ->check(CLI::IsMember({"utf-8", "windows-1250", "windows-1252"}))
      ->capture_default_str();
  fit->add_option("--lvm-segment", o->lvm.segment,
                  "LVM: the data segment to read (1, 2, ...; 0: all, concatenated)")
      ->capture_default_str();
  AddNumber(fit, "--lvm-counts-per-rev", &o->lvm.counts_per_rev,
            "LVM: encoder counts per revolution")
      ->capture_default_str();
  AddTableOptions(fit, &o->table);
  return {fit, [o] { return FitAndPrint(*o); }};
}

}  // namespace magpend::cli
