// The two-parameter kind: curves of folds and period doublings over (f, Im1 = Im2).
#include "pipeline/kinds/curves.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <utility>

#include "core/analysis/tables.hpp"
#include "core/ensemble/thread_pool.hpp"
#include "core/io/csv.hpp"
#include "core/model/pendulum.hpp"
#include "pipeline/kinds/orbits.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxFrequency = 1e3, kMaxAmplitude = 10.0;

// The code of a curve's kind, as the branch events number them.
int KindCode(CurveKind k) { return EventCode(CurveKindName(k)); }

// The period map of `over` as a grid of codes.
bool ReadMapGrid(const std::filesystem::path& file, MapGrid* g, std::string* why) {
  const Table t = ReadTable(file, tables::kPeriodMap);
  return GridOfCells(Column(t, "frequency_hz"), Column(t, "amplitude_a"), Column(t, "period_code"),
                     g, why);
}

double Share(long part, long all) { return all > 0 ? double(part) / double(all) : kNaN; }

nlohmann::json MapComparisonJson(const CurveMapComparison& m) {
  nlohmann::json per = nlohmann::json::array();
  for (const CurveMapComparison::PerCurve& c : m.per_curve)
    per.push_back({{"samples", c.samples},
                   {"separating", c.separating},
                   {"separating_share", Share(c.separating, c.samples)}});
  return {{"per_curve", per},
          {"samples", m.samples},
          {"separating", m.separating},
          {"separating_share", Share(m.separating, m.samples)},
          {"boundaries_with_periodic_side", m.boundaries},
          {"boundaries_near_a_curve", m.boundaries_near},
          {"boundaries_near_share", Share(m.boundaries_near, m.boundaries)},
          {"periodic_periodic_boundaries", m.periodic_periodic},
          {"periodic_periodic_near_a_curve", m.periodic_periodic_near},
          {"periodic_periodic_near_share", Share(m.periodic_periodic_near, m.periodic_periodic)},
          {"method",
           "a curve separates where the cells 1.5 cells to either side of it (normal to the "
           "curve, sampled every half cell) differ in class; a boundary (neighbouring cells of "
           "different classes, one of them periodic) is near a curve within 2 cells"}};
}

}  // namespace

SystemAt2 PendulumPlane(const Pendulum& p) {
  const auto& d = dynamic_cast<const SineDrive&>(p.drive());
  const ModelKind kind = p.kind();
  const PendulumParameters params = p.parameters();
  const double phase = d.phase_rad();
  return [=](double f, double a) {
    auto drive = std::make_shared<SineDrive>(a, a, f, phase);
    return SweptSystem{std::make_shared<Pendulum>(kind, params, drive), 1.0 / f};
  };
}

