#include "pipeline/kinds/stepped_sine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "core/analysis/claims.hpp"
#include "core/analysis/period_map.hpp"
#include "core/analysis/strobe.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/atomic_file.hpp"
#include "core/model/pendulum.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One read source: the experiment (index 0) or a model simulated through the protocol.
struct Source {
  std::string label;
  std::vector<SineReading> readings;
  DirectionComparison directions;
};

// A compared harmonic-balance experiment's curves (amplitude sweeps).
std::string LoadBalances(const RunContext& ctx, const std::vector<std::string>& ids, Table* out,
                         std::vector<std::string>* labels) {
  for (std::size_t m = 0; m < ids.size(); ++m) {
    nlohmann::json r;
    if (std::string why = LoadCompared(ctx, ids[m], "harmonic_balance", &r); !why.empty())
      return why;
    if (std::abs(r["drive"].value("frequency_hz", kNaN) - ctx.spec.drive.frequency_hz) > 1e-9)
      return "model experiment '" + ids[m] + "' is at another drive frequency";
    Table t;
    if (std::string why = ReadComparedTable(ctx, ids[m], r, tables::kBalance.name, &t);
        !why.empty())
      return why;
    const auto a = Column(t, "amplitude_a"), k = Column(t, "kind"), th = Column(t, "theta_m_rad"),
               st = Column(t, "stable");
    for (std::size_t n = 0; n < a.size(); ++n)
      out->AddRow({static_cast<double>(m), a[n], k[n], th[n], st[n]});
    labels->push_back(ids[m]);
  }
  return "";
}

// The curve of balance `model` (its index among the compared balances) of the sine_balance table.
BalanceCurve BalanceOf(const Table& balance, double model) {
  const auto m = Column(balance, "model"), a = Column(balance, "amplitude_a"),
             k = Column(balance, "kind"), th = Column(balance, "theta_m_rad"),
             st = Column(balance, "stable");
  BalanceCurve c;
  for (std::size_t n = 0; n < a.size(); ++n) {
    if (m[n] != model) continue;
    c.amplitude_a.push_back(a[n]);
    c.kind.push_back(k[n]);
    c.theta_m_rad.push_back(th[n]);
    c.stable.push_back(st[n]);
  }
  return c;
}

nlohmann::json RangesJson(const DirectionComparison& d, const std::vector<double>& ladder) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : ValueRanges(d.differ, ladder)) out.push_back({r[0], r[1]});
  return out;
}

// Visit v of source src (0: the experiment) as a row of the sine_steps table.
void AddStepRow(std::size_t src, std::size_t v, const SineReading& r, Table* steps) {
  steps->AddRow({static_cast<double>(src), static_cast<double>(v),
                 static_cast<double>(r.visit.level), static_cast<double>(r.visit.direction),
                 r.visit.value, static_cast<double>(r.period_code), r.closure_rad, r.half_range_rad,
                 r.theta_m_rad, r.mean_rad, r.lag_rad, r.ok ? 1.0 : 0.0});
}

