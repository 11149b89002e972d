#include "spec/spec.hpp"

#include <algorithm>
#include <cctype>
#include <numbers>

#include "io/atomic_file.hpp"
#include "spec/yaml_reader.hpp"

namespace magpend {

using spec_detail::Diagnostics;
using spec_detail::MapReader;
using spec_detail::Range;

std::string Diagnostic::ToString() const {
  // Appends instead of operator+ chains: GCC 12 gives a false -Wrestrict on "literal" + string&&.
  std::string s = file;
  if (line > 0) {
    s.append(":").append(std::to_string(line)).append(":").append(std::to_string(column));
  }
  s.append(": ");
  if (!key_path.empty()) s.append(key_path).append(": ");
  return s.append(message);
}

static std::string JoinDiagnostics(const std::vector<Diagnostic>& d) {
  std::string s;
  for (const auto& x : d) {
    if (!s.empty()) s += '\n';
    s += x.ToString();
  }
  return s;
}

SpecError::SpecError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(JoinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

std::shared_ptr<const Drive> DriveSpec::Make() const {
  if (kind == Kind::kConstant) return std::make_shared<ConstantDrive>(constant);
  return std::make_shared<SineDrive>(amplitude_1_a, amplitude_2_a, frequency_hz, phase_rad);
}

const char* AnalysisKindName(const AnalysisSpec& a) {
  static const char* kNames[] = {"equilibria",
                                 "equilibrium_sweep",
                                 "potential",
                                 "trajectory",
                                 "forced_response",
                                 "bifurcation",
                                 "harmonic_balance",
                                 "period_map",
                                 "basins",
                                 "rig",
                                 "fit",
                                 "logs",
                                 "rig_view"};
  static_assert(std::size(kNames) == std::variant_size_v<AnalysisSpec>, "a name per analysis");
  return kNames[a.index()];
}

std::vector<std::string> AnalysisTables(const AnalysisSpec& a) {
  switch (a.index()) {
    case 0:
      return {"equilibria"};
    case 1:
      return {"equilibria", "approximate_roots"};
    case 2:
      return {"potential", "extrema"};
    case 3:
      return {"trajectory", "maxima"};
    case 4:
      return {"portrait", "strobe", "spectrum", "peaks", "responses"};
    case 5:
      return {"maxima", "points"};
    case 6:
      return {"balance", "simulated"};
    case 7:
      return {"map", "reference"};
    case 8:
      return {"basins", "equilibria", "capture_times"};
    case 9:
    case 11:
      return {"portrait", "strobe", "spectrum", "peaks", "responses"};
    case 12:
      return {"geometry"};
    default:
      return {"fit_trace", "estimates"};
  }
}

std::vector<std::string> FigureKinds(const std::string& analysis_kind) {
  if (analysis_kind == "equilibrium_sweep") return {"equilibria", "eigenvalues"};
  if (analysis_kind == "potential") return {"potential"};
  if (analysis_kind == "trajectory")
    return {"time_series", "phase_portrait", "snapshot", "filmstrip", "multi_exposure"};
  if (analysis_kind == "forced_response")
    return {"phase_portrait", "spectrum",       "time_series", "snapshot",
            "filmstrip",      "multi_exposure", "attractor_3d"};
  if (analysis_kind == "rig_view") return {"rig_view", "signal_flow"};
  if (analysis_kind == "bifurcation") return {"maxima", "lyapunov", "period"};
  if (analysis_kind == "harmonic_balance") return {"amplitude"};
  if (analysis_kind == "period_map") return {"period_map"};
  if (analysis_kind == "basins") return {"basins"};
  if (analysis_kind == "rig" || analysis_kind == "logs")
    return {"phase_portrait", "time_series", "spectrum"};
  if (analysis_kind == "fit") return {"fit_trace", "fit_residual"};
  return {};
}

std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                          std::tolower(static_cast<unsigned char>(b[j - 1]));
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
        diag = up;
      }
    }
    return row[b.size()];
  };
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (const auto& c : candidates) {
    const std::size_t d = distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  // Close enough: a few edits, or the word is a prefix of the candidate ("alpha" → "alpha_rad").
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  if (best_d <= limit) return best;
  for (const auto& c : candidates)
    if (word.size() >= 3 && c.rfind(word, 0) == 0) return c;
  return "";
}

