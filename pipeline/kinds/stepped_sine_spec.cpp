// stepped_sine_spec.cpp: the spec side of the stepped sines and their maps kinds: how each reads
// its keys, cuts the quick profile, names its tables and estimates its cost. It needs no solver:
// the spec fuzzer links it alone.
#include "pipeline/kinds/stepped_sine.hpp"

#include <algorithm>
#include <cmath>

#include "core/analysis/tables.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {

// The keys a stepped-sine run and a stepped-sine map share: the visits and their reading.
void ReadVisits(MapReader& m, SteppedSineSetup* setup, SineReadOptions* reading,
                std::vector<double>* initial_state) {
  SteppedSineSetup& st = *setup;
  SineReadOptions& r = *reading;
  if (auto v = m.TakeBool("down")) st.down = *v;
  st.settle_s = m.TakeNumber("settle_s", st.settle_s, Range{0, 3600});
  if (auto v = m.TakeInteger("sample_periods", 4, 100000)) {
    st.sample_periods = static_cast<int>(*v);
    if (st.sample_periods % 2 != 0)
      m.Error("sample_periods", "must be even (the f/2 amplitude needs whole response periods)");
  }
  if (auto v = m.TakeNumberList("initial_state", 2)) *initial_state = *v;
  r.tolerance_rad = m.TakeNumber("tolerance_rad", r.tolerance_rad, Range{0, 1, true});
  r.prominence_rad = m.TakeNumber("prominence_rad", r.prominence_rad, Range{0, 1, true});
  r.still_threshold_rad = m.TakeNumber("still_threshold_rad", r.still_threshold_rad, Range{0, 1});
  if (auto v = m.TakeInteger("max_period", 1, 10)) r.max_period = static_cast<int>(*v);
  if (auto v = m.TakeInteger("smoothing_half_window", 2, 500)) r.half_window = static_cast<int>(*v);
  if (st.sample_periods < 2 * r.max_period)
    m.Error("max_period", "sample_periods must be at least 2 max_period (" +
                              std::to_string(st.sample_periods) + " < 2 × " +
                              std::to_string(r.max_period) + ")");
}

// Which way the ladder steps, in words ("from 0.5 up to 7 Hz and back"): `from` above `to`
// steps down first, which the visits' "up" and "down" would hide.
std::string LadderWords(const SteppedSineSetup& st) {
  const std::string unit = st.sweep_frequency ? " Hz" : " A";
  return "from " + Cost::Num(st.from) + (st.from < st.to ? " up" : " down") + " to " +
         Cost::Num(st.to) + unit + (st.down ? " and back" : "");
}

}  // namespace

SteppedSineAnalysis SteppedSineAnalysis::Read(MapReader& m, const ExperimentSpec& s) {
  SteppedSineAnalysis a;
  if (auto p = m.TakeChoice("parameter", {"frequency_hz", "amplitude_a"})) a.parameter = *p;
  SteppedSineSetup& st = a.setup;
  st.sweep_frequency = a.parameter == "frequency_hz";
  const Range values = st.sweep_frequency ? Range{0, 50, true} : Range{0, 2.8};
  st.from = m.RequireNumber("from", values).value_or(st.from);
  st.to = m.RequireNumber("to", values).value_or(st.to);
  if (st.from == st.to) m.Error("to", "the ladder's ends must differ");
  if (auto v = m.TakeInteger("count", 2, 10000)) st.count = static_cast<int>(*v);
  ReadVisits(m, &st, &a.reading, &a.initial_state);
  if (auto models = m.TakeStringList("simulate")) {
    a.simulated.clear();
    for (const auto& x : *models) {
      ModelKind k;
      if (ParseModel(x, &k) && k != ModelKind::kApproximate)
        a.simulated.push_back(k);
      else
        m.Error("simulate", "'" + x + "' is not a model simulated through a protocol (1, 2)");
    }
  }
  ReadProtocolSource(m, s, &a.source);
  st.frequency_hz = s.drive.frequency_hz;
  st.amplitude_1_a = s.drive.amplitude_1_a;
  st.amplitude_2_a = s.drive.amplitude_2_a;
  st.phase_rad = s.drive.phase_rad;
  if (!st.sweep_frequency && !a.source.models.empty() && st.frequency_hz <= 0)
    m.Error("models", "the balance curves need the drive's frequency");
  if (st.sweep_frequency && !a.source.models.empty())
    m.Error("models", "balance curves are drawn behind amplitude sweeps only");
  return a;
}

