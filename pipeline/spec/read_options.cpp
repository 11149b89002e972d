#include "pipeline/spec/read_options.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/io/utf8.hpp"

namespace magpend::spec_detail {

bool ValidId(const std::string& id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) ||
           std::isdigit(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

void ReadEquilibriaOptions(MapReader& m, EquilibriaOptions* o) {
  if (auto v = m.TakeInteger("grid_points", 3, 100000000)) o->grid_points = static_cast<int>(*v);
  o->theta_min_rad = m.TakeNumber("theta_min_rad", o->theta_min_rad, Range{-10 * kPi, 10 * kPi});
  o->theta_max_rad = m.TakeNumber("theta_max_rad", o->theta_max_rad, Range{-10 * kPi, 10 * kPi});
  o->degenerate_torque_nm =
      m.TakeNumber("degenerate_torque_nm", o->degenerate_torque_nm, Range{0, 1, true});
  std::string why;
  if (!o->IsValid(&why)) m.Error("theta_max_rad", why);
}

void ReadStrobeOptions(MapReader& m, StrobeOptions* o) {
  o->transient_periods = m.TakeNumber("transient_periods", o->transient_periods, Range{0, 1e7});
  if (auto v = m.TakeInteger("sample_periods", 2, 10000000))
    o->sample_periods = static_cast<int>(*v);
  o->tolerance_rad = m.TakeNumber("tolerance_rad", o->tolerance_rad, Range{0, 1, true});
  o->still_threshold_rad =
      m.TakeNumber("still_threshold_rad", o->still_threshold_rad, Range{0, 1, true});
  std::string why;
  if (!o->IsValid(&why)) m.Error("sample_periods", why);
}

void ReadKernelMethod(MapReader& m, StepMethod* method, StepControl* control) {
  if (auto v = m.TakeChoice("kernel_method", {"rk4", "dopri5"}))
    *method = *v == "dopri5" ? StepMethod::kDopri5 : StepMethod::kRk4;
  StepControl& c = *control;
  // The step control is dopri5's: with the fixed-step rk4 these keys would mean nothing. The
  // bounds are what double precision can deliver: a relative tolerance below 1e-13 (a few hundred
  // ulps) or a step bound below 1 µs makes the step size control take steps without end.
  const auto rtol = m.TakeNumber("kernel_rtol", Range{1e-13, 1e-2});
  const auto atol = m.TakeNumber("kernel_atol", Range{1e-15, 1});
  const auto max_step = m.TakeNumber("kernel_max_step_s", Range{1e-6, 1});
  if (*method == StepMethod::kRk4)
    for (const auto& [key, given] :
         {std::pair{"kernel_rtol", rtol.has_value()}, std::pair{"kernel_atol", atol.has_value()},
          std::pair{"kernel_max_step_s", max_step.has_value()}})
      if (given)
        m.Error(key, std::string(key) +
                         " sets dopri5's step control; with kernel_method rk4 (fixed steps, "
                         "steps_per_period) it means nothing: drop it or set kernel_method: "
                         "dopri5");
  if (rtol) c.rtol = *rtol;
  if (atol) c.atol = *atol;
  if (max_step) c.max_step_s = *max_step;
}

void ReadStrobeCellsStepping(MapReader& m, StrobeCellsOptions* engine) {
  StrobeCellsOptions& e = *engine;
  if (auto v = m.TakeInteger("steps_per_period", 8, 1000000)) e.steps_per_period = int(*v);
  e.max_step_s = m.TakeNumber("max_step_s", e.max_step_s, Range{0, 1, true});
  if (auto v = m.TakeBool("early_exit")) e.early_exit = *v;
  e.exit_tolerance_rad =
      m.TakeNumber("exit_tolerance_rad", e.exit_tolerance_rad, Range{0, 1e-3, true});
  if (auto v = m.TakeInteger("exit_repeats", 2, 1000)) e.exit_repeats = int(*v);
  ReadKernelMethod(m, &e.method, &e.control);
}

// A grid axis {from, to, count}; from/to may be required.
void ReadAxis(MapReader m, Range range, long max_count, double* from, double* to, int* count) {
  *from = m.TakeNumber("from", *from, range);
  *to = m.TakeNumber("to", *to, range);
  if (auto c = m.TakeInteger("count", 2, max_count)) *count = static_cast<int>(*c);
  if (!(*to > *from)) m.Error("to", "to must exceed from");
  m.Finish();
}

std::array<double, 2> ReadState(MapReader& m, const std::string& key, std::array<double, 2> v) {
  if (auto ic = m.TakeNumberList(key, 2)) v = {(*ic)[0], (*ic)[1]};
  return v;
}

void ReadInitialStates(MapReader& m, std::vector<std::array<double, 2>>* out) {
  if (const YAML::Node ics = m.TakeNode("initial_states"); ics.IsDefined()) {
    out->clear();
    if (!ics.IsSequence() || ics.size() == 0)
      m.Error("initial_states", "expected a list of [theta_rad, velocity_rad_per_s]");
    for (std::size_t k = 0; ics.IsSequence() && k < ics.size(); ++k) {
      const std::string path = m.path() + ".initial_states[" + std::to_string(k) + "]";
      if (!ics[k].IsSequence() || ics[k].size() != 2) {
        m.diagnostics()->Add(ics[k].Mark(), path, "expected [theta_rad, velocity_rad_per_s]");
        continue;
      }
      const auto th = m.NumberFromNode(ics[k][0], path + "[0]", Range{-100, 100});
      const auto v = m.NumberFromNode(ics[k][1], path + "[1]", Range{-1000, 1000});
      out->push_back({th.value_or(0), v.value_or(0)});
    }
  }
}

void ReadSpectrumOptions(MapReader sp, SpectrumOptions* o) {
  if (auto w = sp.TakeChoice("window", {"hann", "rectangular"})) o->window = *w;
  o->peak_threshold = sp.TakeNumber("peak_threshold", o->peak_threshold, Range{0, 1, true});
  if (auto v = sp.TakeInteger("max_peaks", 1, 100)) o->max_peaks = static_cast<int>(*v);
  sp.Finish();
}

void ReadLogResponseOptions(MapReader& m, LogResponseOptions* o) {
  o->transient_s = m.TakeNumber("transient_s", o->transient_s, Range{0, 1e6});
  if (auto v = m.TakeInteger("samples_per_period", 16, 4096))
    o->samples_per_period = static_cast<int>(*v);
  o->tolerance_rad = m.TakeNumber("tolerance_rad", o->tolerance_rad, Range{0, 10, true});
  if (auto v = m.TakeInteger("velocity_half_window", 2, 1000))
    o->velocity_half_window = static_cast<int>(*v);
  ReadSpectrumOptions(m.TakeMap("spectrum"), &o->spectrum);
  if (auto v = m.TakeBool("lyapunov")) o->lyapunov = *v;
  if (auto v = m.TakeInteger("lyapunov_phases", 1, 256)) o->lyapunov_phases = static_cast<int>(*v);
  o->lyapunov_horizon_periods =
      m.TakeNumber("lyapunov_horizon_periods", o->lyapunov_horizon_periods, Range{0, 1000, true});
}

void ReadMapClaims(MapReader& m, double* small_amplitude_a, double* sensitive_above_hz) {
  MapReader cl = m.TakeMap("claims");
  *small_amplitude_a = cl.TakeNumber("small_amplitude_a", *small_amplitude_a, Range{0, 10, true});
  *sensitive_above_hz =
      cl.TakeNumber("sensitive_above_hz", *sensitive_above_hz, Range{0, 1e3, true});
  cl.Finish();
}

void ReadResponseClaims(MapReader& m, ResponseClaimSpec* c) {
  MapReader cl = m.TakeMap("claims");
  if (auto e = cl.TakeStringList("spectral_peaks")) c->expected_peaks = *e;
  if (auto e = cl.TakeInteger("coexisting_chaotic_attractors", 1, 100))
    c->expected_chaotic_attractors = static_cast<int>(*e);
  cl.Finish();
}

namespace {

// A logs entry's table section: how a foreign CSV/TSV/text log is read (core/io/table_log.hpp).
template <class Column>
void ReadTableFormat(MapReader& l, const Column& column, TableLogFormat* t) {
  const bool given = l.Has("table");
  MapReader m = l.TakeMap("table");
  column(m, "time", &t->time);
  column(m, "angle", &t->angle);
  column(m, "current_1", &t->current_1);
  column(m, "current_2", &t->current_2);
  if (auto v = m.TakeChoice("angle_unit", {"counts", "deg", "rad"})) t->angle_unit = *v;
  if (auto v = m.TakeChoice("time_unit", {"s", "ms"})) t->time_unit = *v;
  t->counts_per_rev = m.TakeNumber("counts_per_rev", t->counts_per_rev, Range{0, 1e9, true});
  t->angle_resolution = m.TakeNumber("angle_resolution", t->angle_resolution, Range{0, 1e3, true});
  t->sample_rate_hz = m.TakeNumber("sample_rate_hz", t->sample_rate_hz, Range{0, 1e7, true});
  if (auto v = m.TakeChoice("delimiter", {"comma", "semicolon", "tab", "whitespace"}))
    t->delimiter = *v;
  if (auto v = m.TakeChoice("decimal", {"point", "comma"})) t->decimal = *v;
  if (auto v = m.TakeInteger("skip_lines", 0, 1000000)) t->skip_lines = static_cast<int>(*v);
  if (auto v = m.TakeBool("skip_non_data")) t->skip_non_data = *v;
  if (given && t->angle.empty())
    m.Error("angle", "required angle column is missing (a name or #k)");
  if (given && t->angle_unit == "counts" && !(t->counts_per_rev > 0))
    m.Error("counts_per_rev", "angle_unit counts (the default) needs counts_per_rev");
  if (given && t->time.empty() && !(t->sample_rate_hz > 0))
    m.Error("time", "give the time column, or sample_rate_hz for a file without times");
  if (t->delimiter == "comma" && t->decimal == "comma")
    m.Error("decimal",
            "delimiter comma with decimal comma is ambiguous ('1,5': one number or two?)");
  m.Finish();
}

}  // namespace

std::vector<LogSource> ReadLogSources(MapReader& m, const ExperimentSpec& s) {
  std::vector<LogSource> out;
  const YAML::Node logs = m.TakeNode("logs");
  if (!logs.IsDefined()) m.Error("logs", "required list of log sources is missing");
  if (logs.IsDefined() && (!logs.IsSequence() || logs.size() == 0))
    m.Error("logs", "expected a list of {experiment: id, runs: [...]} or {file: path}");
  for (std::size_t k = 0; logs.IsSequence() && k < logs.size(); ++k) {
    MapReader l(logs[k], m.path() + ".logs[" + std::to_string(k) + "]", m.diagnostics());
    LogSource src;
    if (auto e = l.TakeString("experiment")) {
      src.experiment = *e;
      if (!ValidId(*e)) l.Error("experiment", "'" + *e + "' is not an experiment id");
    }
    // Checked as integers in range before any conversion (3e9 is no int).
    if (auto runs = l.TakeIntegerList("runs", 0, kMaxRunNumber))
      for (long r : *runs) src.runs.push_back(static_cast<int>(r));
    if (auto f = l.TakeString("file")) {
      src.file = *f;
      if (src.file.is_relative()) src.file = s.source_file.parent_path() / src.file;
      // A missing file is the run's problem (the log may be copied in before it); one that exists
      // but is no regular file never becomes one.
      const std::string why = CheckLogFile(src.file, /*missing_ok=*/true);
      if (!why.empty()) l.Error("file", why);
    }
    if (l.Has("angle_offset_rad"))
      src.angle_offset_rad = l.TakeNumber("angle_offset_rad", 0.0, Range{-1e6, 1e6});
    MapReader lvm = l.TakeMap("lvm");
    // A channel or column by name, or by index: "#2", or a plain YAML integer (2); "2" quoted is
    // a name.
    const auto channel = [](MapReader& r, const std::string& key, std::string* out) {
      const YAML::Node n = r.TakeNode(key);
      if (!n.IsDefined()) return;
      if (!n.IsScalar()) {
        r.Error(key, "expected a name or an index (#2, or 2)");
        return;
      }
      const std::string v = n.Scalar();
      const bool digits = !v.empty() && v.find_first_not_of("0123456789") == std::string::npos;
      *out = n.Tag() == "?" && digits ? "#" + v : v;
      if (out->empty()) r.Error(key, "an empty name");
    };
    channel(lvm, "angle", &src.lvm.angle);
    if (auto v = lvm.TakeChoice("angle_unit", {"counts", "deg", "rad"})) src.lvm.angle_unit = *v;
    channel(lvm, "current_1", &src.lvm.current_1);
    channel(lvm, "current_2", &src.lvm.current_2);
    src.lvm.counts_per_rev =
        lvm.TakeNumber("counts_per_rev", src.lvm.counts_per_rev, Range{0, 1e9, true});
    if (auto v = lvm.TakeChoice("encoding", {"utf-8", "windows-1250", "windows-1252"}))
      src.lvm.encoding = *v;
    if (auto v = lvm.TakeInteger("segment", 0, 1000000)) src.lvm.segment = static_cast<int>(*v);
    lvm.Finish();
    ReadTableFormat(l, channel, &src.table);
    if (src.experiment.empty() == src.file.empty())
      l.Error("experiment", "give exactly one of experiment (a rig experiment's id) or file");
    if (src.table.Given() && src.file.extension() == ".lvm")
      l.Error("table", "a table format is for CSV, TSV and text logs; a .lvm file takes lvm:");
    l.Finish();
    for (const LogSource& o : out)
      if (o.experiment == src.experiment && o.file == src.file &&
          (src.runs.empty() || o.runs.empty() ||
           std::any_of(src.runs.begin(), src.runs.end(), [&](int r) {
             return std::find(o.runs.begin(), o.runs.end(), r) != o.runs.end();
           })))
        m.diagnostics()->Add(logs[k].Mark(), l.path(),
                             "names a log that an earlier entry of logs names already");
    out.push_back(src);
  }
  return out;
}

}  // namespace magpend::spec_detail