// The protocol's log: run by the rig from initial_state, or read; checked to cover the protocol
// at 20 samples per period of its top frequency. False with *failed set when not.
bool RunOrReadProtocol(const RunContext& ctx, const ProtocolSource& source,
                       const SteppedSineProtocol& protocol,
                       const std::vector<double>& initial_state, ProtocolLog* logged, double* rate,
                       AnalysisOutput* failed) {
  const SteppedSineSetup& setup = protocol.setup;
  RigRun run;
  run.drive = "stepped_sine";
  run.phase_rad = setup.phase_rad;
  run.duration_s = protocol.Duration() + 0.1;
  run.initial_state = {initial_state[0], initial_state[1]};
  const SteppedSineDrive drive = protocol.Drive();
  for (const auto& st : drive.steps()) {
    run.step_t_s.push_back(st.start_s);
    run.step_frequency_hz.push_back(st.frequency_hz);
    run.step_amplitude_a.push_back({st.amplitude_1_a, st.amplitude_2_a});
  }
  bool bad_input = false;
  if (const std::string why = LoadProtocolLog(ctx, source, run, logged, &bad_input); !why.empty()) {
    *failed = bad_input ? AnalysisOutput::BadInput(why) : AnalysisOutput::Failed(why);
    return false;
  }
  const EncoderLog& log = logged->log;
  if (log.t_s.empty() || log.t_s.back() < protocol.Duration() - 1e-3) {
    *failed = AnalysisOutput::BadInput(
        "the log (" + std::to_string(log.t_s.empty() ? 0.0 : log.t_s.back()) +
        " s) is shorter than the protocol (" + std::to_string(protocol.Duration()) + " s)");
    return false;
  }
  *rate = log.sample_rate_hz > 0 ? log.sample_rate_hz : 1000.0;
  const double top_hz = setup.sweep_frequency ? std::max(setup.from, setup.to) : setup.frequency_hz;
  if (*rate < 20.0 * top_hz) {
    *failed =
        AnalysisOutput::BadInput("the log's sample rate (" + std::to_string(*rate) +
                                 " Hz) is below 20 samples per period of the top frequency (" +
                                 std::to_string(top_hz) + " Hz)");
    return false;
  }
  return true;
}

}  // namespace

namespace {

// The models simulated through the protocol from the same start, read by the same code: into
// *sources; an error message when a simulation fails.
std::string SimulateSources(const RunContext& ctx, const SteppedSineAnalysis& a,
                            const SteppedSineProtocol& protocol, double rate,
                            std::vector<Source>* sources) {
  const auto shared_drive = std::make_shared<SteppedSineDrive>(protocol.Drive());
  for (ModelKind k : a.simulated) {
    std::vector<double> t, th;
    std::string why;
    try {
      const Pendulum model(k, ctx.parameters, shared_drive);
      if (!SimulateProtocol(model, protocol, a.initial_state, rate, ctx.spec.solver, &t, &th, &why))
        return "model " + std::string(ModelName(k)) + ": " + why;
    } catch (const std::exception& e) {
      return "model " + std::string(ModelName(k)) + ": " + e.what();
    }
    sources->push_back({std::string("model ") + ModelName(k),
                        ReadSteppedSine(t, th, {}, protocol, a.reading),
                        {}});
  }
  return "";
}

// Each model against the experiment visit by visit, each balance against it, and every source's
// hysteresis.
struct SineAgreement {
  nlohmann::json models = nlohmann::json::array();
  nlohmann::json balances = nlohmann::json::array();
  nlohmann::json hysteresis;
};
SineAgreement AgreementOf(const std::vector<Source>& sources, const std::vector<double>& ladder,
                          const Table& balance, const std::vector<std::string>& balance_ids) {
  SineAgreement g;
  const Source& exp = sources.front();
  for (std::size_t src = 1; src < sources.size(); ++src) {
    const ReadingAgreement m = CompareReadings(exp.readings, sources[src].readings);
    g.models.push_back({{"model", sources[src].label + ", simulated through the protocol"},
                        {"compared_visits", m.compared},
                        {"same_class", m.same_class},
                        {"same_class_share", m.same_class_share},
                        {"rms_half_range_difference_rad", m.rms_half_range_difference_rad},
                        {"rms_theta_m_difference_rad", m.rms_theta_m_difference_rad},
                        {"hysteresis_values", sources[src].directions.differ.size()},
                        {"hysteresis_ranges", RangesJson(sources[src].directions, ladder)}});
  }
  for (std::size_t b = 0; b < balance_ids.size(); ++b) {
    const BalanceAgreement m = CompareWithBalance(exp.readings, BalanceOf(balance, double(b)));
    g.balances.push_back({{"id", balance_ids[b]},
                          {"compared_visits", m.compared},
                          {"within_10_percent", m.within_10_percent},
                          {"rms_theta_m_difference_rad", m.rms_theta_m_difference_rad}});
  }
  for (std::size_t src = 0; src < sources.size(); ++src) {
    const DirectionComparison& d = sources[src].directions;
    g.hysteresis[src == 0 ? std::string("experiment") : sources[src].label] = {
        {"compared_values", d.compared},
        {"values_that_differ", d.differ.size()},
        {"ranges", RangesJson(d, ladder)}};
  }
  return g;
}

// Claim 8 from the experiment's hysteresis, with the models' counts beside it.
nlohmann::json HysteresisClaimJson(const std::vector<Source>& sources, bool sweep_frequency) {
  const DirectionComparison& ed = sources.front().directions;
  Claim c = HysteresisClaim(static_cast<int>(ed.differ.size()), ed.compared,
                            sweep_frequency ? "frequency" : "amplitude");
  nlohmann::json models = nlohmann::json::object();
  for (std::size_t src = 1; src < sources.size(); ++src)
    models[sources[src].label] = sources[src].directions.differ.size();
  c.evidence["models_values_that_differ"] = models;
  return c.ToJson();
}

constexpr const char* kSteppedSineMethod =
    "each visit read over its last sample periods of the drive: strobe points at the drive "
    "phase's zeros (shifted by the logged current's lag), Savitzky-Golay θ and θ̇, the period "
    "class within the angle tolerance, maxima by a zig-zag detector of the set prominence, half "
    "range and f/2 amplitude; models 1 and 2 simulated through the same protocol from the same "
    "start and read by the same code; classes and amplitudes compared visit by visit; a value's "
    "rising and falling visits differ (hysteresis) when classes differ or, both periodic, half "
    "ranges differ by more than 5 % plus the angle tolerance (two chaotic visits are not told "
    "apart)";

}  // namespace