namespace {

constexpr double kPi = std::numbers::pi;

bool ValidId(const std::string& id);  // [a-z0-9_-]+

void ReadParameters(MapReader m, ExperimentSpec* s) {
  if (auto preset = m.TakeChoice("preset", {"paper"})) s->parameters = PaperParameters();
  const YAML::Node from = m.TakeNode("from_fit");
  if (from.IsDefined()) {
    std::vector<std::string> ids;
    if (from.IsScalar()) ids.push_back(from.Scalar());
    for (std::size_t k = 0; from.IsSequence() && k < from.size(); ++k)
      ids.push_back(from[k].IsScalar() ? from[k].Scalar() : "");
    if (ids.empty()) m.Error("from_fit", "expected a fit experiment's id or a list of them");
    for (const auto& id : ids)
      if (!ValidId(id)) m.Error("from_fit", "'" + id + "' is not an experiment id");
    s->parameters_from_fit = ids;
  }
  for (const ParameterField& f : ParameterFields()) {
    if (f.member == &PendulumParameters::sigma_nm_per_a) continue;
    if (auto v = m.TakeNumber(f.key, Range{f.min, f.max, f.min_exclusive})) {
      s->parameters.*(f.member) = *v;
      s->parameter_keys_set.emplace_back(f.key);
    }
  }
  // σ: a number, or "fit" (the default) to identify it from model 2 (NOTES §3.1).
  const YAML::Node sig = m.TakeNode("sigma_nm_per_a");
  if (sig.IsDefined()) {
    if (sig.IsScalar() && sig.Scalar() == "fit") {
      s->sigma_from_fit = true;
    } else if (auto v =
                   m.NumberFromNode(sig, m.path() + ".sigma_nm_per_a", Range{0, 1e300, true})) {
      s->parameters.sigma_nm_per_a = *v;
      s->sigma_from_fit = false;
      s->parameter_keys_set.emplace_back("sigma_nm_per_a");
    }
  }
  if (auto eps = m.TakeNumber("epsilon", Range{0, 1e300, true})) {
    s->parameters.epsilon_override = *eps;
    s->parameter_keys_set.emplace_back("epsilon");
  }
  if (auto r = m.TakeChoice("eta_reading", {"printed", "peak-matched"}))
    s->parameters.eta_reading = *r == "printed" ? EtaReading::kPrinted : EtaReading::kPeakMatched;
  m.Finish();
}

void ReadDrive(MapReader m, DriveSpec* d) {
  const auto kind = m.TakeChoice("kind", {"constant", "sine"});
  if (!m.Has("kind") && m.present())
    m.Error("kind", "required string is missing (constant or sine)");
  const Range current{-10.0, 10.0};
  if (kind && *kind == "sine") {
    d->kind = DriveSpec::Kind::kSine;
    d->amplitude_1_a = m.TakeNumber("amplitude_1_a", 0.0, current);
    d->amplitude_2_a = m.TakeNumber("amplitude_2_a", 0.0, current);
    d->frequency_hz = m.RequireNumber("frequency_hz", Range{0, 1e3, true}).value_or(1.0);
    d->phase_rad = m.TakeNumber("phase_rad", 0.0, Range{-2 * kPi, 2 * kPi});
  } else {
    d->kind = DriveSpec::Kind::kConstant;
    d->constant.i1_a = m.TakeNumber("current_1_a", 0.0, current);
    d->constant.i2_a = m.TakeNumber("current_2_a", 0.0, current);
  }
  m.Finish();
}

void ReadSolver(MapReader m, IntegratorOptions* o) {
  if (auto name = m.TakeChoice("method", {"cvode-adams", "cvode-bdf", "arkode-erk"}))
    ParseMethod(*name, &o->method);
  o->rtol = m.TakeNumber("rtol", o->rtol, Range{0, 1e-2, true});
  o->atol = m.TakeNumber("atol", o->atol, Range{0, 1, true});
  if (auto v = m.TakeInteger("max_steps", 1, 1000000000)) o->max_steps = *v;
  o->max_step = m.TakeNumber("max_step_s", o->max_step, Range{0, 1e6});
  if (auto v = m.TakeInteger("erk_order", 2, 8)) o->erk_order = static_cast<int>(*v);
  std::string why;
  if (!o->IsValid(&why)) m.Error("method", why);
  m.Finish();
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

PeriodMapAnalysis ReadPeriodMap(MapReader& m) {
  PeriodMapAnalysis a;
  PeriodMapOptions& o = a.options;
  ReadAxis(m.TakeMap("frequency_hz"), Range{0, 1e3, true}, 100000, &o.frequency_from_hz,
           &o.frequency_to_hz, &o.frequency_count);
  ReadAxis(m.TakeMap("amplitude_a"), Range{0, 10}, 100000, &o.amplitude_from_a, &o.amplitude_to_a,
           &o.amplitude_count);
  o.initial_state = ReadState(m, "initial_state", o.initial_state);
  o.shifted_initial_state = ReadState(m, "shifted_initial_state", o.shifted_initial_state);
  StrobeCellsOptions& e = o.engine;
  if (auto v = m.TakeInteger("transient_periods", 0, 10000000)) e.transient_periods = int(*v);
  if (auto v = m.TakeInteger("sample_periods", 2, 100000)) e.sample_periods = int(*v);
  if (auto v = m.TakeInteger("steps_per_period", 8, 1000000)) e.steps_per_period = int(*v);
  e.max_step_s = m.TakeNumber("max_step_s", e.max_step_s, Range{0, 1, true});
  if (auto v = m.TakeBool("early_exit")) e.early_exit = *v;
  e.exit_tolerance_rad =
      m.TakeNumber("exit_tolerance_rad", e.exit_tolerance_rad, Range{0, 1e-3, true});
  if (auto v = m.TakeInteger("exit_repeats", 2, 1000)) e.exit_repeats = int(*v);
  o.classify.tolerance_rad =
      m.TakeNumber("tolerance_rad", o.classify.tolerance_rad, Range{0, 1, true});
  o.classify.still_threshold_rad =
      m.TakeNumber("still_threshold_rad", o.classify.still_threshold_rad, Range{0, 1});
  o.classify.velocity_scale_s =
      m.TakeNumber("velocity_scale_s", o.classify.velocity_scale_s, Range{0, 10});
  e.velocity_scale_s = o.classify.velocity_scale_s;
  o.classify.transient_periods = e.transient_periods;
  o.classify.sample_periods = e.sample_periods;
  if (auto v = m.TakeInteger("sensitivity_sample", 0, 1000000)) o.sensitivity_sample = int(*v);
  if (auto v = m.TakeInteger("reference_sample", 0, 100000)) o.reference_sample = int(*v);
  if (auto v = m.TakeInteger("threads", 0, 1024)) o.threads = static_cast<int>(*v);
  if (auto v = m.TakeInteger("tile_cells", 1, 100000)) o.tile_cells = static_cast<int>(*v);
  MapReader cl = m.TakeMap("claims");
  a.small_amplitude_a = cl.TakeNumber("small_amplitude_a", a.small_amplitude_a, Range{0, 10, true});
  a.sensitive_above_hz =
      cl.TakeNumber("sensitive_above_hz", a.sensitive_above_hz, Range{0, 1e3, true});
  cl.Finish();
  std::string why;
  // Axis errors are reported by ReadAxis already.
  const bool axes =
      o.frequency_to_hz > o.frequency_from_hz && o.amplitude_to_a > o.amplitude_from_a;
  if (axes && !o.IsValid(&why)) m.Error("sample_periods", why);
  return a;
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
}

// `logs: [{experiment: id, runs: [...]} | {file: path, lvm: {...}}, ...]`.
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
    if (auto runs = l.TakeNumberList("runs", 0))
      for (double r : *runs) {
        if (r < 0 || r != std::floor(r)) l.Error("runs", "run numbers are whole numbers >= 0");
        src.runs.push_back(static_cast<int>(r));
      }
    if (auto f = l.TakeString("file")) {
      src.file = *f;
      if (src.file.is_relative()) src.file = s.source_file.parent_path() / src.file;
    }
    MapReader lvm = l.TakeMap("lvm");
    if (auto v = lvm.TakeString("time")) src.lvm.time = *v;
    if (auto v = lvm.TakeString("angle")) src.lvm.angle = *v;
    if (auto v = lvm.TakeChoice("angle_unit", {"counts", "deg", "rad"})) src.lvm.angle_unit = *v;
    if (auto v = lvm.TakeString("current_1")) src.lvm.current_1 = *v;
    if (auto v = lvm.TakeString("current_2")) src.lvm.current_2 = *v;
    src.lvm.counts_per_rev =
        lvm.TakeNumber("counts_per_rev", src.lvm.counts_per_rev, Range{0, 1e9, true});
    lvm.Finish();
    if (src.experiment.empty() == src.file.empty())
      l.Error("experiment", "give exactly one of experiment (a rig experiment's id) or file");
    if (!src.file.empty() && src.file.extension() == ".lvm" && src.lvm.angle.empty())
      l.Error("lvm", "an LVM log needs lvm.angle (the angle channel's name)");
    l.Finish();
    out.push_back(src);
  }
  return out;
}

