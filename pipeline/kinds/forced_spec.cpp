// forced_spec.cpp: the spec side of the forced responses, bifurcation diagrams and harmonic balance
// kinds: how each reads its keys, cuts the quick profile, names its tables and estimates its cost.
// It needs no solver: the spec fuzzer links it alone.
#include "pipeline/kinds/forced.hpp"

#include <algorithm>
#include <cmath>

#include "core/analysis/tables.hpp"
#include "pipeline/kinds/orbits.hpp"
#include "pipeline/spec/profile.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

// --- forced response ---------------------------------------------------------------------------

ForcedResponseAnalysis ForcedResponseAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  using namespace spec_detail;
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
  ReadResponseClaims(m, &a.claims);
  return a;
}

namespace {

// The drive period of a sine spec, s (1 s when the drive is not a sine: that is an error of its
// own).
double DrivePeriod(const ExperimentSpec& s) {
  return s.drive.kind == DriveSpec::Kind::kSine && s.drive.frequency_hz > 0
             ? 1.0 / s.drive.frequency_hz
             : 1.0;
}

}  // namespace

Cost ForcedResponseAnalysis::Estimate(const ExperimentSpec& s) const {
  const double T = DrivePeriod(s), n = static_cast<double>(initial_states.size());
  // The Lyapunov run integrates the variational equations too: about three times the work.
  const double periods =
      strobe.transient_periods + strobe.sample_periods + (lyapunov ? 3.0 * lyapunov_periods : 0);
  const double samples = static_cast<double>(strobe.sample_periods) * strobe.samples_per_period;
  return {.steps = n * Cost::AdaptiveSteps(periods * T, samples),
          .bytes = n * (Cost::TableBytes(samples, 4) + 56.0 * samples),
          .what = Cost::Num(n) + " initial states × " + Cost::Num(periods) + " periods of " +
                  Cost::Num(T) + " s, " + Cost::Num(samples) + " samples each"};
}

void ForcedResponseAnalysis::Quick() {
  QuickStrobe(&strobe);
  lyapunov_periods = std::min(lyapunov_periods, 32);
}

std::vector<TableSchema> ForcedResponseAnalysis::Tables(const ForcedResponseAnalysis&) {
  return {tables::kPortrait, tables::kStrobe, tables::kSpectrum, tables::kPeaks,
          tables::kResponses};
}

// --- bifurcation -------------------------------------------------------------------------------

BifurcationAnalysis BifurcationAnalysis::Read(MapReader& m, const ExperimentSpec&) {
  using namespace spec_detail;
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
  if (auto e = m.TakeChoice("engine", {"ensemble", "sundials"})) a.engine = *e;
  StrobeCellsOptions& e = o.engine;
  ReadStrobeCellsStepping(m, &e);
  if (auto v = m.TakeInteger("reference_sample", 0, 100000)) o.reference_sample = int(*v);
  o.lyapunov_tolerance_per_s =
      m.TakeNumber("lyapunov_tolerance_per_s", o.lyapunov_tolerance_per_s, Range{0, 100});
  if (auto v = m.TakeInteger("lyapunov_max_periods", 1, 10000000))
    o.lyapunov_max_periods = static_cast<int>(*v);
  if (auto v = m.TakeChoice("lyapunov_engine", {"kernel", "sundials"}))
    o.lyapunov_on_kernel = *v == "kernel";
  o.maxima_tolerance_rad =
      m.TakeNumber("maxima_tolerance_rad", o.maxima_tolerance_rad, Range{0, 1, true});
  o.rest_kick_rad = m.TakeNumber("rest_kick_rad", o.rest_kick_rad, Range{0, 0.1});
  ReadStrobeOptions(m, &o.strobe);
  e.velocity_scale_s = o.strobe.velocity_scale_s;
  e.max_period = o.strobe.max_period;
  if (auto v = m.TakeBool("check_by_shooting")) a.check_by_shooting = *v;
  if (auto v = m.TakeInteger("max_checks", 1, 100000)) {
    a.max_checks = static_cast<int>(*v);
    if (!a.check_by_shooting)
      m.Error("max_checks",
              "max_checks bounds the checks by shooting, which are off: set "
              "check_by_shooting: true or drop max_checks");
  }
  if (a.check_by_shooting && !o.lyapunov)
    m.Error("check_by_shooting", "the check compares classes with λ1: it needs lyapunov: true");
  return a;
}