AnalysisOutput SteppedSineAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const SteppedSineProtocol protocol = MakeSteppedSineProtocol(a.setup);
  ProtocolLog logged;
  double rate = 0.0;
  if (AnalysisOutput failed;
      !RunOrReadProtocol(ctx, a.source, protocol, a.initial_state, &logged, &rate, &failed))
    return failed;
  std::vector<Source> sources;
  sources.push_back({"experiment",
                     ReadSteppedSine(logged.log.t_s, ProtocolTheta(logged.log), logged.log.i1_a,
                                     protocol, a.reading),
                     {}});
  if (const std::string why = SimulateSources(ctx, a, protocol, rate, &sources); !why.empty())
    return AnalysisOutput::Failed(why);
  const std::vector<double> ladder = LadderValues(protocol);
  for (Source& s : sources) s.directions = CompareDirections(s.readings, a.reading.tolerance_rad);

  AnalysisOutput out;
  Table steps = tables::kSineSteps.Make(), maxima = tables::kSineMaxima.Make(),
        balance = tables::kSineBalance.Make();
  nlohmann::json labels = nlohmann::json::array();
  for (std::size_t src = 0; src < sources.size(); ++src) {
    labels.push_back(sources[src].label);
    for (std::size_t v = 0; v < sources[src].readings.size(); ++v) {
      const SineReading& r = sources[src].readings[v];
      AddStepRow(src, v, r, &steps);
      for (double mx : r.maxima_rad)
        maxima.AddRow({static_cast<double>(src), static_cast<double>(v),
                       static_cast<double>(r.visit.direction), r.visit.value, mx});
    }
  }
  std::vector<std::string> balance_ids;
  if (const std::string why = LoadBalances(ctx, a.source.models, &balance, &balance_ids);
      !why.empty())
    return AnalysisOutput::BadInput(why);
  int exp_ok = 0;
  for (const SineReading& r : sources.front().readings) exp_ok += r.ok ? 1 : 0;
  const SineAgreement g = AgreementOf(sources, ladder, balance, balance_ids);
  out.top_level["agreement"] = {{"models", g.models},
                                {"balances", g.balances},
                                {"hysteresis", g.hysteresis},
                                {"method", std::string(kSteppedSineMethod)}};
  // Fig 8 against f; the caption reading of Figs 14-15 against Im.
  if (a.setup.down) out.claims.push_back(HysteresisClaimJson(sources, a.setup.sweep_frequency));
  out.summary = {{"parameter", a.parameter},
                 {"from", a.setup.from},
                 {"to", a.setup.to},
                 {"count", a.setup.count},
                 {"down", a.setup.down},
                 {"visits", protocol.visits.size()},
                 {"read_visits", exp_ok},
                 {"duration_s", protocol.Duration()},
                 {"settle_s", a.setup.settle_s},
                 {"sample_periods", a.setup.sample_periods},
                 {"tolerance_rad", a.reading.tolerance_rad},
                 {"prominence_rad", a.reading.prominence_rad},
                 {"max_period", a.reading.max_period},
                 {"initial_state", a.initial_state},
                 {"sources", labels},
                 {"hysteresis", g.hysteresis},
                 {"agreement", g.models}};
  AddProtocolSource(a.source, &logged, &out);
  out.tables.push_back(std::move(steps));
  out.tables.push_back(std::move(maxima));
  out.tables.push_back(std::move(balance));
  return out;
}