LogsAnalysis ReadLogs(MapReader& m, const ExperimentSpec& s) {
  LogsAnalysis a;
  a.logs = ReadLogSources(m, s);
  ReadLogResponseOptions(m, &a.response);
  if (s.drive.kind == DriveSpec::Kind::kConstant &&
      (s.drive.constant.i1_a != 0 || s.drive.constant.i2_a != 0))
    m.Error("kind", "logs are analysed under a sine drive or none (zero constant drive)");
  return a;
}

RigAnalysis ReadRig(MapReader& m, const ExperimentSpec& s) {
  RigAnalysis a;
  if (s.model != ModelKind::kCharges)
    m.Error("kind", "the rig's magnet follows model 1's charge law: use model: 1");
  ReadInitialStates(m, &a.initial_states);
  a.duration_s = m.TakeNumber("duration_s", a.duration_s, Range{0, 3600, true});
  ReadLogResponseOptions(m, &a.response);
  if (!(a.response.transient_s < a.duration_s)) m.Error("transient_s", "must be below duration_s");
  MapReader ramp = m.TakeMap("ramp");
  if (ramp.present()) {
    a.ramp = true;
    if (auto v = ramp.TakeNumberList("from_a", 2)) a.ramp_from_a = {(*v)[0], (*v)[1]};
    if (auto v = ramp.TakeNumberList("to_a", 2)) a.ramp_to_a = {(*v)[0], (*v)[1]};
    if (s.drive.kind != DriveSpec::Kind::kConstant || s.drive.constant.i1_a != 0 ||
        s.drive.constant.i2_a != 0)
      ramp.Error("from_a", "a ramp replaces the drive: use drive: {kind: constant} (zero)");
  }
  ramp.Finish();
  if (!a.ramp && s.drive.kind == DriveSpec::Kind::kConstant &&
      (s.drive.constant.i1_a != 0 || s.drive.constant.i2_a != 0))
    m.Error("kind", "the rig runs free (zero constant drive), a ramp, or a sine drive");
  if (auto v = m.TakeInteger("seed", 0, 1L << 40)) a.seed = static_cast<std::uint64_t>(*v);
  if (auto v = m.TakeBool("write_lvm")) a.write_lvm = *v;
  a.bearing_friction_scale =
      m.TakeNumber("bearing_friction_scale", a.bearing_friction_scale, Range{0, 100});
  return a;
}

