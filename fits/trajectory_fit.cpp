#include "fits/trajectory_fit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <thread>

#include <ceres/ceres.h>
#include <ceres/manifold.h>

#include "analysis/differentiate.hpp"

namespace magpend {

namespace {

using namespace fit_slot;  // NOLINT: the slots name the parameters in the equation below
constexpr int kNumParams = kCount;
double Get(const PendulumParameters& p, int slot) { return GetFitParameter(p, slot); }
void Set(PendulumParameters* p, int slot, double v) { SetFitParameter(p, slot, v); }
bool UsedBy(ModelKind m, int slot) { return FitParameterUsedBy(m, slot); }

// θ̈ of model 1 (charges) or model 2 (fitted) with parameter values P[slot].
template <class T>
T Acceleration(bool charges, const T* P, const T& th, const T& om, double i1, double i2) {
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  using std::tanh;
  T torque;
  const T u1 = th - P[kAlpha], u2 = th + P[kAlpha];
  if (charges) {
    const T q1 = 1.0 + P[kEpsilon] - cos(u1), q2 = 1.0 + P[kEpsilon] - cos(u2);
    torque = P[kSigma] * (i1 * sin(u1) / (q1 * sqrt(q1)) + i2 * sin(u2) / (q2 * sqrt(q2)));
  } else {
    torque =
        2.0 * P[kA] / P[kB] * (i1 * u1 * exp(-u1 * u1 / P[kB]) + i2 * u2 * exp(-u2 * u2 / P[kB]));
  }
  const T stribeck =
      (P[kMc] + (P[kMs] - P[kMc]) * exp(-om * om / (P[kVs] * P[kVs]))) * tanh(P[kChi] * om);
  const T friction = P[kBeta] * om + stribeck;
  const T restoring = P[kC] * th + P[kGamma] * sin(th);
  return (torque - friction - restoring) / P[kJ];
}

// One log's fitted window, ready for the integrator.
struct LogData {
  std::string source;
  std::vector<double> t, theta, i1, i2, velocity, weight;
  std::string currents;        // how the drive was obtained
  double current_rms_a = 0.0;  // logged currents minus their fitted series (sine runs)
};

struct Segment {
  const LogData* data;
  int first, last;  // sample indices; residuals at first..last-1 (and last for the final one)
  bool final;
};

struct Shared {
  bool charges;
  double scale[kNumParams];
  double inv_sigma;
  int substeps;
};

// Integrates one segment from state s0, writing θ residuals and returning the end state.
template <class T>
void IntegrateSegment(const Shared& sh, const Segment& seg, bool weighted, const T* x, const T* s0,
                      T* r, T* end) {
  T P[kNumParams];
  for (int k = 0; k < kNumParams; ++k) P[k] = x[k] * sh.scale[k];
  const LogData& d = *seg.data;
  T th = s0[0], om = s0[1];
  int n = 0;
  for (int k = seg.first;; ++k) {
    if (k < seg.last || seg.final)
      r[n++] = (th - d.theta[static_cast<std::size_t>(k)]) *
               (weighted ? sh.inv_sigma * d.weight[static_cast<std::size_t>(k)] : sh.inv_sigma);
    if (k == seg.last) break;
    const auto kk = static_cast<std::size_t>(k);
    const double dt = d.t[kk + 1] - d.t[kk], h = dt / sh.substeps;
    const double di1 = (d.i1[kk + 1] - d.i1[kk]) / sh.substeps;
    const double di2 = (d.i2[kk + 1] - d.i2[kk]) / sh.substeps;
    for (int s = 0; s < sh.substeps; ++s) {
      const double a1 = d.i1[kk] + s * di1, a2 = d.i2[kk] + s * di2;
      const double m1 = a1 + 0.5 * di1, m2 = a2 + 0.5 * di2, e1 = a1 + di1, e2 = a2 + di2;
      const T k1t = om, k1o = Acceleration(sh.charges, P, th, om, a1, a2);
      const T k2t = om + 0.5 * h * k1o,
              k2o = Acceleration(sh.charges, P, T(th + 0.5 * h * k1t), k2t, m1, m2);
      const T k3t = om + 0.5 * h * k2o,
              k3o = Acceleration(sh.charges, P, T(th + 0.5 * h * k2t), k3t, m1, m2);
      const T k4t = om + h * k3o, k4o = Acceleration(sh.charges, P, T(th + h * k3t), k4t, e1, e2);
      th = th + (h / 6.0) * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
      om = om + (h / 6.0) * (k1o + 2.0 * k2o + 2.0 * k3o + k4o);
    }
  }
  end[0] = th;
  end[1] = om;
}

// Data residuals plus continuity with the next segment's start state.
struct JoinedSegmentCost {
  const Shared* sh;
  Segment seg;
  double inv_c_theta, inv_c_velocity;
  template <class T>
  bool operator()(const T* x, const T* s0, const T* s1, T* r) const {
    T end[2];
    IntegrateSegment(*sh, seg, true, x, s0, r, end);
    const int n = seg.last - seg.first;
    r[n] = (end[0] - s1[0]) * inv_c_theta;
    r[n + 1] = (end[1] - s1[1]) * inv_c_velocity;
    return true;
  }
};

// The last segment of a log: data residuals only.
struct FinalSegmentCost {
  const Shared* sh;
  Segment seg;
  template <class T>
  bool operator()(const T* x, const T* s0, T* r) const {
    T end[2];
    IntegrateSegment(*sh, seg, true, x, s0, r, end);
    return true;
  }
};

// 1.4826 × the median absolute residual (a standard deviation for Gaussian residuals).
double RobustSpread(const std::vector<std::vector<double>>& r) {
  std::vector<double> a;
  for (const auto& rl : r)
    for (double v : rl) a.push_back(std::abs(v));
  if (a.empty()) return 0.0;
  std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(a.size() / 2), a.end());
  return 1.4826 * a[a.size() / 2];
}

std::string Fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// Least-squares fit of a DC term and the odd harmonics 1, 3, …, harmonics of the drive frequency
// to y(t): the currents of a sine run, with the amplifier's lag (and with more harmonics its
// symmetric clipping), from noisy samples. *rms receives the RMS of y minus the series.
std::vector<double> FourierSmooth(const std::vector<double>& t, const std::vector<double>& y,
                                  double frequency_hz, int harmonics, double* rms) {
  const auto n = static_cast<Eigen::Index>(t.size());
  Eigen::MatrixXd a(n, 1 + 2 * ((harmonics + 1) / 2));
  const double w = 2 * std::numbers::pi * frequency_hz;
  for (Eigen::Index k = 0; k < n; ++k) {
    a(k, 0) = 1.0;
    for (int h = 1, c = 1; h <= harmonics; h += 2, c += 2) {
      a(k, c) = std::cos(h * w * t[static_cast<std::size_t>(k)]);
      a(k, c + 1) = std::sin(h * w * t[static_cast<std::size_t>(k)]);
    }
  }
  const Eigen::VectorXd c =
      a.colPivHouseholderQr().solve(Eigen::Map<const Eigen::VectorXd>(y.data(), n));
  const Eigen::VectorXd fit = a * c;
  *rms = std::sqrt((Eigen::Map<const Eigen::VectorXd>(y.data(), n) - fit).squaredNorm() /
                   static_cast<double>(n));
  return {fit.data(), fit.data() + n};
}

// The currents that drive the model at every sample of the window (see the header):
// none → 0; sine → the logged currents' Fourier series (the header's drive when not logged);
// constant or recorded → the logged currents, Savitzky–Golay smoothed. *how says which.
bool FillCurrents(const EncoderLog& log, const TrajectoryFitOptions& opt, LogData* d,
                  std::string* how, std::string* why) {
  auto finite = [](const std::vector<double>& v) {
    return !v.empty() && std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
  };
  const bool logged = finite(log.i1_a) && finite(log.i2_a);
  if (log.drive == "none") {
    std::fill(d->i1.begin(), d->i1.end(), 0.0);
    std::fill(d->i2.begin(), d->i2.end(), 0.0);
    *how = "none (zero currents)";
  } else if (log.drive == "sine" && logged) {
    double rms1 = 0, rms2 = 0;
    d->i1 = FourierSmooth(d->t, d->i1, log.drive_frequency_hz, opt.current_harmonics, &rms1);
    d->i2 = FourierSmooth(d->t, d->i2, log.drive_frequency_hz, opt.current_harmonics, &rms2);
    d->current_rms_a = std::max(rms1, rms2);
    *how = "logged currents, DC and odd harmonics to " + std::to_string(opt.current_harmonics) +
           " (residual " + Fmt(d->current_rms_a * 1e3) + " mA rms)";
  } else if (log.drive == "sine") {
    const double w = 2 * std::numbers::pi * log.drive_frequency_hz;
    for (std::size_t k = 0; k < d->t.size(); ++k) {
      d->i1[k] = log.drive_amplitude_1_a * std::sin(w * d->t[k]);
      d->i2[k] = log.drive_amplitude_2_a * std::sin(w * d->t[k] - log.drive_phase_rad);
    }
    *how = "the header's sine drive (no current columns)";
  } else if (logged) {
    const int m = opt.current_half_window;
    if (m > 0 && static_cast<int>(d->t.size()) > 2 * m + 1) {
      d->i1 = SavitzkyGolaySmooth(d->i1, m, 2);
      d->i2 = SavitzkyGolaySmooth(d->i2, m, 2);
    }
    *how =
        "logged currents, Savitzky-Golay smoothed over " + std::to_string(2 * m + 1) + " samples";
  } else {
    *why = log.source.string() + ": drive '" + log.drive +
           "' needs the current columns i1_A and i2_A, which the log lacks";
    return false;
  }
  return true;
}

}  // namespace

