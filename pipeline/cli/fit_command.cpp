#include "pipeline/cli/fit_command.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/analysis/summaries/shared.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/format.hpp"
#include "core/io/json_file.hpp"
#include "pipeline/cli/probe.hpp"
#include "pipeline/kinds/experiment.hpp"
#include "pipeline/kinds/registry.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

bool IsLvmFile(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".lvm";
}

EncoderLog ReadAnyLog(const std::filesystem::path& file, const LvmChannels& lvm,
                      const TableLogFormat& table) {
  if (IsLvmFile(file)) return ReadLvm(file, lvm);
  const std::string text = ReadLogText(file);
  if (IsMagpendLog(text)) return ParseEncoderLog(text, file.string());
  if (table.Given()) return ParseTableLog(text, file.string(), table);
  ThrowLogError(file.string(), 1, ForeignTableMessage(text));
}

namespace {

// "" when every log has enough samples in the fitted window for the fit to start (as
// fits/trajectory_fit asks: a Savitzky–Golay window of them), else which log has not: a window
// outside the data is an input problem, found before the fit.
std::string CheckFitWindow(const std::vector<EncoderLog>& logs, const TrajectoryFitOptions& o) {
  const long need = std::max(2L * o.velocity_half_window + 1, 4L);
  for (const EncoderLog& log : logs) {
    const long n = std::count_if(log.t_s.begin(), log.t_s.end(),
                                 [&](double t) { return t >= o.from_s && t <= o.to_s; });
    if (n < need)
      return log.source.string() + ": only " + std::to_string(n) +
             " samples in the fitted window [" + FormatNumber(o.from_s, 6) + ", " +
             FormatNumber(o.to_s, 6) + "] s (the log spans " +
             (log.t_s.empty() ? std::string("nothing")
                              : FormatNumber(log.t_s.front(), 6) + " to " +
                                    FormatNumber(log.t_s.back(), 6) + " s") +
             "), at least " + std::to_string(need) + " are needed";
  }
  return "";
}

}  // namespace

TrajectoryFitResult FitLogs(const FitLogRequest& q) {
  if (q.logs.empty()) throw std::invalid_argument("no log given (--log FILE)");
  std::vector<EncoderLog> logs;
  for (const auto& f : q.logs) {
    logs.push_back(ReadAnyLog(f, q.lvm, q.table));
    logs.back().known_offset_rad = q.angle_offset_rad;
  }
  if (const std::string why = CheckFitWindow(logs, q.options); !why.empty())
    throw std::invalid_argument(why);
  const PendulumParameters start =
      ResolveCliParameters(q.model, q.overrides, std::nullopt, q.sigma_nm_per_a, nullptr);
  return FitTrajectories(q.model, start, logs, q.options);
}

Table FitTraceTable(const TrajectoryFitResult& r, std::size_t stride) {
  Table trace = tables::kFitTrace.Make();
  for (std::size_t l = 0; l < r.traces.size(); ++l)
    for (std::size_t k = 0; k < r.traces[l].t_s.size(); k += stride)
      trace.AddRow({static_cast<double>(l), r.traces[l].t_s[k], r.traces[l].theta_data_rad[k],
                    r.traces[l].theta_model_rad[k]});
  return trace;
}