FitAnalysis ReadFit(MapReader& m, const ExperimentSpec& s) {
  FitAnalysis a;
  TrajectoryFitOptions& o = a.options;
  if (s.model == ModelKind::kApproximate) m.Error("kind", "only models 1 and 2 can be fitted");
  a.logs = ReadLogSources(m, s);
  if (auto f = m.TakeStringList("free")) o.free = *f;
  if (!m.Has("free") && o.free.empty()) m.Error("free", "required list of fitted parameters");
  o.segment_s = m.TakeNumber("segment_s", o.segment_s, Range{0, 100, true});
  if (auto v = m.TakeInteger("substeps", 1, 16)) o.substeps = static_cast<int>(*v);
  if (auto w = m.TakeNumberList("window_s", 2)) o.from_s = (*w)[0], o.to_s = (*w)[1];
  o.huber_scale = m.TakeNumber("huber_scale", o.huber_scale, Range{0, 1e3, true});
  if (auto v = m.TakeInteger("robust_rounds", 0, 10)) o.robust_rounds = static_cast<int>(*v);
  o.continuity_weight = m.TakeNumber("continuity_weight", o.continuity_weight, Range{0, 1e6, true});
  if (auto v = m.TakeInteger("current_harmonics", 1, 15)) o.current_harmonics = int(*v);
  if (auto v = m.TakeInteger("max_iterations", 1, 10000)) o.max_iterations = int(*v);
  std::string why;
  if (!o.free.empty() && !o.IsValid(&why)) m.Error("free", why);
  for (const auto& f : o.free) {
    const int k = FitParameterIndex(f);
    if (k >= 0 && (s.model == ModelKind::kCharges || s.model == ModelKind::kFitted) &&
        !FitParameterUsedBy(s.model, k))
      m.Error("free", "'" + f + "' is not a parameter of model " + ModelName(s.model));
  }
  return a;
}

BasinsAnalysis ReadBasins(MapReader& m) {
  BasinsAnalysis a;
  BasinOptions& o = a.options;
  ReadAxis(m.TakeMap("theta_rad"), Range{-10 * kPi, 10 * kPi}, 100000, &o.theta_min_rad,
           &o.theta_max_rad, &o.theta_count);
  ReadAxis(m.TakeMap("velocity_rad_per_s"), Range{-1000, 1000}, 100000, &o.velocity_min_rad_per_s,
           &o.velocity_max_rad_per_s, &o.velocity_count);
  o.step_s = m.TakeNumber("step_s", o.step_s, Range{0, 0.1, true});
  if (auto v = m.TakeInteger("check_steps", 1, 100000)) o.check_steps = static_cast<int>(*v);
  o.max_time_s = m.TakeNumber("max_time_s", o.max_time_s, Range{0, 1e5, true});
  if (auto v = m.TakeBool("energy_exit")) o.energy_exit = *v;
  if (auto v = m.TakeBool("use_symmetry")) o.use_symmetry = *v;
  if (auto v = m.TakeInteger("exit_check_sample", 0, 1000000)) o.exit_check_sample = int(*v);
  if (auto v = m.TakeInteger("reference_sample", 0, 100000)) o.reference_sample = int(*v);
  o.reference_time_s = m.TakeNumber("reference_time_s", o.reference_time_s, Range{0, 1e5, true});
  if (auto v = m.TakeInteger("threads", 0, 1024)) o.threads = static_cast<int>(*v);
  std::string why;
  const bool axes =
      o.theta_max_rad > o.theta_min_rad && o.velocity_max_rad_per_s > o.velocity_min_rad_per_s;
  if (axes && !o.IsValid(&why)) m.Error("step_s", why);
  return a;
}