void SteppedSineAnalysis::Quick() {
  setup.count = std::min(setup.count, 8);
  setup.settle_s = std::min(setup.settle_s, 12.0);
  setup.sample_periods = std::min(setup.sample_periods, std::max(12, 2 * reading.max_period));
  setup.sample_periods += setup.sample_periods % 2;
}

std::vector<TableSchema> SteppedSineAnalysis::Tables(const SteppedSineAnalysis&) {
  return {tables::kSineSteps, tables::kSineMaxima, tables::kSineBalance};
}

Cost SteppedSineAnalysis::Estimate(const ExperimentSpec&) const {
  std::string why;
  if (!setup.IsValid(&why)) return {.what = why};
  const double seconds = MakeSteppedSineProtocol(setup).Duration();
  const double samples = seconds * RigBuild{}.sample_rate_hz;
  const double sims = static_cast<double>(simulated.size());
  return {
      .steps = (source.rig ? 4.0 * samples : 0.0) + sims * Cost::AdaptiveSteps(seconds, samples),
      .bytes = (1.0 + sims) * samples * (32.0 + 80.0),
      .what = Cost::Num(seconds) + " s of stepped sine (" + Cost::Num(samples) + " samples; " +
              LadderWords(setup) + "), read and simulated for " + Cost::Num(sims) + " model(s)"};
}

// --- stepped-sine map (Figs 6–7) -----------------------------------------------------------

SteppedSineMapAnalysis SteppedSineMapAnalysis::Read(MapReader& m, const ExperimentSpec& s) {
  using namespace spec_detail;
  SteppedSineMapAnalysis a;
  SteppedSineSetup& st = a.setup;
  st.sweep_frequency = true;
  double a0 = 0.0, a1 = 0.0;
  int rows = 0;
  ReadAxis(m.TakeMap("frequency_hz"), Range{0, 50, true}, 1000, &st.from, &st.to, &st.count);
  ReadAxis(m.TakeMap("amplitude_a"), Range{0, 2.8}, 1000, &a0, &a1, &rows);
  for (int k = 0; k < rows; ++k)
    st.rows_a.push_back(rows > 1 ? a0 + (a1 - a0) * k / (rows - 1) : a0);
  ReadVisits(m, &st, &a.reading, &a.initial_state);
  ReadProtocolSource(m, s, &a.source);
  ReadMapClaims(m, &a.small_amplitude_a, &a.sensitive_above_hz);
  st.phase_rad = s.drive.phase_rad;
  return a;
}

void SteppedSineMapAnalysis::Quick() {
  setup.count = std::min(setup.count, 8);
  if (setup.rows_a.size() > 4) {  // four rows spanning the same amplitudes
    const double lo = setup.rows_a.front(), hi = setup.rows_a.back();
    setup.rows_a = {lo, lo + (hi - lo) / 3, lo + 2 * (hi - lo) / 3, hi};
  }
  setup.settle_s = std::min(setup.settle_s, 8.0);
  setup.sample_periods = std::min(setup.sample_periods, std::max(12, 2 * reading.max_period));
  setup.sample_periods += setup.sample_periods % 2;
}

std::vector<TableSchema> SteppedSineMapAnalysis::Tables(const SteppedSineMapAnalysis&) {
  return {tables::kSineMap, tables::kSineSteps};
}

Cost SteppedSineMapAnalysis::Estimate(const ExperimentSpec&) const {
  std::string why;
  if (!setup.IsValid(&why)) return {.what = why};
  const double seconds = MakeSteppedSineProtocol(setup).Duration();
  const double samples = seconds * RigBuild{}.sample_rate_hz;
  return {.steps = source.rig ? 4.0 * samples : 0.0,
          .bytes = samples * (32.0 + 80.0),
          .what = Cost::Num(static_cast<double>(setup.rows_a.size())) + " rows, " +
                  Cost::Num(seconds) + " s of stepped sine (" + Cost::Num(samples) + " samples)"};
}

}  // namespace magpend