// --- stepped-sine map (Figs 6–7) -----------------------------------------------------------

namespace {

// A compared period_map experiment: its id, model and cells.
struct ComparedMap {
  std::string id, model;
  SimulatedMapCells cells;
};

// The simulated maps compared (read before the rig runs): an error message when one is not at
// the spec's phase or cannot be read.
std::string LoadMaps(const RunContext& ctx, const std::vector<std::string>& ids,
                     std::vector<ComparedMap>* out) {
  for (const std::string& id : ids) {
    nlohmann::json r;
    if (std::string why = LoadCompared(ctx, id, "period_map", &r); !why.empty()) return why;
    Table t;
    if (std::string why = ReadComparedTable(ctx, id, r, tables::kPeriodMap.name, &t); !why.empty())
      return why;
    if (std::abs(r["drive"].value("phase_rad", kNaN) - ctx.spec.drive.phase_rad) > 1e-9)
      return "model experiment '" + id + "' is at another phase";
    out->push_back({id, r.value("model", ""),
                    MakeSimulatedMapCells(Column(t, "frequency_hz"), Column(t, "amplitude_a"),
                                          Column(t, "period_code"))});
  }
  return "";
}

// Each simulated map against the measured one, cell by cell.
nlohmann::json MapAgreementJson(const SineMapGrid& g, const std::vector<ComparedMap>& maps) {
  nlohmann::json per_model = nlohmann::json::array();
  for (const ComparedMap& cm : maps) {
    const MapAgreement m = CompareWithSimulatedMap(g, cm.cells);
    per_model.push_back({{"id", cm.id},
                         {"model", cm.model},
                         {"cells_compared", m.cells_compared},
                         {"same_class_rising", m.same_rising},
                         {"same_class_falling", m.same_falling},
                         {"same_class_share_rising", m.Share(m.same_rising)},
                         {"same_coarse_class_share_rising", m.Share(m.coarse_rising)},
                         {"same_coarse_class_share_falling", m.Share(m.coarse_falling)},
                         {"same_coarse_class_share_either", m.Share(m.coarse_either)}});
  }
  return per_model;
}

}  // namespace