AnalysisSpec ReadAnalysis(MapReader m, const ExperimentSpec& s) {
  const auto kind =
      m.TakeChoice("kind", {"equilibria", "equilibrium_sweep", "potential", "trajectory",
                            "forced_response", "bifurcation", "harmonic_balance", "period_map",
                            "basins", "rig", "fit", "logs", "rig_view"});
  if (!kind) {
    if (m.present() && !m.Has("kind")) m.Error("kind", "required analysis kind is missing");
    m.Finish();
    return EquilibriaAnalysis{};
  }
  AnalysisSpec out;
  const bool constant = s.drive.kind == DriveSpec::Kind::kConstant;
  if (*kind == "equilibria" || *kind == "equilibrium_sweep" || *kind == "potential" ||
      *kind == "basins" || *kind == "rig_view") {
    if (!constant) m.Error("kind", "'" + *kind + "' needs a constant drive (drive.kind: constant)");
  }
  if ((*kind == "forced_response" || *kind == "bifurcation" || *kind == "harmonic_balance" ||
       *kind == "period_map") &&
      constant)
    m.Error("kind", "'" + *kind + "' needs a sinusoidal drive (drive.kind: sine)");
  if (*kind == "equilibria") {
    EquilibriaAnalysis a;
    ReadEquilibriaOptions(m, &a.options);
    out = a;
  } else if (*kind == "equilibrium_sweep") {
    EquilibriumSweepAnalysis a;
    if (auto p = m.TakeChoice("parameter", {"current_1_a", "current_2_a"})) a.parameter = *p;
    a.from_a = m.RequireNumber("from_a", Range{-10, 10}).value_or(a.from_a);
    a.to_a = m.RequireNumber("to_a", Range{-10, 10}).value_or(a.to_a);
    if (auto c = m.TakeInteger("count", 2, 1000000)) a.count = static_cast<int>(*c);
    if (!(a.to_a > a.from_a)) m.Error("to_a", "to_a must exceed from_a");
    ReadEquilibriaOptions(m, &a.options);
    out = a;
  } else if (*kind == "potential") {
    PotentialAnalysis a;
    if (auto v = m.TakeInteger("points", 3, 10000000)) a.options.points = static_cast<int>(*v);
    a.options.theta_min_rad =
        m.TakeNumber("theta_min_rad", a.options.theta_min_rad, Range{-10 * kPi, 10 * kPi});
    a.options.theta_max_rad =
        m.TakeNumber("theta_max_rad", a.options.theta_max_rad, Range{-10 * kPi, 10 * kPi});
    if (auto v = m.TakeInteger("grid_points", 3, 100000000))
      a.options.equilibria.grid_points = static_cast<int>(*v);
    std::string why;
    if (!a.options.IsValid(&why)) m.Error("theta_max_rad", why);
    out = a;
  } else if (*kind == "forced_response") {
    ForcedResponseAnalysis a;
    a.strobe.samples_per_period =
        256;  // the passage past a coil lasts ~5 ms: 256 per period draws it smoothly
    ReadInitialStates(m, &a.initial_states);
    ReadStrobeOptions(m, &a.strobe);
    if (auto v = m.TakeInteger("samples_per_period", 16, 4096))
      a.strobe.samples_per_period = static_cast<int>(*v);
    if (auto v = m.TakeBool("lyapunov")) a.lyapunov = *v;
    if (auto v = m.TakeInteger("lyapunov_periods", 1, 1000000))
      a.lyapunov_periods = static_cast<int>(*v);
    ReadSpectrumOptions(m.TakeMap("spectrum"), &a.spectrum);
    MapReader cl = m.TakeMap("claims");
    if (auto e = cl.TakeStringList("spectral_peaks")) a.expected_peaks = *e;
    if (auto e = cl.TakeInteger("coexisting_chaotic_attractors", 1, 100))
      a.expected_chaotic_attractors = static_cast<int>(*e);
    cl.Finish();
    out = a;
  } else if (*kind == "bifurcation") {
    BifurcationAnalysis a;
    if (auto p = m.TakeChoice("parameter", {"frequency_hz", "amplitude_a"})) a.parameter = *p;
    BifurcationOptions& o = a.options;
    const Range r = a.parameter == "frequency_hz" ? Range{0, 1e3, true} : Range{0, 10};
    o.from = m.RequireNumber("from", r).value_or(o.from);
    o.to = m.RequireNumber("to", r).value_or(o.to);
    if (!(o.to > o.from)) m.Error("to", "to must exceed from");
    if (auto c = m.TakeInteger("count", 2, 1000000)) o.count = static_cast<int>(*c);
    if (auto ic = m.TakeNumberList("initial_state", 2)) o.initial_state = {(*ic)[0], (*ic)[1]};
    if (auto b = m.TakeStringList("branches")) {
      o.fixed = o.continued_up = o.continued_down = false;
      for (const auto& x : *b) {
        if (x == "fixed")
          o.fixed = true;
        else if (x == "up")
          o.continued_up = true;
        else if (x == "down")
          o.continued_down = true;
        else
          m.Error("branches", "'" + x + "' is not one of: fixed, up, down");
      }
      if (b->empty()) m.Error("branches", "at least one of fixed, up, down");
    }
    if (auto v = m.TakeBool("lyapunov")) o.lyapunov = *v;
    if (auto v = m.TakeInteger("lyapunov_periods", 1, 1000000))
      o.lyapunov_periods = static_cast<int>(*v);
    if (auto v = m.TakeInteger("threads", 0, 1024)) o.threads = static_cast<int>(*v);
    ReadStrobeOptions(m, &o.strobe);
    out = a;
  } else if (*kind == "period_map") {
    out = ReadPeriodMap(m);
  } else if (*kind == "basins") {
    out = ReadBasins(m);
  } else if (*kind == "rig") {
    out = ReadRig(m, s);
  } else if (*kind == "fit") {
    out = ReadFit(m, s);
  } else if (*kind == "logs") {
    out = ReadLogs(m, s);
  } else if (*kind == "harmonic_balance") {
    HarmonicBalanceAnalysis a;
    if (s.model != ModelKind::kApproximate)
      m.Error("kind", "harmonic_balance is the balance of the approximate model: use model: hb");
    a.from_a = m.TakeNumber("from_a", a.from_a, Range{0, 10});
    a.to_a = m.TakeNumber("to_a", a.to_a, Range{0, 10});
    if (!(a.to_a > a.from_a)) m.Error("to_a", "to_a must exceed from_a");
    if (auto c = m.TakeInteger("count", 2, 100000)) a.count = static_cast<int>(*c);
    if (auto ic = m.TakeNumberList("initial_state", 2)) a.sweep.initial_state = *ic;
    if (auto models = m.TakeStringList("simulate")) {
      a.sweep.simulated_models.clear();
      for (const auto& x : *models) {
        ModelKind k;
        if (ParseModel(x, &k))
          a.sweep.simulated_models.push_back(k);
        else
          m.Error("simulate", "'" + x + "' is not a model (1, 2, hb)");
      }
    }
    a.sweep.simulation.transient_drive_periods = m.TakeNumber(
        "transient_periods", a.sweep.simulation.transient_drive_periods, Range{0, 1e7});
    if (auto v = m.TakeInteger("sample_response_periods", 1, 100000))
      a.sweep.simulation.sample_response_periods = static_cast<int>(*v);
    if (auto v = m.TakeInteger("start_amplitudes", 1, 1000))
      a.sweep.balance.start_amplitudes = static_cast<int>(*v);
    if (auto v = m.TakeInteger("start_phases", 1, 1000))
      a.sweep.balance.start_phases = static_cast<int>(*v);
    MapReader cl = m.TakeMap("claims");
    a.claim_above_a = cl.TakeNumber("agrees_above_a", a.claim_above_a, Range{0, 10});
    a.claim_tolerance = cl.TakeNumber("tolerance", a.claim_tolerance, Range{0, 1, true});
    cl.Finish();
    out = a;
  } else if (*kind == "rig_view") {
    RigViewAnalysis a;
    a.theta_rad = m.TakeNumber("theta_rad", a.theta_rad, Range{-3.2, 3.2});
    out = a;
  } else {
    TrajectoryAnalysis a;
    if (auto ic = m.TakeNumberList("initial_state", 2))
      a.initial_state = {(*ic)[0], (*ic)[1]};
    else if (!m.Has("initial_state"))
      m.Error("initial_state", "required [theta_rad, velocity_rad_per_s] is missing");
    a.duration_s = m.TakeNumber("duration_s", a.duration_s, Range{0, 1e6, true});
    a.sample_rate_hz = m.TakeNumber("sample_rate_hz", a.sample_rate_hz, Range{0, 1e6, true});
    if (a.duration_s * a.sample_rate_hz > 5e7)
      m.Error("sample_rate_hz", "more than 5e7 samples requested");
    out = a;
  }
  m.Finish();
  return out;
}