namespace {

// What the seeds give: the curves followed, the starts table, the seeds' summaries.
struct CurveSearch {
  std::vector<FollowedCurve> curves;
  Table starts = tables::kCurveStarts.Make();
  nlohmann::json seeds_json = nlohmann::json::array();
  long shots = 0;
  int skipped = 0;  // events not followed: max_curves reached
};

// A curve from one event of a seed's branch, unless one of its kind already passes there or
// max_curves are followed.
void StartCurve(const BifurcationCurvesAnalysis& a, const SystemAt2& plane,
                const IntegratorOptions& solver, std::size_t si, const BranchEvent& e,
                CurveSearch* cs) {
  const CurveSeed& seed = a.seeds[si];
  const double sf = a.frequency_hz[1] - a.frequency_hz[0], sa = a.amplitude_a[1] - a.amplitude_a[0];
  const CurveKind kind = e.kind == "fold" ? CurveKind::kFold : CurveKind::kPeriodDoubling;
  const int period = e.orbit.period;
  const auto start_row = [&](double status) {
    cs->starts.AddRow({double(si), double(KindCode(kind)), double(period), e.parameter,
                       seed.amplitude_a, status, 1.0});
  };
  // An event on a curve already followed (its mirror orbit's, or another seed's) is not
  // followed again.
  const int on = CurveNear(cs->curves, kind, period, e.parameter, seed.amplitude_a, sf, sa, 2e-3);
  if (on < 0 && int(cs->curves.size()) >= a.max_curves) {
    ++cs->skipped;
    start_row(-2.0);
    return;
  }
  if (on >= 0) {
    start_row(-1.0);
    return;
  }
  CurveOptions co = a.curve;
  co.from = {a.frequency_hz[0], a.amplitude_a[0]};
  co.to = {a.frequency_hz[1], a.amplitude_a[1]};
  co.solver = solver;
  // Both directions from the start side by side.
  std::array<BifurcationCurve, 2> half;
  RunParallel(2, 0, [&](std::size_t k) {
    half[k] = ContinueBifurcationCurve(plane, kind, period, {e.parameter, seed.amplitude_a},
                                       e.orbit.state, k == 0 ? -1 : +1, co);
  });
  FollowedCurve fc = JoinCurve(half[0], half[1]);
  fc.kind = kind;
  fc.period = period;
  fc.seed = int(si);
  fc.start = {e.parameter, seed.amplitude_a};
  cs->shots += fc.shots;
  start_row(fc.points.empty() ? -3.0 : double(cs->curves.size()));
  cs->curves.push_back(std::move(fc));
}

// The seed's orbit continued in f both ways, each located fold and period doubling of its
// branches the start of a curve unless one of its kind already passes there.
void FollowSeed(const BifurcationCurvesAnalysis& a, const SystemAt2& plane,
                const IntegratorOptions& solver, std::size_t si, CurveSearch* cs) {
  const CurveSeed& seed = a.seeds[si];
  const SystemAt line = [&plane, amp = seed.amplitude_a](double f) { return plane(f, amp); };
  OrbitSearchOptions so = a.search;
  so.only_period = seed.period;
  so.max_period = std::max(so.max_period, seed.period);
  so.search_periods = std::max(so.search_periods, so.max_period + 1);
  so.shooting.solver = solver;
  const SweptSystem s0 = line(seed.frequency_hz);
  const OrbitSearchResult found = FindOrbits(*s0.system, s0.drive_period_s, 0.0,
                                             {seed.initial_state[0], seed.initial_state[1]}, so);
  nlohmann::json sj = {{"frequency_hz", seed.frequency_hz},
                       {"amplitude_a", seed.amplitude_a},
                       {"period", seed.period},
                       {"initial_state", seed.initial_state}};
  const PeriodicOrbit* first = StartingOrbit(found.orbits);
  if (!found.ok || !first) {
    sj["found"] = false;
    sj["message"] = found.ok ? "no orbit of period " + std::to_string(seed.period) +
                                   " found from the seed's trajectory"
                             : found.message;
    cs->seeds_json.push_back(sj);
    return;
  }
  ContinuationOptions o = a.options;
  o.from = a.frequency_hz[0];
  o.to = a.frequency_hz[1];
  o.shooting = so.shooting;
  // Down and up in f side by side (each half is independent of the other).
  std::array<ContinuationResult, 2> branch;
  RunParallel(2, 0, [&](std::size_t k) {
    ContinuationOptions ok = o;
    ok.direction = k == 0 ? -1 : +1;
    branch[k] = ContinueOrbit(line, seed.frequency_hz, *first, ok);
  });
  std::vector<std::string> ends;
  for (const ContinuationResult& r : branch) {
    cs->shots += r.shots;
    ends.push_back(r.ok ? r.end_reason : r.message);
  }
  const CurveStartEvents ev = CurveStarts({&branch[0], &branch[1]}, a.curve.max_residual);
  sj["found"] = true;
  sj["orbit_period"] = first->period;
  sj["stable"] = first->stable;
  sj["multipliers"] = MultipliersJson(first->multipliers);
  sj["branch_ends"] = ends;
  sj["events"] = ev.events.size();
  sj["events_above_max_residual"] = ev.above_max_residual;
  cs->seeds_json.push_back(sj);
  for (const BranchEvent& e : ev.events) StartCurve(a, plane, solver, si, e, cs);
}

nlohmann::json CurvesJson(const std::vector<FollowedCurve>& curves, Table* points) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const FollowedCurve& fc = curves[c];
    for (std::size_t k = 0; k < fc.points.size(); ++k) {
      const CurvePoint& q = fc.points[k];
      const auto mu = [&q](std::size_t i) { return MultiplierAt(q.multipliers, i); };
      points->AddRow({double(c), double(k), double(KindCode(fc.kind)), double(fc.period), q.p[0],
                      q.p[1], q.state[0], q.state[1], mu(0).real(), mu(0).imag(), mu(1).real(),
                      mu(1).imag(), q.other_modulus, q.residual, q.test});
    }
    const auto range = CurveRange(fc.points);
    out.push_back({{"curve", c},
                   {"kind", CurveKindName(fc.kind)},
                   {"name", BranchEventName(CurveKindName(fc.kind))},
                   {"period", fc.period},
                   {"seed", fc.seed},
                   {"start", {{"frequency_hz", fc.start[0]}, {"amplitude_a", fc.start[1]}}},
                   {"points", fc.points.size()},
                   {"frequency_range", {range[0][0], range[0][1]}},
                   {"amplitude_range", {range[1][0], range[1][1]}},
                   {"ends", {fc.end_first, fc.end_last}},
                   {"shots", fc.shots},
                   {"message", fc.message}});
  }
  return out;
}