AnalysisOutput SteppedSineMapAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  std::vector<ComparedMap> compared_maps;
  if (const std::string why = LoadMaps(ctx, a.source.models, &compared_maps); !why.empty())
    return AnalysisOutput::BadInput(why);
  const SteppedSineProtocol protocol = MakeSteppedSineProtocol(a.setup);
  ProtocolLog logged;
  double rate = 0.0;
  if (AnalysisOutput failed;
      !RunOrReadProtocol(ctx, a.source, protocol, a.initial_state, &logged, &rate, &failed))
    return failed;
  const std::vector<SineReading> readings = ReadSteppedSine(
      logged.log.t_s, ProtocolTheta(logged.log), logged.log.i1_a, protocol, a.reading);

  // The grid, frequency-major like a simulated map: up and down readings per cell.
  const SineMapGrid g = GridOfMap(readings, a.setup, a.reading.tolerance_rad);
  const std::size_t nf = g.frequencies_hz.size(), na = g.amplitudes_a.size();
  PeriodMapResult up_map, down_map;
  up_map.frequencies_hz = g.frequencies_hz;
  up_map.amplitudes_a = g.amplitudes_a;
  down_map = up_map;
  up_map.codes = g.up_codes;
  down_map.codes = g.down_codes;
  Table map = tables::kSineMap.Make();
  for (std::size_t fi = 0; fi < nf; ++fi)
    for (std::size_t ai = 0; ai < na; ++ai) {
      const std::size_t c = fi * na + ai;
      map.AddRow({g.frequencies_hz[fi], g.amplitudes_a[ai], static_cast<double>(g.up_codes[c]),
                  static_cast<double>(g.down_codes[c]), g.up_half_range_rad[c],
                  g.down_half_range_rad[c], g.differ[c] ? 1.0 : 0.0});
    }
  AnalysisOutput out;
  for (const Claim& c :
       MapClaimsAt(up_map, a.setup.phase_rad, a.small_amplitude_a, a.sensitive_above_hz)) {
    Claim e = c;
    e.evidence["source"] = "experiment: the rising sweeps of a stepped-sine map";
    out.claims.push_back(e.ToJson());
  }
  Table steps = tables::kSineSteps.Make();
  for (std::size_t v = 0; v < readings.size(); ++v) AddStepRow(0, v, readings[v], &steps);
  out.tables.push_back(std::move(map));
  out.tables.push_back(std::move(steps));
  const double f_lo = std::min(a.setup.from, a.setup.to), f_hi = std::max(a.setup.from, a.setup.to);
  out.summary = {
      {"grid",
       {{"frequency_hz", {f_lo, f_hi, nf}},
        {"amplitude_a", {a.setup.rows_a.front(), a.setup.rows_a.back(), na}}}},
      {"initial_state", a.initial_state},
      {"tolerance_rad", a.reading.tolerance_rad},
      {"phase_rad", a.setup.phase_rad},
      {"alpha_rad", ctx.pendulum.parameters().alpha_rad},
      {"settle_s", a.setup.settle_s},
      {"sample_periods", a.setup.sample_periods},
      {"down", a.setup.down},
      {"visits", readings.size()},
      {"duration_s", protocol.Duration()},
      {"class_shares_rising", ClassShares(up_map.codes)},
      {"class_shares_falling", ClassShares(down_map.codes)},
      {"hysteresis",
       {{"cells_compared", g.cells_compared}, {"cells_that_differ", g.cells_that_differ}}},
      {"agreement", MapAgreementJson(g, compared_maps)},
      {"method",
       "one continuous run: at each Im row the frequency ladder stepped up and down, "
       "each visit held settle_s and read over sample_periods periods as in "
       "stepped_sine; a model's class at its map's nearest cell compared with the "
       "visit's (exactly, and coarsened to rest / period 1 / periods 2-10 / longer or "
       "chaotic, what 16 read periods can tell)"}};
  // As a simulated map's, for claim 5's second half (a composite's
  // no_oscillation_grows_with_alpha).
  const Claim c5 = NoOscillationClaim(up_map, a.small_amplitude_a);
  out.summary["no_oscillation_share"] = c5.evidence["no_oscillation_share"];
  out.summary["small_amplitude_no_oscillation_share"] =
      c5.evidence["small_amplitude_no_oscillation_share"];
  AddProtocolSource(a.source, &logged, &out);
  return out;
}

}  // namespace magpend