void ReadRender(MapReader m, const std::string& analysis_kind, bool composite, RenderSpec* r) {
  if (auto e = m.TakeBool("enabled")) r->enabled = *e;
  if (!composite) {
    const std::vector<std::string> kinds = FigureKinds(analysis_kind);
    // `figure`: one kind, or a list of kinds drawn as panels of one figure.
    const YAML::Node node = m.TakeNode("figure");
    if (node.IsDefined() && kinds.empty()) {
      m.Error("figure", "analysis '" + analysis_kind + "' has no figure");
    } else if (node.IsDefined()) {
      std::vector<std::string> asked;
      if (node.IsSequence()) {
        for (const auto& x : node) asked.push_back(x.IsScalar() ? x.Scalar() : "?");
      } else if (node.IsScalar()) {
        asked.push_back(node.Scalar());
      }
      if (asked.empty()) m.Error("figure", "expected a figure kind or a list of them");
      for (const auto& f : asked) {
        if (std::find(kinds.begin(), kinds.end(), f) != kinds.end()) continue;
        std::string msg = "'" + f + "' is not a figure of analysis '" + analysis_kind + "'";
        const std::string hint = DidYouMean(f, kinds);
        if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
        m.Error("figure", msg);
      }
      r->figures = asked;
    } else if (!kinds.empty()) {
      r->figures = {kinds.front()};
    }
    if (kinds.empty()) r->enabled = false;
  }
  if (auto f = m.TakeStringList("formats")) {
    for (const auto& x : *f)
      if (x != "png" && x != "svg" && x != "pdf")
        m.Error("formats", "'" + x + "' is not one of: png, svg, pdf");
    r->formats = *f;
  }
  r->width_mm = m.TakeNumber("width_mm", r->width_mm, Range{20, 500});
  r->height_mm = m.TakeNumber("height_mm", r->height_mm, Range{20, 500});
  r->dpi = m.TakeNumber("dpi", r->dpi, Range{50, 1200});
  for (auto [key, field] :
       {std::pair{"x_min", &RenderSpec::x_min}, std::pair{"x_max", &RenderSpec::x_max},
        std::pair{"y_min", &RenderSpec::y_min}, std::pair{"y_max", &RenderSpec::y_max}})
    if (auto v = m.TakeNumber(key)) r->*field = *v;
  if (r->x_min >= r->x_max) m.Error("x_max", "x_max must exceed x_min");
  if (r->y_min >= r->y_max) m.Error("y_max", "y_max must exceed y_min");
  r->x_label = m.TakeString("x_label").value_or("");
  r->y_label = m.TakeString("y_label").value_or("");
  r->title = m.TakeString("title").value_or("");
  if (auto c = m.TakeStringList("colors")) {
    for (const auto& x : *c) {
      const bool hex =
          x.size() == 7 && x[0] == '#' && std::all_of(x.begin() + 1, x.end(), [](char ch) {
            return std::isxdigit(static_cast<unsigned char>(ch));
          });
      if (!hex) m.Error("colors", "'" + x + "' is not a colour of the form #rrggbb");
    }
    r->colors = *c;
  }
  MapReader sc = m.TakeMap("scene");
  SceneView& v = r->scene;
  if (auto x = sc.TakeNumber("azimuth_deg", Range{-360, 360})) v.azimuth_deg = *x;
  if (auto x = sc.TakeNumber("elevation_deg", Range{-85, 85})) v.elevation_deg = *x;
  v.fov_deg = sc.TakeNumber("fov_deg", v.fov_deg, Range{2, 110});
  v.zoom = sc.TakeNumber("zoom", v.zoom, Range{0.05, 50});
  if (auto f = sc.TakeChoice("focus", {"rig", "coils", "coil_1", "coil_2"})) v.focus = *f;
  if (auto t = sc.TakeNumberList("times_s", 0)) {
    for (double x : *t)
      if (!(x >= 0.0)) sc.Error("times_s", "times must be >= 0 s");
    if (t->size() > 24) sc.Error("times_s", "at most 24 snapshot times");
    v.times_s = *t;
  }
  if (auto x = sc.TakeInteger("frames", 1, 24)) v.frames = static_cast<int>(*x);
  if (auto x = sc.TakeInteger("exposures", 2, 64)) v.exposures = static_cast<int>(*x);
  if (auto x = sc.TakeInteger("response", 0, 1000)) v.response = static_cast<int>(*x);
  if (auto x = sc.TakeInteger("periods", 1, 2000)) v.periods = static_cast<int>(*x);
  if (auto x = sc.TakeInteger("supersample", 1, 4)) v.supersample = static_cast<int>(*x);
  if (auto b = sc.TakeBool("current_hints")) v.current_hints = *b;
  if (auto b = sc.TakeBool("animation")) v.animation = *b;
  if (v.animation && analysis_kind != "trajectory" && analysis_kind != "forced_response")
    sc.Error("animation", "an animation needs a trajectory or forced_response analysis");
  if (auto x = sc.TakeInteger("animation_frames", 4, 240))
    v.animation_frames = static_cast<int>(*x);
  sc.Finish();
  m.Finish();
}