bool LoadLogSources(const std::vector<LogSource>& list, const std::filesystem::path& out_root,
                    std::vector<EncoderLog>* logs, std::vector<nlohmann::json>* truths,
                    nlohmann::json* sources, std::string* why) {
  *sources = nlohmann::json::array();
  try {
    for (const auto& src : list) {
      if (src.file.empty()) {
        const std::filesystem::path dir = out_root / src.experiment;
        std::error_code ec;
        if (!std::filesystem::exists(dir / "result.json", ec))
          throw std::runtime_error("logs: experiment '" + src.experiment + "' has not run (no " +
                                   (dir / "result.json").string() + ")");
        const nlohmann::json result = ReadJsonObject(dir / "result.json");
        // A rig experiment: a kind of the rig, or a protocol kind that the rig ran.
        const KindInfo* kind = FindKind(result["analysis"].value("kind", ""));
        const bool rig_ran = kind != nullptr && kind->role.source == report::Source::kProtocol &&
                             SummaryOf<ProtocolSourceView>(result, kView).source == "rig";
        if ((kind == nullptr || kind->role.source != report::Source::kRig) && !rig_ran)
          throw std::runtime_error("logs: experiment '" + src.experiment +
                                   "' is not a rig experiment (analysis kind rig, or a protocol "
                                   "kind run by the rig: equilibrium_ramp, small_oscillations, "
                                   "stepped_sine)");
        const nlohmann::json truth = ReadJsonObject(dir / "logs/truth.json");
        const int n = static_cast<int>(truth["runs"].size());
        std::vector<int> runs = src.runs;
        if (runs.empty())
          for (int k = 0; k < n; ++k) runs.push_back(k);
        for (int k : runs) {
          if (k >= n)
            throw std::runtime_error("logs: experiment '" + src.experiment + "' has runs 0.." +
                                     std::to_string(n - 1) + ", not " + std::to_string(k));
          const std::filesystem::path file = dir / ("logs/run_" + std::to_string(k) + ".csv");
          logs->push_back(ReadEncoderLog(file));
          logs->back().known_offset_rad = src.angle_offset_rad;
          truths->push_back(truth["runs"][static_cast<std::size_t>(k)]["model_equivalent"]);
          sources->push_back({{"experiment", src.experiment}, {"run", k}, {"file", file.string()}});
        }
      } else {
        if (const std::string bad = CheckLogFile(src.file, false); !bad.empty())
          throw LogError(bad);
        logs->push_back(ReadAnyLog(src.file, src.lvm, src.table));
        logs->back().known_offset_rad = src.angle_offset_rad;
        truths->emplace_back(nullptr);
        sources->push_back({{"file", src.file.string()}});
      }
    }
  } catch (const std::exception& e) {  // LogError, FileError, JSON errors
    *why = std::string("reading the logs failed: ") + e.what();
    return false;
  }
  return true;
}

AnalysisOutput RunFit(const FitAnalysis& a, const PendulumParameters& start,
                      const ExperimentSpec& s, const std::filesystem::path& out_root) {
  AnalysisOutput out;
  std::vector<EncoderLog> logs;
  std::vector<nlohmann::json> truths;  // the rig's model-equivalent values per log, or null
  nlohmann::json sources;
  std::string why;
  if (!LoadLogSources(a.logs, out_root, &logs, &truths, &sources, &why))
    return AnalysisOutput::BadInput(why);
  if (const std::string w = CheckFitWindow(logs, a.options); !w.empty())
    return AnalysisOutput::BadInput("analysis.window_s: " + w);
  const TrajectoryFitResult r = FitTrajectories(s.model, start, logs, a.options);
  nlohmann::json fit = r.ToJson();
  fit["id"] = s.id;
  fit["sources"] = sources;
  // Against the rig's truth, where every log comes from the rig and they agree (each log's offset
  // against its own).
  Table estimates = tables::kEstimates.Make();
  nlohmann::json truth_cmp = nlohmann::json::object();
  const bool all_rig =
      !truths.empty() && std::all_of(truths.begin(), truths.end(),
                                     [](const nlohmann::json& t) { return t.is_object(); });
  const auto compare = [&](const FittedParameter& p, double truth, const std::string& name) {
    if (!std::isfinite(truth)) return;
    const double scale = std::abs(truth) > 0 ? std::abs(truth) : 1.0;
    truth_cmp[name] = {{"truth", truth},
                       {"value", p.value},
                       {"relative_error", (p.value - truth) / scale},
                       {"inside_ci95", truth >= p.ci95_lo && truth <= p.ci95_hi}};
  };
  int index = 0;
  for (const auto& p : r.parameters) {
    if (!p.free) continue;
    double truth = NAN;
    if (all_rig && truths.front().contains(p.name)) {
      truth = truths.front()[p.name].get<double>();
      bool same = true;
      for (const auto& t : truths) same = same && t.contains(p.name) && t[p.name] == truth;
      if (!same) truth = NAN;
    }
    estimates.AddRow({static_cast<double>(index++), p.start, p.value, p.ci95_lo, p.ci95_hi,
                      p.linear_lo, p.linear_hi, truth});
    compare(p, truth, p.name);
  }
  for (std::size_t l = 0; l < r.offsets.size(); ++l) {
    const FittedParameter& p = r.offsets[l].offset;
    if (!p.free) continue;
    const double truth = all_rig && l < truths.size() && truths[l].contains("offset")
                             ? truths[l]["offset"].get<double>()
                             : NAN;
    estimates.AddRow({static_cast<double>(index++), p.start, p.value, p.ci95_lo, p.ci95_hi,
                      p.linear_lo, p.linear_hi, truth});
    compare(p, truth, r.offsets.size() == 1 ? "offset" : "offset[" + std::to_string(l) + "]");
  }
  fit["against_rig_truth"] = truth_cmp;
  out.files.emplace_back("fit.json", fit.dump(2) + "\n");
  out.summary = fit;
  // The traces at 200 Hz (every fifth sample of a 1 kHz log) for the figure.
  out.tables.push_back(FitTraceTable(r, 5));
  out.tables.push_back(std::move(estimates));
  if (!r.ok) {
    out.ok = false;
    out.message = "the fit failed: " + r.message;
  }
  return out;
}