double FitModelAcceleration(ModelKind model, const PendulumParameters& p, double theta,
                            double velocity, double i1, double i2) {
  double P[kNumParams];
  for (int k = 0; k < kNumParams; ++k) P[k] = Get(p, k);
  return Acceleration(model == ModelKind::kCharges, P, theta, velocity, i1, i2);
}

TrajectoryFitResult FitTrajectories(ModelKind model, const PendulumParameters& start,
                                    const std::vector<EncoderLog>& logs,
                                    const TrajectoryFitOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  TrajectoryFitResult res;
  res.model = model;
  res.options = opt;
  res.fitted = start;
  std::string why;
  if (model != ModelKind::kCharges && model != ModelKind::kFitted) {
    res.message = "only models 1 and 2 can be fitted";
    return res;
  }
  if (!opt.IsValid(&why)) {
    res.message = "invalid fit options: " + why;
    return res;
  }
  if (model == ModelKind::kCharges && !start.HasSigma()) {
    res.message = "model 1 needs a start value of sigma";
    return res;
  }
  if (!start.IsValid(&why)) {
    res.message = "invalid start parameters: " + why;
    return res;
  }
  if (logs.empty()) {
    res.message = "no log to fit";
    return res;
  }
  std::vector<bool> is_free(kNumParams, false);
  for (const auto& f : opt.free) {
    const int k = FitParameterIndex(f);
    if (!UsedBy(model, k)) {
      res.message = std::string("parameter '") + FitParameters()[static_cast<std::size_t>(k)].name +
                    "' is not part of model " + ModelName(model);
      return res;
    }
    is_free[static_cast<std::size_t>(k)] = true;
  }

  // Data: the window of each log, θ at the centre of the counts' interval, start velocities.
  double noise = opt.theta_noise_rad;
  std::vector<LogData> data;
  for (const EncoderLog& log : logs) {
    const double q = 2 * std::numbers::pi / log.counts_per_rev;
    if (noise == 0.0) noise = q / std::sqrt(12.0);
    LogData d;
    d.source = log.source.string();
    for (std::size_t k = 0; k < log.t_s.size(); ++k) {
      if (log.t_s[k] < opt.from_s || log.t_s[k] > opt.to_s) continue;
      d.t.push_back(log.t_s[k]);
      d.theta.push_back((log.counts[k] + 0.5) * q);
      const bool has = k < log.i1_a.size() && k < log.i2_a.size();
      d.i1.push_back(has ? log.i1_a[k] : 0.0);
      d.i2.push_back(has ? log.i2_a[k] : 0.0);
    }
    const int need = 2 * opt.velocity_half_window + 1;
    if (static_cast<int>(d.t.size()) < std::max(need, 4)) {
      res.message = d.source + ": only " + std::to_string(d.t.size()) +
                    " samples in the fitted window [" + Fmt(opt.from_s) + ", " + Fmt(opt.to_s) +
                    "] s; at least " + std::to_string(std::max(need, 4)) + " are needed";
      return res;
    }
    std::string how;
    if (!FillCurrents(log, opt, &d, &how, &why)) {
      res.message = why;
      return res;
    }
    d.velocity =
        SavitzkyGolayDerivative(d.theta, 1.0 / log.sample_rate_hz, opt.velocity_half_window, 3);
    d.weight.assign(d.t.size(), 1.0);
    d.currents = how;
    // Distortion the series misses (clipping) shows as a residual well above the channel noise.
    if (d.current_rms_a > 0.02)
      res.warnings.push_back(
          d.source + ": the logged currents deviate from their fitted series by " +
          Fmt(d.current_rms_a * 1e3) + " mA rms (clipping?): raise current_harmonics");
    data.push_back(std::move(d));
  }
  res.noise_rad = noise;

  Shared sh{};
  sh.charges = model == ModelKind::kCharges;
  sh.inv_sigma = 1.0 / noise;
  sh.substeps = opt.substeps;
  for (int k = 0; k < kNumParams; ++k) {
    const double v = Get(start, k);
    sh.scale[k] = v != 0.0 && std::isfinite(v) ? std::abs(v) : 1.0;
  }
  std::vector<double> x(kNumParams);
  for (int k = 0; k < kNumParams; ++k) {
    const double v = Get(start, k);
    x[static_cast<std::size_t>(k)] = std::isfinite(v) ? v / sh.scale[k] : 0.0;
  }

  // Segments and their start states.
  std::vector<Segment> segments;
  std::vector<std::array<double, 2>> states;
  std::vector<int> log_of_segment;
  for (std::size_t l = 0; l < data.size(); ++l) {
    const LogData& d = data[l];
    const int n = static_cast<int>(d.t.size());
    const double dt = (d.t.back() - d.t.front()) / (n - 1);
    const int len = std::max(2, static_cast<int>(std::lround(opt.segment_s / dt)));
    for (int a = 0; a < n - 1; a += len) {
      int b = std::min(a + len, n - 1);
      if (n - 1 - b < len / 2) b = n - 1;  // no short tail segment
      segments.push_back({&d, a, b, b == n - 1});
      states.push_back(
          {d.theta[static_cast<std::size_t>(a)], d.velocity[static_cast<std::size_t>(a)]});
      log_of_segment.push_back(static_cast<int>(l));
      res.samples += b - a + (b == n - 1 ? 1 : 0);
      if (b == n - 1) break;
    }
  }
  res.segments = static_cast<int>(segments.size());

  ceres::Problem::Options po;
  ceres::Problem problem(po);
  problem.AddParameterBlock(x.data(), kNumParams);
  std::vector<int> fixed;
  for (int k = 0; k < kNumParams; ++k)
    if (!is_free[static_cast<std::size_t>(k)]) fixed.push_back(k);
  if (!fixed.empty()) problem.SetManifold(x.data(), new ceres::SubsetManifold(kNumParams, fixed));
  // Bounds: α in (0, π/2); the others within a factor `bound_factor` of their start values (a
  // trust-region step that shrinks ε or σ tenfold makes the torque too sharp to integrate).
  for (int k = 0; k < kNumParams; ++k) {
    if (!is_free[static_cast<std::size_t>(k)]) continue;
    if (k == kAlpha) {
      problem.SetParameterLowerBound(x.data(), k, 1e-6);
      problem.SetParameterUpperBound(x.data(), k, std::numbers::pi / 2 / sh.scale[k]);
    } else if (x[static_cast<std::size_t>(k)] > 0) {
      problem.SetParameterLowerBound(x.data(), k,
                                     x[static_cast<std::size_t>(k)] / opt.bound_factor);
      problem.SetParameterUpperBound(x.data(), k,
                                     x[static_cast<std::size_t>(k)] * opt.bound_factor);
    } else {
      problem.SetParameterLowerBound(x.data(), k, 0.0);
    }
  }
  const double inv_c_theta = opt.continuity_weight / noise;
  const double inv_c_velocity = opt.continuity_weight / (noise * 10.0);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Segment& seg = segments[s];
    const int n = seg.last - seg.first + (seg.final ? 1 : 0);
    if (seg.final) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<FinalSegmentCost, ceres::DYNAMIC, kNumParams, 2>(
              new FinalSegmentCost{&sh, seg}, n),
          nullptr, x.data(), states[s].data());
    } else {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<JoinedSegmentCost, ceres::DYNAMIC, kNumParams, 2, 2>(
              new JoinedSegmentCost{&sh, seg, inv_c_theta, inv_c_velocity}, n + 2),
          nullptr, x.data(), states[s].data(), states[s + 1].data());
    }
  }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = opt.max_iterations;
  so.num_threads = opt.threads > 0
                       ? opt.threads
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  so.function_tolerance = 1e-10;
  so.parameter_tolerance = 1e-10;
  so.logging_type = ceres::SILENT;

  // The model θ of every sample and the residuals in noise units, from the current states.
  auto evaluate = [&](bool fill_traces) {
    std::vector<std::vector<double>> r(data.size());
    if (fill_traces) res.traces.assign(data.size(), {});
    double join = 0;
    int joins = 0;
    for (std::size_t s = 0; s < segments.size(); ++s) {
      const Segment& seg = segments[s];
      const LogData& d = *seg.data;
      const auto l = static_cast<std::size_t>(log_of_segment[s]);
      // Unweighted: θ_model − θ at every sample, in noise units.
      const int n = seg.last - seg.first + (seg.final ? 1 : 0);
      std::vector<double> rr(static_cast<std::size_t>(n)), end(2);
      IntegrateSegment(sh, seg, false, x.data(), states[s].data(), rr.data(), end.data());
      r[l].insert(r[l].end(), rr.begin(), rr.end());
      if (!seg.final) {
        join += (end[0] - states[s + 1][0]) * (end[0] - states[s + 1][0]);
        ++joins;
      }
      if (fill_traces) {
        FittedTrace& tr = res.traces[l];
        tr.source = d.source;
        tr.currents = d.currents;
        for (int k = 0; k < n; ++k) {
          const auto kk = static_cast<std::size_t>(seg.first + k);
          tr.t_s.push_back(d.t[kk]);
          tr.theta_data_rad.push_back(d.theta[kk]);
          tr.theta_model_rad.push_back(d.theta[kk] + rr[static_cast<std::size_t>(k)] * noise);
        }
      }
    }
    res.rms_continuity_rad = joins ? std::sqrt(join / joins) : 0.0;
    return r;
  };

  ceres::Solver::Summary summary;
  int iterations = 0;
  double threshold = opt.huber_scale;  // noise units
  // Stage 0: the segments' start states alone, the parameters held at their start values; the
  // velocities estimated from counts are too rough at the coil passages to start the full fit.
  problem.SetParameterBlockConstant(x.data());
  ceres::Solve(so, &problem, &summary);
  iterations += static_cast<int>(summary.iterations.size());
  problem.SetParameterBlockVariable(x.data());
  for (int round = 0; round <= opt.robust_rounds; ++round) {
    ceres::Solve(so, &problem, &summary);
    if (round == 0) res.initial_cost = summary.initial_cost;
    iterations += static_cast<int>(summary.iterations.size());
    if (summary.termination_type == ceres::FAILURE || !summary.IsSolutionUsable()) break;
    if (round == opt.robust_rounds) break;
    // Huber weights from the residuals of this solve, the threshold in units of their robust
    // spread (1.4826 MAD, at least the noise): a model that misses the data everywhere is not
    // made of outliers.
    const auto r = evaluate(false);
    threshold = opt.huber_scale * std::max(1.0, RobustSpread(r));
    for (std::size_t l = 0; l < data.size(); ++l)
      for (std::size_t k = 0; k < r[l].size(); ++k) {
        const double a = std::abs(r[l][k]);
        data[l].weight[k] = a <= threshold ? 1.0 : std::sqrt(threshold / a);
      }
  }
  res.iterations = iterations;
  res.cost = summary.final_cost;
  res.converged = summary.termination_type == ceres::CONVERGENCE;
  res.message = summary.BriefReport();
  if (!summary.IsSolutionUsable()) {
    res.message = "the fit failed: " + summary.message;
    return res;
  }

  // Traces and residual statistics.
  const auto r = evaluate(true);
  double ss = 0;
  int m = 0, outliers = 0;
  for (std::size_t l = 0; l < data.size(); ++l) {
    double sl = 0;
    for (double v : r[l]) {
      sl += v * v;
      if (std::abs(v) > threshold) ++outliers;
    }
    ss += sl;
    m += static_cast<int>(r[l].size());
    res.traces[l].rms_residual_rad = std::sqrt(sl / static_cast<double>(r[l].size())) * noise;
  }
  res.rms_residual_rad = std::sqrt(ss / m) * noise;
  // Serial correlation of the residuals (quantisation of slow motion, model mismatch): the
  // intervals are widened by the AR(1) factor √((1+ρ)/(1−ρ)), ρ the lag-1 autocorrelation.
  {
    double num = 0, den = 0;
    for (const auto& rl : r)
      for (std::size_t k = 0; k < rl.size(); ++k) {
        den += rl[k] * rl[k];
        if (k > 0) num += rl[k] * rl[k - 1];
      }
    res.residual_lag1_correlation = den > 0 ? std::clamp(num / den, 0.0, 0.99) : 0.0;
  }
  const double rho = res.residual_lag1_correlation;
  res.interval_inflation = std::sqrt((1 + rho) / (1 - rho));
  const int p =
      static_cast<int>(std::count(is_free.begin(), is_free.end(), true)) + 2 * res.segments;
  res.residual_scale = std::sqrt(2.0 * res.cost / std::max(1, m - p));
  if (outliers > 0)
    res.warnings.push_back(std::to_string(outliers) + " of " + std::to_string(m) +
                           " samples lie beyond " + Fmt(threshold) +
                           " noise units and were down-weighted (Huber)");
  for (int k = 0; k < kNumParams; ++k)
    Set(&res.fitted, k, x[static_cast<std::size_t>(k)] * sh.scale[k]);
  if (!is_free[kEpsilon]) res.fitted.epsilon_override = start.epsilon_override;

  // Covariance of the free parameters.
  std::vector<int> free_slots;
  for (int k = 0; k < kNumParams; ++k)
    if (is_free[static_cast<std::size_t>(k)]) free_slots.push_back(k);
  const auto nf = free_slots.size();
  Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(nf),
                                                  static_cast<Eigen::Index>(nf), std::nan(""));
  bool have_cov = false;
  {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::SPARSE_QR;
    co.num_threads = so.num_threads;
    co.apply_loss_function = false;
    ceres::Covariance covariance(co);
    std::vector<std::pair<const double*, const double*>> blocks = {{x.data(), x.data()}};
    if (covariance.Compute(blocks, &problem)) {
      Eigen::Matrix<double, kNumParams, kNumParams, Eigen::RowMajor> c;
      covariance.GetCovarianceBlock(x.data(), x.data(), c.data());
      for (std::size_t i = 0; i < nf; ++i)
        for (std::size_t j = 0; j < nf; ++j)
          cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
              c(free_slots[i], free_slots[j]) * sh.scale[free_slots[i]] * sh.scale[free_slots[j]] *
              res.residual_scale * res.residual_scale * res.interval_inflation *
              res.interval_inflation;
      have_cov = true;
    } else {
      res.identifiable = false;
      res.warnings.push_back(
          "the covariance could not be computed: the Jacobian is rank deficient, so the free "
          "parameters are not identifiable together from these logs (free fewer, e.g. fix J)");
    }
  }
  res.correlation = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(nf),
                                              static_cast<Eigen::Index>(nf), std::nan(""));
  for (int k = 0; k < kNumParams; ++k) {
    if (!UsedBy(model, k)) continue;
    const FitParameterInfo& info = FitParameters()[static_cast<std::size_t>(k)];
    FittedParameter fp{.name = info.name,
                       .key = info.key,
                       .symbol = info.symbol,
                       .unit = info.unit,
                       .free = is_free[static_cast<std::size_t>(k)],
                       .start = Get(start, k),
                       .value = Get(res.fitted, k)};
    if (fp.free && fp.start > 0 &&
        (fp.value <= fp.start / opt.bound_factor * (1 + 1e-6) ||
         fp.value >= fp.start * opt.bound_factor * (1 - 1e-6)))
      res.warnings.push_back(std::string(info.name) + " ended at its bound (start ×/÷ " +
                             Fmt(opt.bound_factor) + "): the fit did not find an interior optimum");
    const auto it = std::find(free_slots.begin(), free_slots.end(), k);
    if (it != free_slots.end() && have_cov) {
      const auto i = static_cast<Eigen::Index>(it - free_slots.begin());
      fp.std_error = std::sqrt(std::max(0.0, cov(i, i)));
      fp.ci95_lo = fp.value - 1.96 * fp.std_error;
      fp.ci95_hi = fp.value + 1.96 * fp.std_error;
      if (1.96 * fp.std_error > std::abs(fp.value)) {
        res.identifiable = false;
        res.warnings.push_back(
            std::string(info.name) + " is not identifiable: its 95 % interval (±" +
            Fmt(1.96 * fp.std_error) + ") is wider than its value (" + Fmt(fp.value) + ")");
      }
    }
    res.parameters.push_back(fp);
  }
  for (int k : free_slots)
    res.free_names.push_back(FitParameters()[static_cast<std::size_t>(k)].name);
  if (have_cov) {
    for (std::size_t i = 0; i < nf; ++i)
      for (std::size_t j = 0; j < nf; ++j) {
        const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
        res.correlation(a, b) = cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
      }
    for (std::size_t i = 0; i < nf; ++i)
      for (std::size_t j = i + 1; j < nf; ++j) {
        const double c =
            res.correlation(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        if (std::abs(c) > 0.99) {
          res.identifiable = false;
          res.warnings.push_back(res.free_names[i] + " and " + res.free_names[j] +
                                 " are correlated at " + Fmt(c) +
                                 ": the logs hardly tell them apart");
        }
      }
  }
  res.ok = have_cov && summary.IsSolutionUsable();
  if (!res.converged)
    res.warnings.push_back("Ceres stopped without convergence: " + summary.message);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

nlohmann::json TrajectoryFitResult::ToJson() const {
  using nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json params = json::object(), values = json::object();
  for (const auto& p : parameters) {
    params[p.name] = {{"key", p.key},
                      {"symbol", p.symbol},
                      {"unit", p.unit},
                      {"free", p.free},
                      {"start", p.start},
                      {"value", p.value},
                      {"std_error", num(p.std_error)},
                      {"ci95", json::array({num(p.ci95_lo), num(p.ci95_hi)})}};
    values[p.key] = p.value;
  }
  json corr = json::array();
  for (Eigen::Index i = 0; i < correlation.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < correlation.cols(); ++j) row.push_back(num(correlation(i, j)));
    corr.push_back(row);
  }
  json traces_json = json::array();
  for (const auto& t : traces)
    traces_json.push_back({{"source", t.source},
                           {"currents", t.currents},
                           {"samples", t.t_s.size()},
                           {"rms_residual_rad", t.rms_residual_rad}});
  return {{"model", ModelName(model)},
          {"ok", ok},
          {"converged", converged},
          {"message", message},
          {"parameters", params},
          {"parameter_values", values},
          {"free", free_names},
          {"correlation", corr},
          {"identifiable", identifiable},
          {"warnings", warnings},
          {"initial_cost", initial_cost},
          {"cost", cost},
          {"rms_residual_rad", rms_residual_rad},
          {"rms_continuity_rad", rms_continuity_rad},
          {"noise_rad", noise_rad},
          {"residual_scale", residual_scale},
          {"residual_lag1_correlation", residual_lag1_correlation},
          {"interval_inflation", interval_inflation},
          {"samples", samples},
          {"segments", segments},
          {"iterations", iterations},
          {"seconds", seconds},
          {"logs", traces_json},
          {"options",
           {{"segment_s", options.segment_s},
            {"substeps", options.substeps},
            {"from_s", options.from_s},
            {"to_s", num(options.to_s)},
            {"continuity_weight", options.continuity_weight},
            {"huber_scale", options.huber_scale},
            {"bound_factor", options.bound_factor},
            {"robust_rounds", options.robust_rounds},
            {"velocity_half_window", options.velocity_half_window},
            {"current_half_window", options.current_half_window},
            {"current_harmonics", options.current_harmonics}}}};
}

PendulumParameters ParametersFromFitJson(const nlohmann::json& fit, PendulumParameters base) {
  if (!fit.is_object() || !fit.contains("parameter_values") || !fit["parameter_values"].is_object())
    throw std::runtime_error("fit result has no object 'parameter_values'");
  for (const auto& [key, v] : fit["parameter_values"].items()) {
    const int k = FitParameterIndex(key);
    if (k < 0) throw std::runtime_error("fit result: unknown parameter '" + key + "'");
    if (!v.is_number()) throw std::runtime_error("fit result: '" + key + "' is not a number");
    Set(&base, k, v.get<double>());
  }
  return base;
}

}  // namespace magpend