bool ValidId(const std::string& id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) ||
           std::isdigit(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

}  // namespace

ExperimentSpec ParseSpec(const std::string& text, const std::string& file) {
  Diagnostics diag(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    diag.Add(e.mark, "", "YAML syntax error: " + e.msg);
    throw SpecError(diag.Take());
  }
  ExperimentSpec s;
  s.source_file = file;
  s.source_text = text;
  s.parameters = PaperParameters();
  if (!root.IsMap()) {
    diag.Add(root.Mark(), "", "a spec is a mapping with at least id, model, drive and analysis");
    throw SpecError(diag.Take());
  }
  MapReader top(root, "", &diag);
  if (auto id = top.RequireString("id")) {
    if (ValidId(*id))
      s.id = *id;
    else
      top.Error("id",
                "'" + *id + "' must be lowercase letters, digits, '_' or '-' (it names a folder)");
  }
  s.title = top.TakeString("title").value_or(s.id);
  s.paper_figure = top.TakeString("paper_figure").value_or("");
  s.caption = top.TakeString("caption").value_or("");
  s.note = top.TakeString("note").value_or("");
  if (top.Has("compose")) {
    // A composite figure: panels from other experiments, nothing of its own to compute.
    MapReader c = top.TakeMap("compose");
    CompositeSpec comp;
    if (auto panels = c.TakeStringList("panels")) {
      comp.panels = *panels;
      for (const auto& panel : comp.panels)
        if (!ValidId(panel.substr(0, panel.find(':'))))
          c.Error("panels",
                  "'" + panel + "' is not an experiment id (optionally followed by :figure)");
      if (comp.panels.empty()) c.Error("panels", "at least one panel is needed");
    } else if (!c.Has("panels")) {
      c.Error("panels", "required list of experiment ids is missing");
    }
    if (auto n = c.TakeInteger("columns", 1, 10)) comp.columns = static_cast<int>(*n);
    if (auto ids = c.TakeStringList("no_oscillation_grows_with_alpha")) {
      comp.no_oscillation_grows_with_alpha = *ids;
      if (ids->size() != 2 || !ValidId((*ids)[0]) || !ValidId((*ids)[1]))
        c.Error("no_oscillation_grows_with_alpha",
                "expected [id of the smaller-alpha in-phase map, id of the larger-alpha one]");
    }
    MapReader ag = c.TakeMap("experiment_agreement");
    if (ag.present()) {
      if (auto e = ag.RequireString("experiment")) comp.agreement_experiment = *e;
      if (auto m = ag.TakeStringList("models")) comp.agreement_models = *m;
      if (comp.agreement_models.empty())
        ag.Error("models", "required list of model experiments to compare is missing");
      for (const auto& id : comp.agreement_models)
        if (!ValidId(id)) ag.Error("models", "'" + id + "' is not an experiment id");
      if (!comp.agreement_experiment.empty() && !ValidId(comp.agreement_experiment))
        ag.Error("experiment", "'" + comp.agreement_experiment + "' is not an experiment id");
    }
    ag.Finish();
    c.Finish();
    for (const char* k : {"model", "parameters", "drive", "solver", "analysis", "outputs"})
      if (top.Has(k)) {
        top.TakeNode(k);
        top.Error(k, "a composite figure (compose) has no '" + std::string(k) + "' section");
      }
    s.composite = comp;
    s.render.width_mm = 160;
    s.render.height_mm = 55.0 * ((comp.panels.size() + comp.columns - 1) / comp.columns) + 5;
    ReadRender(top.TakeMap("render"), "", true, &s.render);
    top.Finish();
    if (!diag.empty()) throw SpecError(diag.Take());
    return s;
  }
  if (auto m = top.TakeChoice("model", {"1", "2", "hb"}))
    ParseModel(*m, &s.model);
  else if (!top.Has("model"))
    top.Error("model", "required model is missing (1, 2 or hb)");
  if (s.model == ModelKind::kFitted) s.sigma_from_fit = false;
  ReadParameters(top.TakeMap("parameters"), &s);
  if (s.model == ModelKind::kFitted) s.sigma_from_fit = false;
  // A fit's drive is in its logs.
  const bool is_fit = root["analysis"].IsMap() && root["analysis"]["kind"].IsScalar() &&
                      root["analysis"]["kind"].Scalar() == "fit";
  if (!top.Has("drive") && !is_fit) top.Error("drive", "required drive section is missing");
  ReadDrive(top.TakeMap("drive"), &s.drive);
  ReadSolver(top.TakeMap("solver"), &s.solver);
  if (!top.Has("analysis")) top.Error("analysis", "required analysis section is missing");
  s.analysis = ReadAnalysis(top.TakeMap("analysis"), s);
  const std::vector<std::string> available = AnalysisTables(s.analysis);
  MapReader out = top.TakeMap("outputs");
  if (auto tables = out.TakeStringList("tables")) {
    for (const auto& t : *tables) {
      if (std::find(available.begin(), available.end(), t) == available.end()) {
        std::string msg =
            "table '" + t + "' is not written by analysis '" + AnalysisKindName(s.analysis) + "'";
        const std::string hint = DidYouMean(t, available);
        if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
        out.Error("tables", msg);
      }
    }
    s.tables = *tables;
  } else {
    s.tables = available;
    // Capture times of a basin map are a million numbers nobody asked for: only on request.
    std::erase(s.tables, std::string("capture_times"));
  }
  ReadRender(top.TakeMap("render"), AnalysisKindName(s.analysis), false, &s.render);
  out.Finish();
  top.Finish();
  if (!diag.empty()) throw SpecError(diag.Take());
  return s;
}