// Against the period map named by `over`: into summary.
void MapCheck(const RunContext& ctx, const std::string& over,
              const std::vector<FollowedCurve>& curves, nlohmann::json* summary) {
  (*summary)["over"] = over;
  const std::filesystem::path file = ctx.out_root / over / "data" / "map.csv";
  if (!std::filesystem::exists(file)) {
    (*summary)["over_error"] = "no " + file.string() + " (run " + over + " first)";
    return;
  }
  try {
    MapGrid g;
    std::string why;
    if (ReadMapGrid(file, &g, &why))
      (*summary)["map_comparison"] = MapComparisonJson(CompareCurvesWithMap(g, curves));
    else
      (*summary)["over_error"] = why;
  } catch (const std::exception& ex) {
    (*summary)["over_error"] = ex.what();
  }
}

}  // namespace

AnalysisOutput BifurcationCurvesAnalysis::Run(const RunContext& ctx) const {
  const auto t_start = std::chrono::steady_clock::now();
  const SystemAt2 plane = PendulumPlane(ctx.pendulum);
  const IntegratorOptions solver = ShootingSolver(ctx.spec.solver);
  CurveSearch cs;
  for (std::size_t si = 0; si < seeds.size(); ++si) FollowSeed(*this, plane, solver, si, &cs);
  Table points = tables::kCurvePoints.Make();
  AnalysisOutput out;
  out.summary = {
      {"frequency_hz", frequency_hz},
      {"amplitude_a", amplitude_a},
      {"seeds", cs.seeds_json},
      {"curves", CurvesJson(cs.curves, &points)},
      {"curves_followed", cs.curves.size()},
      {"events_not_followed", cs.skipped},
      {"shots", cs.shots},
      {"run_time_s",
       std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count()},
      {"method",
       {{"curves",
         "pseudo-arclength on (P^n(x) - x, g) = 0 in (x, f, Im), g = det(M - I) (fold) or "
         "det(M + I) (period doubling); chord Newton, Jacobian by forward differences of the "
         "flow and of M"},
        {"seeds",
         "orbit by Newton shooting from the seed's trajectory, continued in f at the "
         "seed's Im; each located fold and period doubling starts a curve"},
        {"tolerance", curve.tolerance},
        {"steps", {curve.min_step, curve.initial_step, curve.max_step}},
        {"max_points", curve.max_points},
        {"max_curves", max_curves},
        {"solver", solver.Describe()}}}};
  if (!over.empty()) MapCheck(ctx, over, cs.curves, &out.summary);
  out.tables = {std::move(points), std::move(cs.starts)};
  return out;
}

}  // namespace magpend
