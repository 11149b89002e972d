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

#include "core/analysis/differentiate.hpp"

namespace magpend {

namespace {

using namespace fit_slot;  // NOLINT: the slots name the parameters in the equation below
constexpr int kNumParams = kCount;
double Get(const PendulumParameters& p, int slot) { return GetFitParameter(p, slot); }
void Set(PendulumParameters* p, int slot, double v) { SetFitParameter(p, slot, v); }
bool UsedBy(ModelKind m, int slot) { return FitParameterUsedBy(m, slot); }

// The equation's coefficients from parameter values P[slot] (models 1 and 2: η, μ are unused).
template <class T>
ModelCoefficients<T> CoefficientsFromSlots(const T* P) {
  ModelCoefficients<T> m;
  m.j = P[kJ];
  m.beta = P[kBeta];
  m.c = P[kC];
  m.gamma = P[kGamma];
  m.mc = P[kMc];
  m.ms = P[kMs];
  m.vs = P[kVs];
  m.chi = P[kChi];
  m.alpha = P[kAlpha];
  m.sigma = P[kSigma];
  m.epsilon = P[kEpsilon];
  m.a = P[kA];
  m.b = P[kB];
  return m;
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
  ModelKind model;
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
  const ModelCoefficients<T> m = CoefficientsFromSlots(P);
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
      const T k1t = om, k1o = eom::Acceleration(sh.model, m, th, om, a1, a2);
      const T k2t = om + 0.5 * h * k1o,
              k2o = eom::Acceleration(sh.model, m, T(th + 0.5 * h * k1t), k2t, m1, m2);
      const T k3t = om + 0.5 * h * k2o,
              k3o = eom::Acceleration(sh.model, m, T(th + 0.5 * h * k2t), k3t, m1, m2);
      const T k4t = om + h * k3o,
              k4o = eom::Acceleration(sh.model, m, T(th + h * k3t), k4t, e1, e2);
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

// Why `model`, `start`, the options and the logs cannot be fitted, or "" when they can; then
// *is_free holds the freed slots.
std::string CheckRequest(ModelKind model, const PendulumParameters& start, std::size_t log_count,
                         const TrajectoryFitOptions& opt, std::vector<bool>* is_free) {
  std::string why;
  if (model != ModelKind::kCharges && model != ModelKind::kFitted)
    return "only models 1 and 2 can be fitted";
  if (!opt.IsValid(&why)) return "invalid fit options: " + why;
  if (model == ModelKind::kCharges && !start.HasSigma())
    return "model 1 needs a start value of sigma";
  if (!start.IsValid(&why)) return "invalid start parameters: " + why;
  if (log_count == 0) return "no log to fit";
  is_free->assign(kNumParams, false);
  for (const auto& f : opt.free) {
    const int k = FitParameterIndex(f);
    if (!UsedBy(model, k))
      return std::string("parameter '") + FitParameters()[static_cast<std::size_t>(k)].name +
             "' is not part of model " + ModelName(model);
    (*is_free)[static_cast<std::size_t>(k)] = true;
  }
  return "";
}

// One log's fitted window: θ at the centre of the counts' interval, the model's currents
// (FillCurrents) and the start velocities. False, with *why, when the window is too short or the
// drive needs currents the log lacks.
bool PrepareLog(const EncoderLog& log, const TrajectoryFitOptions& opt, LogData* d,
                std::string* why) {
  const double q = 2 * std::numbers::pi / log.counts_per_rev;
  d->source = log.source.string();
  for (std::size_t k = 0; k < log.t_s.size(); ++k) {
    if (log.t_s[k] < opt.from_s || log.t_s[k] > opt.to_s) continue;
    d->t.push_back(log.t_s[k]);
    d->theta.push_back((log.counts[k] + 0.5) * q);
    const bool has = k < log.i1_a.size() && k < log.i2_a.size();
    d->i1.push_back(has ? log.i1_a[k] : 0.0);
    d->i2.push_back(has ? log.i2_a[k] : 0.0);
  }
  const int need = 2 * opt.velocity_half_window + 1;
  if (static_cast<int>(d->t.size()) < std::max(need, 4)) {
    *why = d->source + ": only " + std::to_string(d->t.size()) + " samples in the fitted window [" +
           Fmt(opt.from_s) + ", " + Fmt(opt.to_s) + "] s; at least " +
           std::to_string(std::max(need, 4)) + " are needed";
    return false;
  }
  std::string how;
  if (!FillCurrents(log, opt, d, &how, why)) return false;
  d->velocity =
      SavitzkyGolayDerivative(d->theta, 1.0 / log.sample_rate_hz, opt.velocity_half_window, 3);
  d->weight.assign(d->t.size(), 1.0);
  d->currents = how;
  return true;
}

// Every log's window (PrepareLog) and σ_θ (the option, or q/√12 of the first log's encoder) into
// *noise; notes on the currents go to *warnings. False, with *why, at the first log that cannot be
// fitted.
bool PrepareLogs(const std::vector<EncoderLog>& logs, const TrajectoryFitOptions& opt,
                 std::vector<LogData>* data, double* noise, std::vector<std::string>* warnings,
                 std::string* why) {
  *noise = opt.theta_noise_rad;
  for (const EncoderLog& log : logs) {
    const double q = 2 * std::numbers::pi / log.counts_per_rev;
    if (*noise == 0.0) *noise = q / std::sqrt(12.0);
    LogData d;
    if (!PrepareLog(log, opt, &d, why)) return false;
    // Distortion the series misses (clipping) shows as a residual well above the channel noise.
    if (d.current_rms_a > 0.02)
      warnings->push_back(d.source + ": the logged currents deviate from their fitted series by " +
                          Fmt(d.current_rms_a * 1e3) +
                          " mA rms (clipping?): raise current_harmonics");
    data->push_back(std::move(d));
  }
  return true;
}

// The settings every segment shares: the model, the scale of each parameter (|start|, or 1 where
// the start is 0 or not finite), 1/σ_θ and the RK4 substeps.
Shared MakeShared(ModelKind model, const PendulumParameters& start, double noise, int substeps) {
  Shared sh{};
  sh.model = model;
  sh.inv_sigma = 1.0 / noise;
  sh.substeps = substeps;
  for (int k = 0; k < kNumParams; ++k) {
    const double v = Get(start, k);
    sh.scale[k] = v != 0.0 && std::isfinite(v) ? std::abs(v) : 1.0;
  }
  return sh;
}

// The parameter block at the start: start values over their scales (0 where not finite).
std::vector<double> StartBlock(const Shared& sh, const PendulumParameters& start) {
  std::vector<double> x(kNumParams);
  for (int k = 0; k < kNumParams; ++k) {
    const double v = Get(start, k);
    x[static_cast<std::size_t>(k)] = std::isfinite(v) ? v / sh.scale[k] : 0.0;
  }
  return x;
}

// The shooting segments of all logs and the parameter blocks: the model parameters x and each
// segment's start state (θ, θ̇). The blocks share one array, x first: ceres::Covariance orders its
// columns by the blocks' addresses, so this keeps the covariance's last bits independent of where
// the heap happens to place them.
struct Shooting {
  std::vector<Segment> segments;
  std::vector<int> log_of_segment;
  int samples = 0;             // data residuals over all segments
  std::vector<double> blocks;  // x (kNumParams), then (θ, θ̇) of segment 0, 1, …
  double* x() { return blocks.data(); }
  [[nodiscard]] const double* x() const { return blocks.data(); }
  double* state(std::size_t s) { return blocks.data() + kNumParams + 2 * s; }
  [[nodiscard]] const double* state(std::size_t s) const {
    return blocks.data() + kNumParams + 2 * s;
  }
};

// Cuts every log into segments of about segment_s (at least 2 samples; a short tail joins the
// last segment), started at the logged θ and the smoothed velocity; x0 is the parameter block.
Shooting CutSegments(const std::vector<LogData>& data, double segment_s,
                     const std::vector<double>& x0) {
  Shooting s;
  s.blocks = x0;
  for (std::size_t l = 0; l < data.size(); ++l) {
    const LogData& d = data[l];
    const int n = static_cast<int>(d.t.size());
    const double dt = (d.t.back() - d.t.front()) / (n - 1);
    const int len = std::max(2, static_cast<int>(std::lround(segment_s / dt)));
    for (int a = 0; a < n - 1; a += len) {
      int b = std::min(a + len, n - 1);
      if (n - 1 - b < len / 2) b = n - 1;  // no short tail segment
      s.segments.push_back({&d, a, b, b == n - 1});
      s.blocks.push_back(d.theta[static_cast<std::size_t>(a)]);
      s.blocks.push_back(d.velocity[static_cast<std::size_t>(a)]);
      s.log_of_segment.push_back(static_cast<int>(l));
      s.samples += b - a + (b == n - 1 ? 1 : 0);
      if (b == n - 1) break;
    }
  }
  return s;
}

// The parameter block x in the problem: the fixed slots held by a SubsetManifold; bounds α in
// (0, π/2), the others within a factor `bound_factor` of their start values (a trust-region step
// that shrinks ε or σ tenfold makes the torque too sharp to integrate).
void AddParameters(const Shared& sh, const std::vector<bool>& is_free, double bound_factor,
                   double* b, ceres::Problem* problem) {
  problem->AddParameterBlock(b, kNumParams);
  std::vector<int> fixed;
  for (int k = 0; k < kNumParams; ++k)
    if (!is_free[static_cast<std::size_t>(k)]) fixed.push_back(k);
  if (!fixed.empty()) problem->SetManifold(b, new ceres::SubsetManifold(kNumParams, fixed));
  for (int k = 0; k < kNumParams; ++k) {
    if (!is_free[static_cast<std::size_t>(k)]) continue;
    if (k == kAlpha) {
      problem->SetParameterLowerBound(b, k, 1e-6);
      problem->SetParameterUpperBound(b, k, std::numbers::pi / 2 / sh.scale[k]);
    } else if (b[k] > 0) {
      problem->SetParameterLowerBound(b, k, b[k] / bound_factor);
      problem->SetParameterUpperBound(b, k, b[k] * bound_factor);
    } else {
      problem->SetParameterLowerBound(b, k, 0.0);
    }
  }
}

// One residual block per segment: data and continuity with the next segment's start state
// (JoinedSegmentCost), or data alone for a log's last segment (FinalSegmentCost).
void AddSegments(const Shared& sh, const TrajectoryFitOptions& opt, double noise,
                 Shooting* shooting, ceres::Problem* problem) {
  const double inv_c_theta = opt.continuity_weight / noise;
  const double inv_c_velocity = opt.continuity_weight / (noise * 10.0);
  double* const x = shooting->x();
  for (std::size_t s = 0; s < shooting->segments.size(); ++s) {
    const Segment& seg = shooting->segments[s];
    const int n = seg.last - seg.first + (seg.final ? 1 : 0);
    if (seg.final) {
      problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<FinalSegmentCost, ceres::DYNAMIC, kNumParams, 2>(
              new FinalSegmentCost{&sh, seg}, n),
          nullptr, x, shooting->state(s));
    } else {
      problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<JoinedSegmentCost, ceres::DYNAMIC, kNumParams, 2, 2>(
              new JoinedSegmentCost{&sh, seg, inv_c_theta, inv_c_velocity}, n + 2),
          nullptr, x, shooting->state(s), shooting->state(s + 1));
    }
  }
}

ceres::Solver::Options SolverOptions(const TrajectoryFitOptions& opt) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = opt.max_iterations;
  so.num_threads = opt.threads > 0
                       ? opt.threads
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  so.function_tolerance = 1e-10;
  so.parameter_tolerance = 1e-10;
  so.logging_type = ceres::SILENT;
  return so;
}

