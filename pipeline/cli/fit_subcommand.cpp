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
#include "pipeline/cli/log_options.hpp"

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

FitLogRequest ParseFitRequest(const FitArgs& o) {
  FitLogRequest q;
  ParseModel(o.model, &q.model);
  // Every input is checked here, before a log is read or a fit starts: a problem with one is
  // bad input (exit 2), not a failed fit.
  q.logs = CheckedLogFiles("--log", o.logs);
  q.lvm = o.lvm;
  q.table = o.table;
  CheckLogFormat(&q.lvm, &q.table);
  std::stringstream names(o.free);
  for (std::string name; std::getline(names, name, ',');)
    if (!name.empty()) q.options.free.push_back(name);
  ParseOverrides(o.sets, &q.overrides);
  if (o.sigma_option->count() > 0) q.sigma_nm_per_a = PositiveOption("--sigma", o.sigma_nm_per_a);
  q.options.segment_s = PositiveOption("--segment", o.segment_s);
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
      ->type_name("FILE")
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
  fit->add_option("--trace", o->trace, "write data and fitted theta to this CSV")
      ->type_name("FILE");
  fit->add_flag("--json", o->json, "print JSON");
  o->offset_option = AddNumber(fit, "--angle-offset", &o->offset_rad,
                               "the logs' known angle offset (theta_measured - theta), rad: "
                               "held fixed (default: fitted for every log)");
  fit->add_option("--intervals", o->intervals, "profile (profile likelihood) or linearised")
      ->check(CLI::IsMember({"profile", "linearised"}))
      ->capture_default_str();
  AddLogFormatOptions(fit, &o->lvm, &o->table);
  return {fit, [o] { return FitAndPrint(*o); }};
}

}  // namespace magpend::cli