std::string FormatFit(const TrajectoryFitResult& r) {
  std::ostringstream out;
  out << "model " << ModelName(r.model) << " fitted to " << r.traces.size() << " log(s), "
      << r.samples << " samples in " << r.segments << " segments: " << (r.ok ? "ok" : "FAILED")
      << (r.converged ? ", converged" : ", not converged") << "\n";
  if (!r.ok && r.parameters.empty()) {
    out << "  " << r.message << "\n";
    return out.str();
  }
  // Columns: name and unit left-aligned, numbers right-aligned as %.6g.
  const auto g6 = [](double v, std::size_t width) { return PadLeft(FormatNumber(v, 6), width); };
  const auto g3 = [](double v) { return FormatNumber(v, 3); };
  const auto interval = [&](double lo, double hi, bool open_lo, bool open_hi) {
    return std::string(open_lo ? "(" : "[") + g6(lo, 12) + ", " + g6(hi, 12) +
           (open_hi ? ")" : "]");
  };
  out << "  " << PadRight("name", 10) << " " << PadRight("unit", 12) << " " << PadLeft("start", 14)
      << " " << PadLeft("value", 14) << "  " << PadLeft("95 % interval", 28) << "  "
      << PadLeft("linearised", 28) << "\n";
  const auto row = [&](const std::string& name, const FittedParameter& p) {
    out << "  " << PadRight(name, 10) << " " << PadRight(p.unit, 12) << " " << g6(p.start, 14);
    if (p.free)
      out << " " << g6(p.value, 14) << "  " << interval(p.ci95_lo, p.ci95_hi, p.open_lo, p.open_hi)
          << "  " << interval(p.linear_lo, p.linear_hi, false, false) << "\n";
    else if (!p.interval.empty())
      out << " " << g6(p.value, 14) << "  (" << p.interval << ")\n";
    else
      out << " " << PadLeft("", 14) << "  (fixed)\n";
  };
  for (const auto& p : r.parameters) row(p.name, p);
  for (std::size_t l = 0; l < r.offsets.size(); ++l)
    row(r.offsets.size() == 1 ? "offset" : "offset[" + std::to_string(l) + "]",
        r.offsets[l].offset);
  out << "  intervals: " << r.interval_method << "\n";
  out << "  residual " << g3(r.rms_residual_rad) << " rad rms = " << g3(r.residual_to_noise)
      << " x the noise (" << g3(r.noise_rad) << " rad; scale " << g3(r.residual_scale)
      << ", AR(1) widening " << g3(r.interval_inflation) << "); cost "
      << FormatNumber(r.initial_cost, 6) << " -> " << FormatNumber(r.cost, 6) << " in "
      << r.iterations << " iterations, " << r.profile_solves << " profile re-solves, "
      << FormatFixed(r.seconds, 1) << " s\n";
  for (std::size_t l = 0; l < r.offsets.size(); ++l)
    if (r.offsets[l].revolutions != 0)
      out << "  " << r.offsets[l].source << ": the counter's zero is " << r.offsets[l].revolutions
          << " revolution(s) from the data; the offset is taken modulo a revolution\n";
  for (const auto& w : r.warnings) out << "  warning: " << w << "\n";
  if (!r.ok) out << "  " << r.message << "\n";
  return out.str();
}

}  // namespace magpend