// The residuals in noise units, unweighted (θ_model − θ at every sample), per log, from the
// current parameter blocks; *rms_continuity receives the RMS θ mismatch at the segment joins, and
// *traces, when given, the model over every log.
std::vector<std::vector<double>> EvaluateResiduals(const Shared& sh, const Shooting& shooting,
                                                   std::size_t logs, double noise,
                                                   double* rms_continuity,
                                                   std::vector<FittedTrace>* traces) {
  std::vector<std::vector<double>> r(logs);
  if (traces != nullptr) traces->assign(logs, {});
  double join = 0;
  int joins = 0;
  for (std::size_t s = 0; s < shooting.segments.size(); ++s) {
    const Segment& seg = shooting.segments[s];
    const LogData& d = *seg.data;
    const auto l = static_cast<std::size_t>(shooting.log_of_segment[s]);
    const int n = seg.last - seg.first + (seg.final ? 1 : 0);
    std::vector<double> rr(static_cast<std::size_t>(n)), end(2);
    IntegrateSegment(sh, seg, false, shooting.x(), shooting.state(s), rr.data(), end.data());
    r[l].insert(r[l].end(), rr.begin(), rr.end());
    if (!seg.final) {
      const double* next = shooting.state(s + 1);
      join += (end[0] - next[0]) * (end[0] - next[0]);
      ++joins;
    }
    if (traces != nullptr) {
      FittedTrace& tr = (*traces)[l];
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
  *rms_continuity = joins ? std::sqrt(join / joins) : 0.0;
  return r;
}

struct RobustSolution {
  ceres::Solver::Summary summary;  // of the last solve
  double initial_cost = 0.0;       // at the start of the first solve of the parameters
  double threshold = 0.0;          // the Huber threshold of the last weights, noise units
  int iterations = 0;              // over all solves
};

// Stage 0 solves the segments' start states alone, the parameters held at their start values
// (the velocities estimated from counts are too rough at the coil passages to start the full
// fit); then the full problem is solved, and re-solved robust_rounds times with Huber weights
// from the residuals of the previous solve (iteratively reweighted least squares), the threshold
// in units of their robust spread (1.4826 MAD, at least the noise): a model that misses the data
// everywhere is not made of outliers. Stops early when a solve fails.
RobustSolution RobustSolve(const ceres::Solver::Options& so, const TrajectoryFitOptions& opt,
                           const Shared& sh, Shooting* shooting, std::vector<LogData>* data,
                           double noise, ceres::Problem* problem, double* rms_continuity) {
  RobustSolution out;
  ceres::Solver::Summary& summary = out.summary;
  out.threshold = opt.huber_scale;
  problem->SetParameterBlockConstant(shooting->x());
  ceres::Solve(so, problem, &summary);
  out.iterations += static_cast<int>(summary.iterations.size());
  problem->SetParameterBlockVariable(shooting->x());
  for (int round = 0; round <= opt.robust_rounds; ++round) {
    ceres::Solve(so, problem, &summary);
    if (round == 0) out.initial_cost = summary.initial_cost;
    out.iterations += static_cast<int>(summary.iterations.size());
    if (summary.termination_type == ceres::FAILURE || !summary.IsSolutionUsable()) break;
    if (round == opt.robust_rounds) break;
    const auto r = EvaluateResiduals(sh, *shooting, data->size(), noise, rms_continuity, nullptr);
    out.threshold = opt.huber_scale * std::max(1.0, RobustSpread(r));
    for (std::size_t l = 0; l < data->size(); ++l)
      for (std::size_t k = 0; k < r[l].size(); ++k) {
        const double a = std::abs(r[l][k]);
        (*data)[l].weight[k] = a <= out.threshold ? 1.0 : std::sqrt(out.threshold / a);
      }
  }
  return out;
}

// From the final residuals r (noise units) and res->cost: each trace's and the overall RMS, the
// lag-1 autocorrelation ρ and the AR(1) factor √((1+ρ)/(1−ρ)) that widens the intervals
// (quantisation of slow motion and model mismatch make neighbouring residuals alike), the
// residual scale s = √(2 cost/(m − p)) for p free parameters and states, and a note on the samples
// beyond the Huber threshold.
void ResidualStatistics(const std::vector<std::vector<double>>& r, double threshold,
                        int free_parameters, TrajectoryFitResult* res) {
  const double noise = res->noise_rad;
  double ss = 0;
  int m = 0, outliers = 0;
  for (std::size_t l = 0; l < r.size(); ++l) {
    double sl = 0;
    for (double v : r[l]) {
      sl += v * v;
      if (std::abs(v) > threshold) ++outliers;
    }
    ss += sl;
    m += static_cast<int>(r[l].size());
    res->traces[l].rms_residual_rad = std::sqrt(sl / static_cast<double>(r[l].size())) * noise;
  }
  res->rms_residual_rad = std::sqrt(ss / m) * noise;
  double num = 0, den = 0;
  for (const auto& rl : r)
    for (std::size_t k = 0; k < rl.size(); ++k) {
      den += rl[k] * rl[k];
      if (k > 0) num += rl[k] * rl[k - 1];
    }
  res->residual_lag1_correlation = den > 0 ? std::clamp(num / den, 0.0, 0.99) : 0.0;
  const double rho = res->residual_lag1_correlation;
  res->interval_inflation = std::sqrt((1 + rho) / (1 - rho));
  const int p = free_parameters + 2 * res->segments;
  res->residual_scale = std::sqrt(2.0 * res->cost / std::max(1, m - p));
  if (outliers > 0)
    res->warnings.push_back(std::to_string(outliers) + " of " + std::to_string(m) +
                            " samples lie beyond " + Fmt(threshold) +
                            " noise units and were down-weighted (Huber)");
}

// The covariance of the free parameters (in free_slots order, in their own units) from
// ceres::Covariance (SPARSE_QR), scaled by s² and the AR(1) factor of *res. False when the
// Jacobian is rank deficient; *cov is then left as it was.
bool FreeCovariance(const Shared& sh, const std::vector<int>& free_slots, int threads,
                    const TrajectoryFitResult& res, double* x, ceres::Problem* problem,
                    Eigen::MatrixXd* cov) {
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::SPARSE_QR;
  co.num_threads = threads;
  co.apply_loss_function = false;
  ceres::Covariance covariance(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{x, x}};
  if (!covariance.Compute(blocks, problem)) return false;
  Eigen::Matrix<double, kNumParams, kNumParams, Eigen::RowMajor> c;
  covariance.GetCovarianceBlock(x, x, c.data());
  for (std::size_t i = 0; i < free_slots.size(); ++i)
    for (std::size_t j = 0; j < free_slots.size(); ++j)
      (*cov)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          c(free_slots[i], free_slots[j]) * sh.scale[free_slots[i]] * sh.scale[free_slots[j]] *
          res.residual_scale * res.residual_scale * res.interval_inflation * res.interval_inflation;
  return true;
}

// res->parameters: every parameter `model` uses, with start, value and (free ones, when the
// covariance exists) standard error and 95 % interval ±1.96 σ; warnings for a value at its bound
// and an interval wider than the value (not identifiable).
void ReportParameters(ModelKind model, const PendulumParameters& start,
                      const std::vector<bool>& is_free, const std::vector<int>& free_slots,
                      const Eigen::MatrixXd& cov, bool have_cov, double bound_factor,
                      TrajectoryFitResult* res) {
  for (int k = 0; k < kNumParams; ++k) {
    if (!UsedBy(model, k)) continue;
    const FitParameterInfo& info = FitParameters()[static_cast<std::size_t>(k)];
    FittedParameter fp{.name = info.name,
                       .key = info.key,
                       .symbol = info.symbol,
                       .unit = info.unit,
                       .free = is_free[static_cast<std::size_t>(k)],
                       .start = Get(start, k),
                       .value = Get(res->fitted, k)};
    if (fp.free && fp.start > 0 &&
        (fp.value <= fp.start / bound_factor * (1 + 1e-6) ||
         fp.value >= fp.start * bound_factor * (1 - 1e-6)))
      res->warnings.push_back(std::string(info.name) + " ended at its bound (start ×/÷ " +
                              Fmt(bound_factor) + "): the fit did not find an interior optimum");
    const auto it = std::find(free_slots.begin(), free_slots.end(), k);
    if (it != free_slots.end() && have_cov) {
      const auto i = static_cast<Eigen::Index>(it - free_slots.begin());
      fp.std_error = std::sqrt(std::max(0.0, cov(i, i)));
      fp.ci95_lo = fp.value - 1.96 * fp.std_error;
      fp.ci95_hi = fp.value + 1.96 * fp.std_error;
      if (1.96 * fp.std_error > std::abs(fp.value)) {
        res->identifiable = false;
        res->warnings.push_back(
            std::string(info.name) + " is not identifiable: its 95 % interval (±" +
            Fmt(1.96 * fp.std_error) + ") is wider than its value (" + Fmt(fp.value) + ")");
      }
    }
    res->parameters.push_back(fp);
  }
}

// res->free_names and res->correlation of the free parameters (NaN without a covariance), with a
// warning for every pair correlated above 0.99.
void ReportCorrelations(const std::vector<int>& free_slots, const Eigen::MatrixXd& cov,
                        bool have_cov, TrajectoryFitResult* res) {
  const auto nf = free_slots.size();
  res->correlation = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(nf),
                                               static_cast<Eigen::Index>(nf), std::nan(""));
  for (int k : free_slots)
    res->free_names.push_back(FitParameters()[static_cast<std::size_t>(k)].name);
  if (!have_cov) return;
  for (std::size_t i = 0; i < nf; ++i)
    for (std::size_t j = 0; j < nf; ++j) {
      const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
      res->correlation(a, b) = cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
    }
  for (std::size_t i = 0; i < nf; ++i)
    for (std::size_t j = i + 1; j < nf; ++j) {
      const double c = res->correlation(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      if (std::abs(c) > 0.99) {
        res->identifiable = false;
        res->warnings.push_back(res->free_names[i] + " and " + res->free_names[j] +
                                " are correlated at " + Fmt(c) +
                                ": the logs hardly tell them apart");
      }
    }
}

// After a usable solve: traces and residual statistics, the fitted parameters, their covariance,
// intervals and correlations (see the header).
void Summarise(ModelKind model, const PendulumParameters& start, const TrajectoryFitOptions& opt,
               const std::vector<bool>& is_free, const Shared& sh, Shooting* shooting,
               std::size_t logs, int threads, double threshold, ceres::Problem* problem,
               TrajectoryFitResult* res) {
  const auto r = EvaluateResiduals(sh, *shooting, logs, res->noise_rad, &res->rms_continuity_rad,
                                   &res->traces);
  ResidualStatistics(r, threshold,
                     static_cast<int>(std::count(is_free.begin(), is_free.end(), true)), res);
  for (int k = 0; k < kNumParams; ++k) Set(&res->fitted, k, shooting->x()[k] * sh.scale[k]);
  if (!is_free[kEpsilon]) res->fitted.epsilon_override = start.epsilon_override;

  std::vector<int> free_slots;
  for (int k = 0; k < kNumParams; ++k)
    if (is_free[static_cast<std::size_t>(k)]) free_slots.push_back(k);
  const auto nf = static_cast<Eigen::Index>(free_slots.size());
  Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(nf, nf, std::nan(""));
  const bool have_cov = FreeCovariance(sh, free_slots, threads, *res, shooting->x(), problem, &cov);
  if (!have_cov) {
    res->identifiable = false;
    res->warnings.push_back(
        "the covariance could not be computed: the Jacobian is rank deficient, so the free "
        "parameters are not identifiable together from these logs (free fewer, e.g. fix J)");
  }
  ReportParameters(model, start, is_free, free_slots, cov, have_cov, opt.bound_factor, res);
  ReportCorrelations(free_slots, cov, have_cov, res);
  res->ok = have_cov;
}

}  // namespace

double FitModelAcceleration(ModelKind model, const PendulumParameters& p, double theta,
                            double velocity, double i1, double i2) {
  double P[kNumParams];
  for (int k = 0; k < kNumParams; ++k) P[k] = Get(p, k);
  return eom::Acceleration(model, CoefficientsFromSlots(P), theta, velocity, i1, i2);
}

TrajectoryFitResult FitTrajectories(ModelKind model, const PendulumParameters& start,
                                    const std::vector<EncoderLog>& logs,
                                    const TrajectoryFitOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  TrajectoryFitResult res;
  res.model = model;
  res.options = opt;
  res.fitted = start;
  std::vector<bool> is_free;
  res.message = CheckRequest(model, start, logs.size(), opt, &is_free);
  if (!res.message.empty()) return res;
  std::vector<LogData> data;
  double noise = 0.0;
  if (!PrepareLogs(logs, opt, &data, &noise, &res.warnings, &res.message)) return res;
  res.noise_rad = noise;

  const Shared sh = MakeShared(model, start, noise, opt.substeps);
  Shooting shooting = CutSegments(data, opt.segment_s, StartBlock(sh, start));
  res.samples = shooting.samples;
  res.segments = static_cast<int>(shooting.segments.size());
  ceres::Problem::Options po;
  ceres::Problem problem(po);
  AddParameters(sh, is_free, opt.bound_factor, shooting.x(), &problem);
  AddSegments(sh, opt, noise, &shooting, &problem);

  const ceres::Solver::Options so = SolverOptions(opt);
  const RobustSolution solution =
      RobustSolve(so, opt, sh, &shooting, &data, noise, &problem, &res.rms_continuity_rad);
  const ceres::Solver::Summary& summary = solution.summary;
  res.initial_cost = solution.initial_cost;
  res.iterations = solution.iterations;
  res.cost = summary.final_cost;
  res.converged = summary.termination_type == ceres::CONVERGENCE;
  res.message = summary.BriefReport();
  if (!summary.IsSolutionUsable()) {
    res.message = "the fit failed: " + summary.message;
    return res;
  }
  Summarise(model, start, opt, is_free, sh, &shooting, data.size(), so.num_threads,
            solution.threshold, &problem, &res);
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
