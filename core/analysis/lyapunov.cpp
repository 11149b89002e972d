#include "core/analysis/lyapunov.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace magpend {

namespace {

// More renormalisations than this is a mistyped interval, not a computation anyone waits for.
constexpr double kMaxIntervals = 1e8;

// (y, δ) ↦ (f(t, y), J(t, y) δ). The scratch Jacobian makes Rhs non-reentrant, which is fine:
// each LargestLyapunovExponent call owns its own instance.
class TangentSystem final : public OdeSystem {
 public:
  explicit TangentSystem(const OdeSystem& base)
      : base_(base), n_(base.Dimension()), jac_(n_ * n_) {}
  [[nodiscard]] std::size_t Dimension() const override { return 2 * n_; }
  void Rhs(double t, const double* y, double* dydt) const override {
    base_.Rhs(t, y, dydt);
    base_.Jacobian(t, y, jac_.data());
    const double* delta = y + n_;
    for (std::size_t i = 0; i < n_; ++i) {
      double s = 0.0;
      for (std::size_t j = 0; j < n_; ++j) s += jac_[i * n_ + j] * delta[j];
      dydt[n_ + i] = s;
    }
  }

 private:
  const OdeSystem& base_;
  std::size_t n_;
  mutable std::vector<double> jac_;
};

// Number of intervals of length at most dt covering span; the slack keeps a span that is a whole
// number of intervals up to rounding from gaining a last, vanishingly short one.
long IntervalCount(double span, double dt) {
  if (span <= 0) return 0;
  return std::max(1L, static_cast<long>(std::ceil(span / dt * (1.0 - 1e-12))));
}

}  // namespace

bool LyapunovOptions::IsValid(std::string* why) const {
  std::ostringstream ss;
  // Written as !(in range) so that NaN fails.
  if (!(transient_s >= 0 && std::isfinite(transient_s))) {
    ss << "transient_s = " << transient_s << " must be finite and >= 0";
  } else if (!(duration_s > 0 && std::isfinite(duration_s))) {
    ss << "duration_s = " << duration_s << " must be finite and > 0";
  } else if (!(renormalization_interval_s > 0 && std::isfinite(renormalization_interval_s))) {
    ss << "renormalization_interval_s = " << renormalization_interval_s
       << " must be finite and > 0";
  } else if (!(renormalization_interval_s <= 0.5 * duration_s)) {
    // At least two intervals, so the first-half estimate (the convergence measure) exists.
    ss << "renormalization_interval_s = " << renormalization_interval_s
       << " must be <= duration_s / 2 = " << 0.5 * duration_s;
  } else if ((duration_s + transient_s) / renormalization_interval_s > kMaxIntervals) {
    ss << "renormalization_interval_s = " << renormalization_interval_s
       << " gives more than 1e8 intervals over transient_s + duration_s";
  } else if (max_running_points < 2) {
    ss << "max_running_points = " << max_running_points << " must be >= 2";
  } else {
    std::string solver_why;
    if (!solver.IsValid(&solver_why)) ss << "solver." << solver_why;
  }
  if (ss.str().empty()) return true;
  if (why != nullptr) *why = ss.str();
  return false;
}

LyapunovResult LargestLyapunovExponent(const OdeSystem& system, double t0_s,
                                       const std::vector<double>& y0,
                                       const LyapunovOptions& options) {
  LyapunovResult result;
  result.final_state = y0;
  result.t_final_s = t0_s;
  std::string why;
  if (!options.IsValid(&why)) {
    result.message = "invalid LyapunovOptions: ";
    result.message.append(why);
    return result;
  }
  const std::size_t n = system.Dimension();
  if (!system.HasJacobian()) {
    result.message =
        "the system has no analytic Jacobian (HasJacobian() is false); the variational equation "
        "needs one";
    return result;
  }
  if (n == 0 || y0.size() != n || !std::isfinite(t0_s) ||
      !std::all_of(y0.begin(), y0.end(), [](double v) { return std::isfinite(v); })) {
    std::ostringstream ss;
    ss << "y0 must hold Dimension() = " << n << " finite values (got " << y0.size()
       << ") and t0_s must be finite";
    result.message = ss.str();
    return result;
  }

  const TangentSystem tangent(system);
  std::vector<double> z(2 * n, 1.0 / std::sqrt(static_cast<double>(n)));
  std::copy(y0.begin(), y0.end(), z.begin());

  const double dt = options.renormalization_interval_s;
  // One interval from a to b; returns ln‖δ(b)‖ with δ(a) of unit length, and renormalises δ.
  const auto advance = [&](double a, double b, double* log_growth) -> bool {
    TrajectoryRequest req;
    req.t0 = a;
    req.y0 = z;
    req.t_end = b;
    const TrajectoryResult r = Integrate(tangent, req, options.solver);
    result.rhs_evaluations += r.stats.rhs_evaluations;
    result.t_final_s = r.t_final;
    if (!r.ok() || r.y_final.size() != 2 * n) {
      result.message = "integration failed: ";
      result.message.append(r.message);
      return false;
    }
    z = r.y_final;
    double norm2 = 0.0;
    for (std::size_t i = n; i < 2 * n; ++i) norm2 += z[i] * z[i];
    const double norm = std::sqrt(norm2);
    if (!(norm > 0 && std::isfinite(norm))) {
      std::ostringstream ss;
      ss << "the tangent vector's norm became " << norm << " at t = " << b
         << " (shorten renormalization_interval_s)";
      result.message = ss.str();
      return false;
    }
    for (std::size_t i = n; i < 2 * n; ++i) z[i] /= norm;
    *log_growth = std::log(norm);
    return true;
  };
  const auto finish_state = [&] { result.final_state.assign(z.begin(), z.begin() + n); };

  // Boundaries come from their index, not by accumulating dt, so long runs do not drift.
  const long transient_intervals = IntervalCount(options.transient_s, dt);
  for (long k = 0; k < transient_intervals; ++k) {
    const double a = t0_s + static_cast<double>(k) * dt;
    const double b = k + 1 == transient_intervals ? t0_s + options.transient_s
                                                  : t0_s + static_cast<double>(k + 1) * dt;
    double ignored = 0.0;
    if (!advance(a, b, &ignored)) {
      finish_state();
      return result;
    }
  }

  const double start = t0_s + options.transient_s;
  const long count = IntervalCount(options.duration_s, dt);
  const long half = count / 2;
  const long stride =
      std::max(1L, (count + options.max_running_points - 1) / options.max_running_points);
  double sum = 0.0;
  double half_sum = 0.0;
  double half_time = 0.0;
  for (long k = 0; k < count; ++k) {
    const double a = start + static_cast<double>(k) * dt;
    const double b =
        k + 1 == count ? start + options.duration_s : start + static_cast<double>(k + 1) * dt;
    double growth = 0.0;
    if (!advance(a, b, &growth)) {
      finish_state();
      return result;
    }
    sum += growth;
    const double elapsed = b - start;
    if (k + 1 == half) {
      half_sum = sum;
      half_time = elapsed;
    }
    if ((k + 1) % stride == 0 || k + 1 == count) result.running.push_back({elapsed, sum / elapsed});
  }
  finish_state();
  result.intervals = static_cast<int>(count);
  result.exponent_per_s = sum / options.duration_s;
  result.half_time_estimate_per_s = half_sum / half_time;
  result.convergence_per_s = std::abs(result.exponent_per_s - result.half_time_estimate_per_s);
  result.ok = true;
  return result;
}

}  // namespace magpend
