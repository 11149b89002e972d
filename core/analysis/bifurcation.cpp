#include "core/analysis/bifurcation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/analysis/claims.hpp"
#include "core/ensemble/thread_pool.hpp"

namespace magpend {

std::array<double, 2> NextChainStart(const std::array<double, 2>& y, const BifurcationOptions& o) {
  constexpr double kRest = 1e-9;
  if (o.rest_kick_rad > 0 && std::abs(y[0]) < kRest && std::abs(y[1]) < kRest)
    return {y[0] + o.rest_kick_rad, y[1]};
  return y;
}

std::vector<double> SweepValues(const BifurcationOptions& o) {
  std::vector<double> v(o.count);
  for (int k = 0; k < o.count; ++k) v[k] = o.from + (o.to - o.from) * k / (o.count - 1);
  return v;
}

namespace {

BifurcationPoint Compute(const SystemAt& at, double value, std::array<double, 2> y0,
                         const BifurcationOptions& o) {
  BifurcationPoint p;
  p.value = value;
  const SweptSystem s = at(value);
  const StrobeResult st = Stroboscope(*s.system, s.drive_period_s, 0.0, y0, o.strobe);
  p.ok = st.ok;
  p.message = st.message;
  p.period_code = st.period_code;
  p.maxima_rad = st.maxima_rad;
  p.amplitude_rad = st.amplitude_rad;
  p.final_state = st.ok ? st.final_state : y0;
  if (st.ok && o.lyapunov) {
    const LyapunovResult ly =
        LyapunovAfterStrobe(*s.system, st, s.drive_period_s, o.lyapunov_periods, o.strobe.solver);
    if (ly.ok) {
      p.lyapunov_per_s = ly.exponent_per_s;
    } else {
      p.ok = false;
      p.message = "Lyapunov: " + ly.message;
    }
  }
  return p;
}

}  // namespace

BifurcationResult Bifurcation(const SystemAt& at, const BifurcationOptions& o) {
  BifurcationResult r;
  std::string why;
  if (!o.IsValid(&why)) {
    r.ok = false;
    r.message = "invalid bifurcation options: " + why;
    return r;
  }
  const std::vector<double> values = SweepValues(o);
  const std::size_t n = values.size();
  BifurcationBranch fixed{"fixed", std::vector<BifurcationPoint>(o.fixed ? n : 0)};
  BifurcationBranch up{"up", std::vector<BifurcationPoint>(o.continued_up ? n : 0)};
  BifurcationBranch down{"down", std::vector<BifurcationPoint>(o.continued_down ? n : 0)};

  // Tasks: the two chains first (they are the longest), then every fixed value on its own.
  std::vector<std::function<void()>> tasks;
  if (o.continued_up)
    tasks.push_back([&] {
      std::array<double, 2> y = o.initial_state;
      for (std::size_t k = 0; k < n; ++k)
        y = NextChainStart((up.points[k] = Compute(at, values[k], y, o)).final_state, o);
    });
  if (o.continued_down)
    tasks.push_back([&] {
      std::array<double, 2> y = o.initial_state;
      for (std::size_t k = n; k-- > 0;)
        y = NextChainStart((down.points[k] = Compute(at, values[k], y, o)).final_state, o);
    });
  if (o.fixed)
    for (std::size_t k = 0; k < n; ++k)
      tasks.push_back([&, k] { fixed.points[k] = Compute(at, values[k], o.initial_state, o); });

  const auto start = std::chrono::steady_clock::now();
  RunParallel(tasks.size(), o.threads, [&](std::size_t t) { tasks[t](); });
  r.sweep_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.threads = o.threads > 0 ? o.threads : DefaultThreads();

  for (BifurcationBranch* b : {&fixed, &up, &down}) {
    if (b->points.empty()) continue;
    for (const auto& p : b->points) r.failed_points += !p.ok;
    r.branches.push_back(std::move(*b));
  }
  return r;
}

BranchDifference CompareFixedAndContinued(const BifurcationBranch& fixed,
                                          const BifurcationBranch& up) {
  BranchDifference d;
  for (std::size_t k = 0; k < fixed.points.size(); ++k) {
    const auto& x = fixed.points[k];
    const auto& y = up.points[k];
    if (!x.ok || !y.ok) continue;
    ++d.compared;
    const bool amp_differs = std::abs(x.amplitude_rad - y.amplitude_rad) >
                             0.05 * std::max(x.amplitude_rad, y.amplitude_rad) + 1e-3;
    d.differ += x.period_code != y.period_code || amp_differs;
  }
  return d;
}

BranchClassCounts CountClasses(const BifurcationResult& r) {
  BranchClassCounts c;
  for (const BifurcationBranch& br : r.branches) {
    std::array<int, 12> histogram{};
    for (const BifurcationPoint& q : br.points) {
      if (q.ok && q.period_code >= 0) ++histogram[q.period_code];
      if (q.ok && !std::isnan(q.lyapunov_per_s)) {
        ++c.lyapunov_compared;
        c.lyapunov_agree += LyapunovAgreesWithPeriod(q.period_code, q.lyapunov_per_s);
      }
    }
    c.period_code_counts.push_back(histogram);
  }
  return c;
}

}  // namespace magpend
