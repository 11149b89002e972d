// `magpend identify LOG...`: any pendulum's free decay identified, with a small report
// (Identify, identify_command.hpp).
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/io/format.hpp"
#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/identify_command.hpp"
#include "pipeline/cli/log_options.hpp"

namespace magpend::cli {
namespace {

struct IdentifyArgs {
  std::vector<std::string> logs;
  std::string out = "identify", laws;
  double inertia = 0, noise = 0, threshold = FreeDecayOptions{}.threshold;
  bool json = false, no_report = false;
  LvmChannels lvm;
  TableLogFormat table;
};

int IdentifyAndPrint(IdentifyArgs o) {
  IdentifyRequest q;
  q.logs = CheckedLogFiles("LOG", o.logs);
  CheckLogFormat(&o.lvm, &o.table);
  q.lvm = o.lvm;
  q.table = o.table;
  std::stringstream names(o.laws);
  for (std::string name; std::getline(names, name, ',');)
    if (!name.empty()) q.options.laws.push_back(name);
  if (o.inertia != 0) q.options.inertia_kg_m2 = PositiveOption("--inertia", o.inertia);
  if (o.noise != 0) q.options.noise_rad = PositiveOption("--noise", o.noise);
  q.options.threshold = o.threshold;
  if (!(o.threshold >= 1) || !std::isfinite(o.threshold))
    throw CLI::ValidationError("--threshold",
                               "must be >= 1 (noise units), got " + FormatNumber(o.threshold, 6));
  std::string why;
  if (!q.options.IsValid(&why)) throw CLI::ValidationError("--laws", why);
  if (!o.no_report) q.out = o.out;
  const IdentifyOutcome r = Identify(q);
  std::cout << (o.json ? IdentifyJson(r).dump(2) + "\n" : FormatIdentify(r));
  if (!o.json && !o.no_report) std::cout << "Report: " << (q.out / "index.html").string() << "\n";
  if (!r.result.ok) std::cerr << "magpend: not identified: " << r.result.message << "\n";
  return r.result.ok ? kOk : kComputationFailed;
}

}  // namespace

Command AddIdentifyCommand(CLI::App& app) {
  auto o = std::make_shared<IdentifyArgs>();
  CLI::App* sub = app.add_subcommand(
      "identify",
      "Identify any pendulum from its free-decay log(s): omega0^2 and the friction law the data "
      "support (viscous, Coulomb, quadratic drag, Stribeck), with a small report");
  sub->add_option("LOG", o->logs,
                  "free-decay log(s) of one pendulum: magpend log v1, .lvm, or a table read with "
                  "the table options")
      ->type_name("FILE")
      ->required();
  sub->add_option("--out", o->out,
                  "folder of the report (identify.json, identify.png, trace.csv, "
                  "index.html)")
      ->type_name("DIR")
      ->capture_default_str();
  sub->add_flag("--no-report", o->no_report, "write no files, only print");
  sub->add_flag("--json", o->json, "print JSON");
  sub->add_option("--laws", o->laws,
                  "friction laws to compare, comma-separated (default: all): viscous, coulomb, "
                  "quadratic, viscous+coulomb, viscous+quadratic, viscous+coulomb+stribeck");
  AddNumber(sub, "--inertia", &o->inertia,
            "the pendulum's moment of inertia J, kg m^2, when known: torques in N m as well");
  AddNumber(sub, "--noise", &o->noise, "the angle's noise, rad (default: estimated from the data)");
  AddNumber(sub, "--threshold", &o->threshold,
            "the largest residual, in noise units, that explains the data")
      ->capture_default_str();
  AddLogFormatOptions(sub, &o->lvm, &o->table);
  return {sub, [o] { return IdentifyAndPrint(*o); }};
}

}  // namespace magpend::cli