std::vector<std::string> SpecDependencies(const ExperimentSpec& spec) {
  std::vector<std::string> out;
  auto add = [&](const std::string& id) {
    if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  };
  if (spec.composite) {
    for (const auto& p : spec.composite->panels) add(p.substr(0, p.find(':')));
    for (const auto& p : spec.composite->no_oscillation_grows_with_alpha) add(p);
    if (!spec.composite->agreement_experiment.empty()) add(spec.composite->agreement_experiment);
    for (const auto& p : spec.composite->agreement_models) add(p);
  }
  for (const auto& id : spec.parameters_from_fit) add(id);
  const std::vector<LogSource>* sources = nullptr;
  if (const auto* fit = std::get_if<FitAnalysis>(&spec.analysis)) sources = &fit->logs;
  if (const auto* logs = std::get_if<LogsAnalysis>(&spec.analysis)) sources = &logs->logs;
  for (std::size_t k = 0; sources && k < sources->size(); ++k)
    if (!(*sources)[k].experiment.empty()) add((*sources)[k].experiment);
  return out;
}

std::vector<std::filesystem::path> SpecInputFiles(const ExperimentSpec& spec) {
  std::vector<std::filesystem::path> out;
  const std::vector<LogSource>* sources = nullptr;
  if (const auto* fit = std::get_if<FitAnalysis>(&spec.analysis)) sources = &fit->logs;
  if (const auto* logs = std::get_if<LogsAnalysis>(&spec.analysis)) sources = &logs->logs;
  for (std::size_t k = 0; sources && k < sources->size(); ++k)
    if (!(*sources)[k].file.empty()) out.push_back((*sources)[k].file);
  return out;
}

std::vector<ExperimentSpec> OrderByDependencies(std::vector<ExperimentSpec> specs,
                                                std::string* cycle) {
  const std::size_t n = specs.size();
  std::vector<std::vector<std::size_t>> deps(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& id : SpecDependencies(specs[i]))
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && specs[j].id == id) deps[i].push_back(j);
  // Repeatedly take the first spec (in the given order) whose dependencies are all placed.
  std::vector<bool> placed(n, false);
  std::vector<std::size_t> order;
  while (order.size() < n) {
    bool progress = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (placed[i]) continue;
      if (std::all_of(deps[i].begin(), deps[i].end(), [&](std::size_t j) { return placed[j]; })) {
        placed[i] = true;
        order.push_back(i);
        progress = true;
        break;
      }
    }
    if (!progress) {
      cycle->clear();
      for (std::size_t i = 0; i < n; ++i)
        if (!placed[i]) *cycle += (cycle->empty() ? "" : ", ") + specs[i].id;
      return specs;
    }
  }
  std::vector<ExperimentSpec> out;
  out.reserve(n);
  for (std::size_t i : order) out.push_back(std::move(specs[i]));
  return out;
}

ExperimentSpec LoadSpec(const std::filesystem::path& file) {
  return ParseSpec(ReadFile(file), file.string());
}

}  // namespace magpend
