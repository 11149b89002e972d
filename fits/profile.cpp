#include "fits/profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace magpend::shooting {

namespace {

constexpr int kMaxSolvesPerSide = 6;
constexpr double kRiseTolerance = 0.05;  // |rise / threshold − 1| at an accepted bound

struct Point {
  double u;       // distance from the optimum, block units
  double g;       // √(rise / threshold) − 1: 0 at the bound, −1 at the optimum
  Shooting warm;  // the re-solved blocks there
};

// The weighted data residuals of s, per log.
std::vector<std::vector<double>> Weighted(const ProfileProblem& p, const Shooting& s) {
  double join = 0.0;
  auto r = EvaluateResiduals(*p.sh, s, &join, nullptr);
  for (std::size_t l = 0; l < r.size(); ++l)
    for (std::size_t k = 0; k < r[l].size(); ++k) r[l][k] *= p.logs[l]->weight[k];
  return r;
}

// k: the long-run variance of the optimum's residuals e along the direction d = r(trial) − e
// (Newey–West with a Bartlett window), Σ_k Σ_|j|≤L w_j d_k d_{k+j} e_k e_{k+j} / rise, with
// w_j = 1 − |j|/(L+1) and rise the trial's 2·cost over the optimum's. Linearised, the estimate's
// error along the profile is d·e / rise (the continuity residuals carry no noise but share the
// rise), so its variance is (d·C·d) / rise² and the bound at 1.96 of it lies where the rise is
// χ² (d·C·d) / rise: the variance the noise has in the way the profiled value moves the model,
// correlated residuals included.
double DirectionalVariance(const ProfileProblem& p, const std::vector<std::vector<double>>& trial,
                           double rise) {
  double num = 0.0;
  const auto window = static_cast<std::size_t>(std::max(0, p.window));
  for (std::size_t l = 0; l < trial.size(); ++l) {
    const std::vector<double>& e = p.residuals[l];
    const std::size_t n = e.size();
    std::vector<double> d(n), de(n);
    for (std::size_t k = 0; k < n; ++k) {
      d[k] = trial[l][k] - e[k];
      de[k] = d[k] * e[k];
    }
    for (std::size_t k = 0; k < n; ++k) {
      num += de[k] * de[k];
      for (std::size_t j = 1; j <= window && k + j < n; ++j)
        num += 2.0 * (1.0 - static_cast<double>(j) / static_cast<double>(window + 1)) * de[k] *
               de[k + j];
    }
  }
  return rise > 0 ? std::max(p.min_variance, num / rise) : p.min_variance;
}

// 2·cost with free value `entry` held at v, re-solved from `warm` moved along the linearised
// regression of the other free values on this one; NaN when the solve fails. *warm receives the
// solution.
double Solve(const ProfileProblem& p, std::size_t entry, double v, Shooting* warm) {
  const std::size_t idx = p.free_indices[entry];
  const double dv = v - warm->blocks[idx];
  const double var =
      p.covariance(static_cast<Eigen::Index>(entry), static_cast<Eigen::Index>(entry));
  for (std::size_t j = 0; j < p.free_indices.size(); ++j) {
    if (j == entry) continue;
    const double c = p.covariance(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(entry));
    if (!(var > 0) || !std::isfinite(c)) continue;
    double& b = warm->blocks[p.free_indices[j]];
    b = std::clamp(b + c / var * dv, p.lower[j], p.upper[j]);
  }
  warm->blocks[idx] = v;
  Freedom f = p.freedom;
  if (idx < static_cast<std::size_t>(kNumParams))
    f.slot[idx] = false;
  else
    f.offset[idx - kNumParams] = false;
  ceres::Problem problem;
  BuildProblem(*p.sh, f, warm, &problem);
  ceres::Solver::Summary summary;
  ceres::Solve(p.options, &problem, &summary);
  if (!summary.IsSolutionUsable() || !std::isfinite(summary.final_cost))
    return std::numeric_limits<double>::quiet_NaN();
  return 2.0 * summary.final_cost;
}

// The bound on one side (dir = ±1); *open when the profile stays below the threshold up to the
// value's bound.
double Side(const ProfileProblem& p, std::size_t entry, int dir, ProfileInterval* out, bool* open) {
  const std::size_t idx = p.free_indices[entry];
  const double hat = p.optimum->blocks[idx];
  const double limit = dir > 0 ? p.upper[entry] - hat : hat - p.lower[entry];
  const double var =
      p.covariance(static_cast<Eigen::Index>(entry), static_cast<Eigen::Index>(entry));
  double u = std::sqrt(var) * 1.96;
  if (!(u > 0) || !std::isfinite(u)) u = 0.05 * std::max(std::abs(hat), 1e-3);
  // The bracket: the best point below the threshold (g < 0) and above it (g > 0).
  Point below{0.0, -1.0, *p.optimum};
  bool have_above = false;
  Point above{0.0, 0.0, {}};
  *open = false;
  double threshold = 0.0;  // set at the first trial point
  double& variance = dir > 0 ? out->variance_hi : out->variance_lo;
  for (int n = 0; n < kMaxSolvesPerSide; ++n) {
    u = std::min(u, limit);
    const bool at_limit = u >= limit;
    Shooting warm = below.warm;
    const double cost = Solve(p, entry, hat + dir * u, &warm);
    ++out->solves;
    if (!std::isfinite(cost)) {
      if (have_above) {
        u = 0.5 * (below.u + above.u);
      } else {
        u = 0.5 * (below.u + u);
      }
      if (n == kMaxSolvesPerSide - 1) {
        out->ok = false;
        out->why = "a profile re-solve failed";
      }
      continue;
    }
    out->lowest_cost = std::min(out->lowest_cost, cost);
    if (threshold == 0.0) {
      variance = DirectionalVariance(p, Weighted(p, warm), cost - p.cost);
      threshold = p.chi_square * variance;
    }
    const double g = std::sqrt(std::max(0.0, cost - p.cost) / threshold) - 1.0;
    // √ of the rise is linear in the value for a quadratic profile: g = ±5 % of the rise is
    // about ±2.5 % of g + 1.
    if (std::abs(g) < 0.5 * kRiseTolerance) return hat + dir * u;
    if (g < 0) {
      below = {u, g, std::move(warm)};
      if (at_limit) {
        *open = true;
        return hat + dir * limit;
      }
    } else {
      above = {u, g, std::move(warm)};
      have_above = true;
    }
    // The secant between the bracket's ends (or from the optimum through the point below).
    const Point& a = below;
    const Point& b = have_above ? above : below;
    double next;
    if (have_above) {
      next = a.u - a.g * (b.u - a.u) / (b.g - a.g);
    } else {
      // g + 1 ∝ u: extrapolate to g = 0, at least doubling the step's growth guard.
      next = a.g > -1.0 ? a.u / (a.g + 1.0) : 2.0 * a.u;
      next = std::min(next, 4.0 * a.u);
    }
    if (!std::isfinite(next) || next <= 0) next = have_above ? 0.5 * (a.u + above.u) : 2.0 * u;
    u = next;
  }
  if (have_above) {  // not converged: interpolate in the bracket
    return hat + dir * (below.u - below.g * (above.u - below.u) / (above.g - below.g));
  }
  *open = true;
  return hat + dir * below.u;
}

}  // namespace

ProfileInterval Profile(const ProfileProblem& p, std::size_t entry) {
  ProfileInterval out;
  out.lowest_cost = p.cost;
  out.lo = Side(p, entry, -1, &out, &out.open_lo);
  out.hi = Side(p, entry, +1, &out, &out.open_hi);
  return out;
}

}  // namespace magpend::shooting