Cost BifurcationAnalysis::Estimate(const ExperimentSpec& s) const {
  const BifurcationOptions& o = options;
  const double branches = double(o.fixed) + double(o.continued_up) + double(o.continued_down);
  const double periods = o.strobe.transient_periods + o.strobe.sample_periods +
                         (o.lyapunov ? 3.0 * o.lyapunov_periods : 0);
  // Simulated time summed over the values: the period changes along a frequency sweep.
  double seconds = 0.0;
  for (int k = 0; k < o.count; ++k) {
    const double v = o.from + (o.to - o.from) * k / std::max(1, o.count - 1);
    seconds += periods * (parameter == "frequency_hz" && v > 0 ? 1.0 / v : DrivePeriod(s));
  }
  if (engine == "ensemble") {
    // RK4 steps of the sweep (at most: no early exit) plus λ and the reference sample on SUNDIALS.
    double rk4 = 0.0, lyapunov_s = 0.0;
    const double window = o.strobe.transient_periods + o.strobe.sample_periods;
    for (int k = 0; k < o.count; ++k) {
      const double v = o.from + (o.to - o.from) * k / std::max(1, o.count - 1);
      const double f = parameter == "frequency_hz" && v > 0 ? v : 1.0 / DrivePeriod(s);
      rk4 += window * EstimatedStepsPerPeriod(f, o.engine);
      lyapunov_s += (o.lyapunov ? o.lyapunov_periods : 0) / f;
    }
    const double reference = 3.0 * o.reference_sample * Cost::AdaptiveSteps(seconds / o.count, 0);
    return {.steps = branches * (rk4 + Cost::AdaptiveSteps(2.0 * lyapunov_s, 0)) + reference,
            .bytes = branches * o.count * Cost::TableBytes(o.strobe.sample_periods + 1.0, 6),
            .what = Cost::Num(branches) + " branches × " + Cost::Num(o.count) + " values × " +
                    Cost::Num(window) + " periods of " +
                    (o.engine.method == StepMethod::kDopri5 ? "dopri5" : "RK4") +
                    " lanes (ensemble)"};
  }
  return {.steps = branches * Cost::AdaptiveSteps(seconds, 0),
          .bytes = branches * o.count * Cost::TableBytes(o.strobe.sample_periods + 1.0, 6),
          .what = Cost::Num(branches) + " branches × " + Cost::Num(o.count) + " values × " +
                  Cost::Num(periods) + " periods (" + Cost::Num(branches * seconds) +
                  " s of simulated time)"};
}

void BifurcationAnalysis::Quick() {
  options.count = std::min(options.count, 48);
  options.reference_sample = std::min(options.reference_sample, 4);
  options.lyapunov_periods = std::min(options.lyapunov_periods, 16);
  QuickStrobe(&options.strobe);
  max_checks = std::min(max_checks, 24);
}

std::vector<TableSchema> BifurcationAnalysis::Tables(const BifurcationAnalysis& a) {
  if (a.check_by_shooting)
    return {tables::BifurcationMaxima(a.parameter), tables::BifurcationPoints(a.parameter),
            tables::BifurcationClassChecks(a.parameter)};
  return {tables::BifurcationMaxima(a.parameter), tables::BifurcationPoints(a.parameter)};
}

// --- harmonic balance --------------------------------------------------------------------------

HarmonicBalanceAnalysis HarmonicBalanceAnalysis::Read(MapReader& m, const ExperimentSpec& s) {
  using namespace spec_detail;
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
  a.sweep.simulation.transient_drive_periods =
      m.TakeNumber("transient_periods", a.sweep.simulation.transient_drive_periods, Range{0, 1e7});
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
  return a;
}

Cost HarmonicBalanceAnalysis::Estimate(const ExperimentSpec& s) const {
  const HarmonicBalanceOptions& b = sweep.balance;
  const double T = DrivePeriod(s);
  const double newton =
      double(b.start_amplitudes) * b.start_phases * b.max_iterations * b.quadrature_points +
      b.floquet_steps;
  // The response period is two drive periods (f/2).
  const double simulated =
      static_cast<double>(sweep.simulated_models.size()) *
      (sweep.simulation.transient_drive_periods + 2.0 * sweep.simulation.sample_response_periods) *
      T;
  return {.steps = count * (newton + Cost::AdaptiveSteps(simulated, 0)),
          .bytes = Cost::TableBytes(count * 16.0, 4),
          .what = Cost::Num(count) + " amplitudes × (" + Cost::Num(newton) +
                  " balance evaluations + " + Cost::Num(simulated) + " s simulated)"};
}

void HarmonicBalanceAnalysis::Quick() {
  count = std::min(count, 10);
  sweep.simulation.transient_drive_periods =
      std::min(sweep.simulation.transient_drive_periods, 80.0);
  sweep.simulation.sample_response_periods = std::min(sweep.simulation.sample_response_periods, 8);
}

std::vector<TableSchema> HarmonicBalanceAnalysis::Tables(const HarmonicBalanceAnalysis&) {
  return {tables::kBalance, tables::kSimulated};
}

}  // namespace magpend
