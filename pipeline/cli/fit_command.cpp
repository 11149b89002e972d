#include "cli/fit_command.hpp"

#include <cstdio>
#include <sstream>

#include "cli/probe.hpp"

namespace magpend {

EncoderLog ReadAnyLog(const std::filesystem::path& file, const LvmChannels& lvm) {
  std::string ext = file.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".lvm" ? ReadLvm(file, lvm) : ReadEncoderLog(file);
}

TrajectoryFitResult FitLogs(const FitLogRequest& q) {
  if (q.logs.empty()) throw std::invalid_argument("no log given (--log FILE)");
  std::vector<EncoderLog> logs;
  for (const auto& f : q.logs) logs.push_back(ReadAnyLog(f, q.lvm));
  const PendulumParameters start =
      ResolveCliParameters(q.model, q.overrides, std::nullopt, q.sigma_nm_per_a, nullptr);
  return FitTrajectories(q.model, start, logs, q.options);
}

std::string FormatFit(const TrajectoryFitResult& r) {
  std::ostringstream out;
  char buf[256];
  out << "model " << ModelName(r.model) << " fitted to " << r.traces.size() << " log(s), "
      << r.samples << " samples in " << r.segments << " segments: " << (r.ok ? "ok" : "FAILED")
      << (r.converged ? ", converged" : ", not converged") << "\n";
  if (!r.ok && r.parameters.empty()) {
    out << "  " << r.message << "\n";
    return out.str();
  }
  std::snprintf(buf, sizeof buf, "  %-8s %-12s %14s %14s %29s\n", "name", "unit", "start", "value",
                "95 % interval");
  out << buf;
  for (const auto& p : r.parameters) {
    if (p.free)
      std::snprintf(buf, sizeof buf, "  %-8s %-12s %14.6g %14.6g  [%12.6g, %12.6g]\n",
                    p.name.c_str(), p.unit.c_str(), p.start, p.value, p.ci95_lo, p.ci95_hi);
    else
      std::snprintf(buf, sizeof buf, "  %-8s %-12s %14.6g %14s  (fixed)\n", p.name.c_str(),
                    p.unit.c_str(), p.start, "");
    out << buf;
  }
  std::snprintf(buf, sizeof buf,
                "  residual %.3g rad rms (noise %.3g rad; scale %.3g, AR(1) widening %.3g); "
                "cost %.6g -> %.6g in %d iterations, %.1f s\n",
                r.rms_residual_rad, r.noise_rad, r.residual_scale, r.interval_inflation,
                r.initial_cost, r.cost, r.iterations, r.seconds);
  out << buf;
  for (const auto& w : r.warnings) out << "  warning: " << w << "\n";
  if (!r.ok) out << "  " << r.message << "\n";
  return out.str();
}

}  // namespace magpend
