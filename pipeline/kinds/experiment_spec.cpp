// experiment_spec.cpp: the spec side of the rig experiments, logs and fits kinds: how each reads
// its keys, cuts the quick profile, names its tables and estimates its cost. It needs no solver:
// the spec fuzzer links it alone.
#include "pipeline/kinds/experiment.hpp"

#include <algorithm>
#include <cmath>

#include "core/analysis/tables.hpp"
#include "core/model/fit_parameters.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {

std::vector<TableSchema> ResponseSchemas() {
  return {tables::kPortrait, tables::kStrobe, tables::kSpectrum, tables::kPeaks,
          tables::kResponses};
}

}  // namespace

// --- rig
// -------------------------------------------------------------------------------------------

RigAnalysis RigAnalysis::Read(MapReader& m, const ExperimentSpec& s) {
  using namespace spec_detail;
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
  if (auto v = m.TakeBool("as_model")) a.as_model = *v;
  if (a.as_model && m.Has("bearing_friction_scale"))
    m.Error("bearing_friction_scale", "the rig as model 1 has the table's bearing (scale 1)");
  if (a.as_model) a.bearing_friction_scale = 1.0;
  ReadResponseClaims(m, &a.claims);
  if (!a.claims.expected_peaks.empty() && s.drive.kind != DriveSpec::Kind::kSine)
    m.Error("claims", "spectral peaks are asked of a sine drive's responses");
  return a;
}

std::vector<TableSchema> RigAnalysis::Tables(const RigAnalysis&) { return ResponseSchemas(); }

Cost RigAnalysis::Estimate(const ExperimentSpec&) const {
  const double runs = static_cast<double>(initial_states.size());
  const double samples = duration_s * RigBuild{}.sample_rate_hz;
  // CVODE takes a few steps per encoder sample; each sample is kept as numbers, as CSV and LVM
  // text, and in the portrait table.
  return {.steps = runs * 3.0 * samples,
          .bytes = runs * samples * (32.0 + 80.0 + Cost::TableBytes(1, 4)),
          .what = Cost::Num(runs) + " runs × " + Cost::Num(samples) + " encoder samples"};
}

// --- logs
// ------------------------------------------------------------------------------------------

LogsAnalysis LogsAnalysis::Read(MapReader& m, const ExperimentSpec& s) {
  using namespace spec_detail;
  LogsAnalysis a;
  a.logs = ReadLogSources(m, s);
  ReadLogResponseOptions(m, &a.response);
  if (s.drive.kind == DriveSpec::Kind::kConstant &&
      (s.drive.constant.i1_a != 0 || s.drive.constant.i2_a != 0))
    m.Error("kind", "logs are analysed under a sine drive or none (zero constant drive)");
  ReadResponseClaims(m, &a.claims);
  if (!a.claims.expected_peaks.empty() && s.drive.kind != DriveSpec::Kind::kSine)
    m.Error("claims", "spectral peaks are asked of a sine drive's responses");
  return a;
}

std::vector<TableSchema> LogsAnalysis::Tables(const LogsAnalysis&) { return ResponseSchemas(); }

namespace {

// The bytes of the log files named (rig experiments' logs are not written yet: 0).
double LogFileBytes(const std::vector<LogSource>& logs) {
  double bytes = 0.0;
  for (const LogSource& l : logs) {
    std::error_code ec;
    if (l.file.empty() || !std::filesystem::is_regular_file(l.file, ec)) continue;
    const auto n = std::filesystem::file_size(l.file, ec);
    if (!ec) bytes += static_cast<double>(n);
  }
  return bytes;
}

}  // namespace

Cost LogsAnalysis::Estimate(const ExperimentSpec&) const {
  // A CSV row of about 30 bytes becomes four numbers, a portrait row and derivatives.
  const double bytes = LogFileBytes(logs);
  return {.bytes = 12.0 * bytes, .what = Cost::Num(bytes) + " bytes of log files"};
}

// --- fit
// -------------------------------------------------------------------------------------------

FitAnalysis FitAnalysis::Read(MapReader& m, const ExperimentSpec& s) {
  using namespace spec_detail;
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
  if (auto v = m.TakeChoice("intervals", {"profile", "linearised"})) o.intervals = *v;
  std::string why;
  if (!o.free.empty() && !o.IsValid(&why)) m.Error("free", why);
  for (const auto& f : o.free) {
    if (IsTiedAlpha(f)) continue;
    const int k = FitParameterIndex(f);
    if (k >= 0 && (s.model == ModelKind::kCharges || s.model == ModelKind::kFitted) &&
        !FitParameterUsedBy(s.model, k))
      m.Error("free", "'" + f + "' is not a parameter of model " + ModelName(s.model));
  }
  return a;
}

void FitAnalysis::Quick() {
  options.max_iterations = std::min(options.max_iterations, 30);
  options.robust_rounds = std::min(options.robust_rounds, 1);
  options.to_s = std::min(options.to_s, options.from_s + 8.0);  // the first 8 s of every log
  // Profile-likelihood intervals re-optimise every parameter at many points and are most of a
  // fit's time (fit_ac_m1: 157 s of the quick profile with them); the quick profile reports the
  // linearised intervals, the full profile both.
  options.intervals = "linearised";
}

Cost FitAnalysis::Estimate(const ExperimentSpec&) const {
  // Per sample of the logs: the data, the model's jets over the substeps, the Jacobian's rows.
  const double bytes = LogFileBytes(logs);
  const double samples = bytes / 30.0;
  const double solves = (1.0 + options.robust_rounds) * options.max_iterations;
  return {.steps = samples * options.substeps * solves,
          .bytes = 40.0 * bytes,
          .what = Cost::Num(samples) + " samples × " + Cost::Num(options.substeps) +
                  " RK4 substeps × at most " + Cost::Num(solves) + " iterations"};
}

std::vector<TableSchema> FitAnalysis::Tables(const FitAnalysis&) {
  return {tables::kFitTrace, tables::kEstimates};
}

}  // namespace magpend
