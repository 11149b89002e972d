#include "pipeline/kinds/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/analysis/tables.hpp"
#include "core/model/pendulum.hpp"
#include "core/solve/integrator.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

AnalysisOutput TrajectoryAnalysis::Run(const RunContext& ctx) const {
  const auto& a = *this;
  const Pendulum& p = ctx.pendulum;
  const ExperimentSpec& s = ctx.spec;
  AnalysisOutput out;
  TrajectoryRequest req;
  req.y0 = {a.initial_state[0], a.initial_state[1]};
  req.t_end = a.duration_s;
  const long n = static_cast<long>(std::floor(a.duration_s * a.sample_rate_hz + 1e-9));
  for (long k = 1; k <= n; ++k)
    req.output_times.push_back(static_cast<double>(k) / a.sample_rate_hz);
  if (req.output_times.empty() || req.output_times.back() < a.duration_s)
    req.output_times.push_back(a.duration_s);
  // Local maxima of θ: θ̇ crosses zero downwards.
  req.events.push_back({[](double, const double* y) { return y[1]; }, -1, false});
  const TrajectoryResult tr = Integrate(p, req, s.solver);
  out.ok = tr.ok();
  out.message = tr.message;
  const bool constant = p.drive().IsConstant();
  Table traj = tables::kTrajectory.Make();
  auto row = [&](double t, const std::vector<double>& y) {
    const Currents c = p.drive().At(t);
    traj.AddRow({t, y[0], y[1], c.i1_a, c.i2_a, constant ? p.Energy(y[0], y[1], c) : kNaN});
  };
  row(0.0, req.y0);
  for (std::size_t k = 0; k < tr.times.size(); ++k) row(tr.times[k], tr.states[k]);
  Table maxima = tables::kTrajectoryMaxima.Make();
  for (const EventHit& e : tr.events) maxima.AddRow({e.t, e.y.empty() ? kNaN : e.y[0]});
  double max_abs = 0.0;
  for (const auto& y : tr.states) max_abs = std::max(max_abs, std::abs(y[0]));
  out.summary = {{"samples", traj.rows.size()},
                 {"maxima", maxima.rows.size()},
                 {"max_abs_theta_rad", max_abs},
                 {"t_final_s", tr.t_final},
                 {"solver_stats",
                  {{"steps", tr.stats.steps},
                   {"rhs_evaluations", tr.stats.rhs_evaluations},
                   {"failed_steps", tr.stats.failed_steps}}}};
  if (constant && !tr.states.empty()) {
    const Currents c = p.drive().At(0.0);
    const double e0 = p.Energy(req.y0[0], req.y0[1], c);
    out.summary["energy_initial_j"] = e0;
    out.summary["energy_final_j"] = p.Energy(tr.y_final[0], tr.y_final[1], c);
  }
  out.top_level["solver"] = {{"method", MethodName(s.solver.method)},
                             {"rtol", s.solver.rtol},
                             {"atol", s.solver.atol},
                             {"max_steps", s.solver.max_steps}};
  out.tables.push_back(std::move(traj));
  out.tables.push_back(std::move(maxima));
  return out;
}

}  // namespace magpend
