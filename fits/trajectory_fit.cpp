#include "fits/trajectory_fit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>

#include <ceres/ceres.h>

#include "core/analysis/differentiate.hpp"
#include "fits/profile.hpp"
#include "fits/shooting.hpp"

namespace magpend {

namespace {

using namespace fit_slot;  // NOLINT: the slots name the parameters
using shooting::CoefficientsFromSlots;
using shooting::Freedom;
using shooting::LogData;
using shooting::Shared;
using shooting::Shooting;
constexpr int kNumParams = kCount;
constexpr double kPi = std::numbers::pi;
constexpr double kChiSquare95 = 3.841458820694124;  // the χ² quantile of 1 degree at 0.95
constexpr double kExplainsRatio = 1.2;  // residual / noise above which the data are not explained
// The drive currents' uncertainty is propagated to first order: from the optimum, this many
// Levenberg–Marquardt steps with a coefficient moved (the first is nearly a Gauss–Newton step,
// the response a first-order propagation asks for). Full re-solves took 4–8 steps each and gave
// the same standard errors to 0.5 % on the AC runs.
constexpr int kDriveSteps = 2;
constexpr int kLongRunWindow = 100;  // samples of the Newey–West window of the profiles
double Get(const PendulumParameters& p, int slot) { return GetFitParameter(p, slot); }
void Set(PendulumParameters* p, int slot, double v) { SetFitParameter(p, slot, v); }
bool UsedBy(ModelKind m, int slot) { return FitParameterUsedBy(m, slot); }

// 1.4826 × the median absolute residual of the samples that count (a standard deviation for
// Gaussian residuals).
double RobustSpread(const std::vector<std::vector<double>>& r, const std::vector<LogData>& data) {
  std::vector<double> a;
  for (std::size_t l = 0; l < r.size(); ++l)
    for (std::size_t k = 0; k < r[l].size(); ++k)
      if (data[l].mask[k] > 0) a.push_back(std::abs(r[l][k]));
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

// x in (−π, π].
double WrapAngle(double x) {
  double w = std::remainder(x, 2 * kPi);
  if (w <= -kPi) w += 2 * kPi;
  return w;
}

// Least-squares fit of a DC term and the odd harmonics 1, 3, …, harmonics of the drive frequency
// to y(t): the currents of a sine run, with the amplifier's lag (and with more harmonics its
// symmetric clipping), from noisy samples. *rms receives the RMS of y minus the series; *modes
// (appended) each coefficient's standard error (rms · √((AᵀA)⁻¹)ₖₖ) times its basis function at
// the samples: how far the series is uncertain in each of its terms.
std::vector<double> FourierSmooth(const std::vector<double>& t, const std::vector<double>& y,
                                  double frequency_hz, int harmonics, double* rms,
                                  std::vector<std::vector<double>>* modes) {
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
  const Eigen::MatrixXd inv =
      (a.transpose() * a).inverse();  // a few columns, well conditioned over whole periods
  for (Eigen::Index col = 0; col < a.cols(); ++col) {
    const double se = *rms * std::sqrt(std::max(0.0, inv(col, col)));
    const Eigen::VectorXd m = se * a.col(col);
    modes->emplace_back(m.data(), m.data() + n);
  }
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
    d->i1 = FourierSmooth(d->t, d->i1, log.drive_frequency_hz, opt.current_harmonics, &rms1,
                          &d->current_modes_1);
    d->i2 = FourierSmooth(d->t, d->i2, log.drive_frequency_hz, opt.current_harmonics, &rms2,
                          &d->current_modes_2);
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
// *is_free holds the freed slots and *tied whether α₂ follows α₁.
std::string CheckRequest(ModelKind model, const PendulumParameters& start, std::size_t log_count,
                         const TrajectoryFitOptions& opt, std::vector<bool>* is_free, bool* tied) {
  std::string why;
  if (model != ModelKind::kCharges && model != ModelKind::kFitted)
    return "only models 1 and 2 can be fitted";
  if (!opt.IsValid(&why)) return "invalid fit options: " + why;
  if (model == ModelKind::kCharges && !start.HasSigma())
    return "model 1 needs a start value of sigma";
  if (!start.IsValid(&why)) return "invalid start parameters: " + why;
  if (log_count == 0) return "no log to fit";
  is_free->assign(kNumParams, false);
  *tied = false;
  for (const auto& f : opt.free) {
    if (IsTiedAlpha(f)) {
      *tied = true;
      (*is_free)[kAlpha1] = true;
      continue;
    }
    const int k = FitParameterIndex(f);
    if (!UsedBy(model, k))
      return std::string("parameter '") + FitParameters()[static_cast<std::size_t>(k)].name +
             "' is not part of model " + ModelName(model);
    (*is_free)[static_cast<std::size_t>(k)] = true;
  }
  return "";
}

// One log's fitted window: θ as counted (counts · 2π/N, whole revolutions removed), the model's
// currents (FillCurrents), the start velocities, the glitch mask and the offset's start. False,
// with *why, when the window is too short or the drive needs currents the log lacks.
bool PrepareLog(const EncoderLog& log, const TrajectoryFitOptions& opt, LogData* d,
                std::string* why) {
  const double q = 2 * kPi / log.counts_per_rev;
  d->source = log.source.string();
  std::size_t next_excluded = 0;
  for (std::size_t k = 0; k < log.t_s.size(); ++k) {
    while (next_excluded < log.excluded.size() && log.excluded[next_excluded] < k) ++next_excluded;
    if (log.t_s[k] < opt.from_s || log.t_s[k] > opt.to_s) continue;
    d->t.push_back(log.t_s[k]);
    d->theta.push_back(log.counts[k] * q);
    const bool has = k < log.i1_a.size() && k < log.i2_a.size();
    d->i1.push_back(has ? log.i1_a[k] : 0.0);
    d->i2.push_back(has ? log.i2_a[k] : 0.0);
    const bool excluded = next_excluded < log.excluded.size() && log.excluded[next_excluded] == k;
    d->mask.push_back(excluded ? 0.0 : 1.0);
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
  // Whole revolutions between the counter's zero and the data (the median sample).
  std::vector<double> sorted = d->theta;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  d->revolutions = std::lround(sorted[sorted.size() / 2] / (2 * kPi));
  for (double& th : d->theta) th -= 2 * kPi * static_cast<double>(d->revolutions);
  d->velocity =
      SavitzkyGolayDerivative(d->theta, 1.0 / log.sample_rate_hz, opt.velocity_half_window, 3);
  d->acceleration =
      SavitzkyGolayDerivative(d->velocity, 1.0 / log.sample_rate_hz, opt.velocity_half_window, 3);
  if (log.known_offset_rad) {
    d->offset_known = true;
    d->offset_start = *log.known_offset_rad - 2 * kPi * static_cast<double>(d->revolutions);
  }
  d->weight = d->mask;
  d->currents = how;
  return true;
}

// Every log's window (PrepareLog) and σ_θ (the option, or q/√12 of the first log's encoder) into
// *noise; notes on the currents and the glitches go to *warnings. False, with *why, at the first
// log that cannot be fitted.
bool PrepareLogs(const std::vector<EncoderLog>& logs, const TrajectoryFitOptions& opt,
                 std::vector<LogData>* data, double* noise, std::vector<std::string>* warnings,
                 std::string* why) {
  *noise = opt.theta_noise_rad;
  data->reserve(logs.size());  // the segments keep pointers to the elements
  for (const EncoderLog& log : logs) {
    const double q = 2 * kPi / log.counts_per_rev;
    if (*noise == 0.0) *noise = q / std::sqrt(12.0);
    LogData d;
    if (!PrepareLog(log, opt, &d, why)) return false;
    // Distortion the series misses (clipping) shows as a residual well above the channel noise.
    if (d.current_rms_a > 0.02)
      warnings->push_back(d.source + ": the logged currents deviate from their fitted series by " +
                          Fmt(d.current_rms_a * 1e3) +
                          " mA rms (clipping?): raise current_harmonics");
    const auto excluded = std::count(d.mask.begin(), d.mask.end(), 0.0);
    if (excluded > 0)
      warnings->push_back(d.source + ": " + std::to_string(excluded) +
                          " sample(s) of the window excluded as glitches (the reader's notes "
                          "name their lines)");
    data->push_back(std::move(d));
  }
  return true;
}

// The offset's start for a log whose offset is not known: the value that best lets the start
// model explain the measured acceleration, θ̈ ≈ a(θ_measured − offset, θ̇, i) with θ̇ and θ̈ from
// Savitzky–Golay derivatives (an equation error: no integration, so it can scan every offset in
// a revolution about the data's median, by 0.01 rad, then refine to 1e-4 rad). The L1 norm keeps
// the coil passages, which the derivatives smooth, from pulling it.
void StartOffsets(const Shared& sh, const std::vector<double>& x, int half_window,
                  std::vector<LogData>* data) {
  for (LogData& d : *data) {
    if (d.offset_known) continue;
    std::vector<std::size_t> use;
    const std::size_t m = static_cast<std::size_t>(half_window);
    for (std::size_t k = m; k + m < d.t.size(); k += 2)
      if (d.mask[k] > 0) use.push_back(k);
    const auto cost = [&](double offset) {
      double sum = 0;
      for (std::size_t k : use)
        sum +=
            std::abs(d.acceleration[k] - shooting::Acceleration(sh, x.data(), d.theta[k] - offset,
                                                                d.velocity[k], d.i1[k], d.i2[k]));
      return sum;
    };
    double best = 0.0, best_cost = std::numeric_limits<double>::infinity();
    for (double o = -kPi; o < kPi; o += 0.01) {
      const double c = cost(o);
      if (c < best_cost) best_cost = c, best = o;
    }
    double lo = best - 0.01, hi = best + 0.01;  // golden section on the bracket
    constexpr double kGolden = 0.6180339887498949;
    while (hi - lo > 1e-4) {
      const double a = hi - kGolden * (hi - lo), b = lo + kGolden * (hi - lo);
      if (cost(a) < cost(b))
        hi = b;
      else
        lo = a;
    }
    d.offset_start = 0.5 * (lo + hi);
  }
}

// The equation error of one sample: the measured acceleration against the model's at
// (θ_measured − offset, θ̇), scaled.
struct EquationErrorCost {
  const Shared* sh;
  double theta, velocity, acceleration, i1, i2, inv_scale;
  template <class T>
  bool operator()(const T* x, const T* offset, T* r) const {
    T P[kNumParams];
    for (int k = 0; k < kNumParams; ++k) P[k] = x[k] * sh->scale[k];
    const ModelCoefficients<T> m = CoefficientsFromSlots(P, sh->tied_alpha);
    r[0] = (T(acceleration) -
            eom::Acceleration(sh->model, m, T(theta - offset[0]), T(velocity), i1, i2)) *
           inv_scale;
    return true;
  }
};

// Joint equation-error estimates of the offsets and the free parameters (a Cauchy loss on the
// scaled accelerations), started from the scanned offsets and the start parameters: the offsets'
// start in the shooting fit (with the parameters at their start values, an offset scanned alone
// can be off by several mrad on a chaotic run, enough to lead the shooting fit astray). *x
// receives the parameters' estimates.
void EquationErrorStart(const Shared& sh, const Freedom& f, int half_window, int threads,
                        std::vector<double>* x, std::vector<LogData>* data) {
  ceres::Problem problem;
  std::vector<double> offsets;
  for (const LogData& d : *data) offsets.push_back(d.offset_start);
  problem.AddParameterBlock(x->data(), kNumParams);
  std::vector<int> fixed;
  for (int k = 0; k < kNumParams; ++k)
    if (!f.slot[static_cast<std::size_t>(k)]) fixed.push_back(k);
  if (static_cast<int>(fixed.size()) == kNumParams)
    problem.SetParameterBlockConstant(x->data());
  else if (!fixed.empty())
    problem.SetManifold(x->data(), new ceres::SubsetManifold(kNumParams, fixed));
  for (int k = 0; k < kNumParams; ++k)
    if (f.slot[static_cast<std::size_t>(k)]) {
      problem.SetParameterLowerBound(x->data(), k, sh.lower[k]);
      if (std::isfinite(sh.upper[k])) problem.SetParameterUpperBound(x->data(), k, sh.upper[k]);
    }
  for (std::size_t l = 0; l < data->size(); ++l) {
    const LogData& d = (*data)[l];
    problem.AddParameterBlock(&offsets[l], 1);
    if (!f.offset[l]) problem.SetParameterBlockConstant(&offsets[l]);
    // The residuals' scale: the spread of the measured accelerations' second differences.
    std::vector<double> a;
    for (std::size_t k = 1; k + 1 < d.t.size(); ++k)
      a.push_back(std::abs(d.acceleration[k + 1] - 2 * d.acceleration[k] + d.acceleration[k - 1]));
    std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(a.size() / 2), a.end());
    const double scale = std::max(1e-3, a.empty() ? 1.0 : a[a.size() / 2]);
    const auto m = static_cast<std::size_t>(half_window);
    for (std::size_t k = m; k + m < d.t.size(); k += 2) {
      if (d.mask[k] == 0) continue;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<EquationErrorCost, 1, kNumParams, 1>(
              new EquationErrorCost{&sh, d.theta[k], d.velocity[k], d.acceleration[k], d.i1[k],
                                    d.i2[k], 1.0 / scale}),
          new ceres::CauchyLoss(3.0), x->data(), &offsets[l]);
    }
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 50;
  so.num_threads = threads;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (!summary.IsSolutionUsable()) return;
  for (std::size_t l = 0; l < data->size(); ++l) (*data)[l].offset_start = offsets[l];
}

// The settings every segment shares (see shooting.hpp): scales |start| (1 where 0 or not
// finite) and bounds: α₁, α₂ in (0, π/2), the others within start ×/÷ bound_factor (a
// trust-region step that shrinks ε or σ tenfold makes the torque too sharp to integrate), ≥ 0
// when the start is 0.
Shared MakeShared(ModelKind model, const PendulumParameters& start, double noise,
                  const TrajectoryFitOptions& opt, bool tied) {
  Shared sh{};
  sh.model = model;
  sh.inv_sigma = 1.0 / noise;
  sh.substeps = opt.substeps;
  sh.tied_alpha = tied;
  sh.inv_c_theta = opt.continuity_weight / noise;
  sh.inv_c_velocity = opt.continuity_weight / (noise * 10.0);
  sh.autodiff = opt.jacobian == "autodiff";
  for (int k = 0; k < kNumParams; ++k) {
    const double v = Get(start, k);
    sh.scale[k] = v != 0.0 && std::isfinite(v) ? std::abs(v) : 1.0;
    const double x = std::isfinite(v) ? v / sh.scale[k] : 0.0;
    if (k == kAlpha1 || k == kAlpha2) {
      sh.lower[k] = 1e-6;
      sh.upper[k] = kPi / 2 / sh.scale[k];
    } else if (x > 0) {
      sh.lower[k] = x / opt.bound_factor;
      sh.upper[k] = x * opt.bound_factor;
    } else {
      sh.lower[k] = 0.0;
      sh.upper[k] = std::numeric_limits<double>::infinity();
    }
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

struct RobustSolution {
  ceres::Solver::Summary summary;  // of the last solve
  double initial_cost = 0.0;       // at the start of the first solve of the parameters
  double threshold = 0.0;          // the Huber threshold of the last weights, noise units
  int iterations = 0;              // over all solves
};

// Stage 0 solves the segments' start states and the free offsets alone, the parameters held at
// their start values (the velocities estimated from counts are too rough at the coil passages to
// start the full fit); then the full problem is solved, and re-solved robust_rounds times with
// Huber weights from the residuals of the previous solve (iteratively reweighted least squares),
// the threshold in units of their robust spread (1.4826 MAD, at least the noise): a model that
// misses the data everywhere is not made of outliers. Glitches keep weight 0. Stops early when a
// solve fails.
RobustSolution RobustSolve(const ceres::Solver::Options& so, const TrajectoryFitOptions& opt,
                           const Shared& sh, Shooting* shooting, std::vector<LogData>* data,
                           ceres::Problem* problem, double* rms_continuity) {
  RobustSolution out;
  ceres::Solver::Summary& summary = out.summary;
  out.threshold = opt.huber_scale;
  problem->SetParameterBlockConstant(shooting->x());
  for (std::size_t l = 0; l < data->size(); ++l)
    problem->SetParameterBlockConstant(shooting->offset(l));
  ceres::Solve(so, problem, &summary);
  out.iterations += static_cast<int>(summary.iterations.size());
  problem->SetParameterBlockVariable(shooting->x());
  for (std::size_t l = 0; l < data->size(); ++l)
    if (!(*data)[l].offset_known) problem->SetParameterBlockVariable(shooting->offset(l));
  for (int round = 0; round <= opt.robust_rounds; ++round) {
    ceres::Solve(so, problem, &summary);
    if (round == 0) out.initial_cost = summary.initial_cost;
    out.iterations += static_cast<int>(summary.iterations.size());
    if (summary.termination_type == ceres::FAILURE || !summary.IsSolutionUsable()) break;
    if (round == opt.robust_rounds) break;
    const auto r = shooting::EvaluateResiduals(sh, *shooting, rms_continuity, nullptr);
    out.threshold = opt.huber_scale * std::max(1.0, RobustSpread(r, *data));
    for (std::size_t l = 0; l < data->size(); ++l)
      for (std::size_t k = 0; k < r[l].size(); ++k) {
        const double a = std::abs(r[l][k]);
        (*data)[l].weight[k] =
            (*data)[l].mask[k] * (a <= out.threshold ? 1.0 : std::sqrt(out.threshold / a));
      }
  }
  return out;
}

// From the final residuals r (noise units; glitches left out) and res->cost: each trace's and the
// overall RMS, the residual-to-noise ratio (the RMS of the samples within the Huber threshold over
// the noise: outliers are counted apart), the lag-1 autocorrelation ρ and the AR(1) factor
// √((1+ρ)/(1−ρ)), the residual scale s = √(2 cost/(m − p)) for p free values and states, and
// notes on the samples beyond the Huber threshold and on a residual above the noise.
void ResidualStatistics(const std::vector<std::vector<double>>& r, const std::vector<LogData>& data,
                        double threshold, int free_values, TrajectoryFitResult* res) {
  const double noise = res->noise_rad;
  double ss = 0, num = 0, den = 0, ss_in = 0;
  int m = 0, outliers = 0, inliers = 0;
  for (std::size_t l = 0; l < r.size(); ++l) {
    double sl = 0;
    int ml = 0;
    for (std::size_t k = 0; k < r[l].size(); ++k) {
      if (data[l].mask[k] == 0) continue;
      const double v = r[l][k];
      sl += v * v;
      ++ml;
      if (std::abs(v) > threshold) {
        ++outliers;
      } else {
        ss_in += v * v;
        ++inliers;
      }
      den += v * v;
      if (k > 0 && data[l].mask[k - 1] > 0) num += v * r[l][k - 1];
    }
    ss += sl;
    m += ml;
    res->traces[l].rms_residual_rad = std::sqrt(sl / std::max(1, ml)) * noise;
  }
  res->rms_residual_rad = std::sqrt(ss / std::max(1, m)) * noise;
  res->residual_to_noise = std::sqrt(ss_in / std::max(1, inliers));
  res->residual_lag1_correlation = den > 0 ? std::clamp(num / den, 0.0, 0.99) : 0.0;
  const double rho = res->residual_lag1_correlation;
  res->interval_inflation = std::sqrt((1 + rho) / (1 - rho));
  const int p = free_values + 2 * res->segments;
  res->residual_scale = std::sqrt(2.0 * res->cost / std::max(1, m - p));
  if (outliers > 0)
    res->warnings.push_back(std::to_string(outliers) + " of " + std::to_string(m) +
                            " samples lie beyond " + Fmt(threshold) +
                            " noise units and were down-weighted (Huber)");
  res->explains_data = res->residual_to_noise <= kExplainsRatio;
  if (!res->explains_data)
    res->warnings.push_back(
        "the model does not explain the data to the noise level: the residual is " +
        Fmt(res->residual_to_noise * noise * 1e3) + " mrad rms (outliers apart), " +
        Fmt(res->residual_to_noise) + " times the encoder's noise (" + Fmt(noise * 1e3) +
        " mrad), so the intervals carry the mismatch only roughly. Try freeing more parameters "
        "(the coil angles alpha_1 and alpha_2, epsilon or b, the friction), the other model, "
        "shorter segments (segment_s), a window without clipping, and check the current channels "
        "and the log's glitches");
}

// One free value of the problem: a slot of x or a log's offset.
struct FreeValue {
  std::size_t index;  // into Shooting::blocks
  double scale;       // its own units per block unit
  int slot = -1;      // or -1 for an offset
  int log = -1;       // the offset's log, or -1
  std::string name;
};

std::vector<FreeValue> FreeValues(const Freedom& f, const Shared& sh,
                                  const std::vector<LogData>& data) {
  std::vector<FreeValue> out;
  for (int k = 0; k < kNumParams; ++k)
    if (f.slot[static_cast<std::size_t>(k)])
      out.push_back({static_cast<std::size_t>(k), sh.scale[k], k, -1,
                     FitParameters()[static_cast<std::size_t>(k)].name});
  for (std::size_t l = 0; l < data.size(); ++l)
    if (f.offset[l])
      out.push_back(
          {kNumParams + l, 1.0, -1, static_cast<int>(l),
           data.size() == 1 ? std::string("offset") : "offset[" + std::to_string(l) + "]"});
  return out;
}

// The covariance of the free values in block units from ceres::Covariance (SPARSE_QR), scaled by
// s² and the AR(1) factor of *res. False when the Jacobian is rank deficient.
bool FreeCovariance(const std::vector<FreeValue>& free, int threads, const TrajectoryFitResult& res,
                    Shooting* s, ceres::Problem* problem, Eigen::MatrixXd* cov) {
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::SPARSE_QR;
  co.num_threads = threads;
  co.apply_loss_function = false;
  ceres::Covariance covariance(co);
  std::vector<const double*> blocks = {s->x()};
  for (const FreeValue& v : free)
    if (v.log >= 0) blocks.push_back(s->offset(static_cast<std::size_t>(v.log)));
  std::vector<std::pair<const double*, const double*>> pairs;
  for (std::size_t a = 0; a < blocks.size(); ++a)
    for (std::size_t b = a; b < blocks.size(); ++b) pairs.emplace_back(blocks[a], blocks[b]);
  if (!covariance.Compute(pairs, problem)) return false;
  const auto block_of = [&](const FreeValue& v) {
    return v.log >= 0 ? static_cast<const double*>(s->offset(static_cast<std::size_t>(v.log)))
                      : static_cast<const double*>(s->x());
  };
  const auto size_of = [](const FreeValue& v) { return v.log >= 0 ? 1 : kNumParams; };
  const auto pos_of = [](const FreeValue& v) { return v.log >= 0 ? 0 : v.slot; };
  const double factor =
      res.residual_scale * res.residual_scale * res.interval_inflation * res.interval_inflation;
  const auto n = static_cast<Eigen::Index>(free.size());
  cov->resize(n, n);
  std::vector<double> c;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const FreeValue& a = free[static_cast<std::size_t>(i)];
      const FreeValue& b = free[static_cast<std::size_t>(j)];
      c.assign(static_cast<std::size_t>(size_of(a) * size_of(b)), 0.0);
      covariance.GetCovarianceBlock(block_of(a), block_of(b), c.data());
      (*cov)(i, j) = c[static_cast<std::size_t>(pos_of(a) * size_of(b) + pos_of(b))] * factor;
    }
  return true;
}

// The parameters of `model` (free ones with their linearised intervals), the offsets, the
// correlations (NaN without a covariance) and the warnings on bounds and correlations.
void ReportValues(ModelKind model, const PendulumParameters& start,
                  const std::vector<bool>& is_free, bool tied, const std::vector<FreeValue>& free,
                  const Eigen::MatrixXd& cov, bool have_cov, const Shooting& s,
                  const std::vector<LogData>& data, const Shared& sh, double bound_factor,
                  TrajectoryFitResult* res) {
  const auto position = [&](int slot, int log) -> Eigen::Index {
    for (std::size_t i = 0; i < free.size(); ++i)
      if ((slot >= 0 && free[i].slot == slot) || (log >= 0 && free[i].log == log))
        return static_cast<Eigen::Index>(i);
    return -1;
  };
  const auto linear = [&](FittedParameter* fp, Eigen::Index i, double scale) {
    if (i < 0 || !have_cov) return;
    fp->std_error = std::sqrt(std::max(0.0, cov(i, i))) * scale;
    fp->linear_lo = fp->value - 1.96 * fp->std_error;
    fp->linear_hi = fp->value + 1.96 * fp->std_error;
    fp->ci95_lo = fp->linear_lo;
    fp->ci95_hi = fp->linear_hi;
    fp->interval = "linearised";
  };
  for (int k = 0; k < kNumParams; ++k) {
    if (!UsedBy(model, k)) continue;
    const FitParameterInfo& info = FitParameters()[static_cast<std::size_t>(k)];
    const bool follows = tied && k == kAlpha2;
    FittedParameter fp;
    fp.name = info.name;
    fp.key = info.key;
    fp.symbol = info.symbol;
    fp.unit = info.unit;
    fp.free = is_free[static_cast<std::size_t>(k)];
    fp.start = Get(start, k);
    fp.value = follows ? s.x()[kAlpha1] * sh.scale[kAlpha1] : s.x()[k] * sh.scale[k];
    if (follows) fp.interval = "tied to alpha_1";
    if (fp.free && fp.start > 0 && k != kAlpha1 && k != kAlpha2 &&
        (fp.value <= fp.start / bound_factor * (1 + 1e-6) ||
         fp.value >= fp.start * bound_factor * (1 - 1e-6))) {
      res->warnings.push_back(std::string(info.name) + " ended at its bound (start ×/÷ " +
                              Fmt(bound_factor) + "): the fit did not find an interior optimum");
      res->at_bound.push_back(info.name);
    }
    if (fp.free) linear(&fp, position(k, -1), sh.scale[k]);
    res->parameters.push_back(fp);
  }
  for (std::size_t l = 0; l < data.size(); ++l) {
    FittedOffset o;
    o.source = data[l].source;
    o.revolutions = data[l].revolutions;
    const double raw = *s.offset(l);
    o.offset.name = "offset";
    o.offset.key = "angle_offset_rad";
    o.offset.symbol = "offset";
    o.offset.unit = "rad";
    o.offset.free = !data[l].offset_known;
    o.offset.start = data[l].offset_start;
    o.offset.value = WrapAngle(raw);
    if (o.offset.free) linear(&o.offset, position(-1, static_cast<int>(l)), 1.0);
    if (!o.offset.free) o.offset.interval = "known (fixed)";
    res->offsets.push_back(o);
  }
  const auto nf = static_cast<Eigen::Index>(free.size());
  res->correlation = Eigen::MatrixXd::Constant(nf, nf, std::nan(""));
  for (const FreeValue& v : free) res->free_names.push_back(v.name);
  if (!have_cov) return;
  for (Eigen::Index i = 0; i < nf; ++i)
    for (Eigen::Index j = 0; j < nf; ++j)
      res->correlation(i, j) = cov(i, j) / std::sqrt(cov(i, i) * cov(j, j));
  for (Eigen::Index i = 0; i < nf; ++i)
    for (Eigen::Index j = i + 1; j < nf; ++j) {
      const double c = res->correlation(i, j);
      if (std::abs(c) > 0.99) {
        res->identifiable = false;
        res->warnings.push_back(res->free_names[static_cast<std::size_t>(i)] + " and " +
                                res->free_names[static_cast<std::size_t>(j)] +
                                " are correlated at " + Fmt(c) +
                                ": the logs hardly tell them apart");
      }
    }
}

// The FittedParameter of free value v in *res.
FittedParameter* ReportedOf(const FreeValue& v, TrajectoryFitResult* res) {
  if (v.log >= 0) return &res->offsets[static_cast<std::size_t>(v.log)].offset;
  for (auto& p : res->parameters)
    if (p.name == FitParameters()[static_cast<std::size_t>(v.slot)].name) return &p;
  return nullptr;
}

// The profile-likelihood interval of every free value (see the header), replacing the linearised
// ones as the reported intervals.
void ProfileIntervals(const Shared& sh, const Freedom& freedom, const TrajectoryFitOptions& opt,
                      const std::vector<LogData>& data, const ceres::Solver::Options& so,
                      const std::vector<FreeValue>& free, const Eigen::MatrixXd& cov,
                      const Shooting& optimum, double final_cost, TrajectoryFitResult* res) {
  shooting::ProfileProblem p;
  p.sh = &sh;
  p.freedom = freedom;
  p.optimum = &optimum;
  p.options = so;
  p.options.max_num_iterations = std::min(opt.max_iterations, 50);
  // A bound is accepted where the rise is within 5 % of the threshold (at least χ² × s² ≈ 10²
  // here): a re-solve may stop once an iteration lowers 2·cost by less than 1e-7 of it (0.03 of
  // 3·10⁵ on the AC runs), where 1e-9 took 2–3 more iterations of 8–10 for the last 0.1.
  p.options.function_tolerance = 1e-7;
  p.cost = 2.0 * final_cost;
  for (const LogData& d : data) p.logs.push_back(&d);
  p.chi_square = kChiSquare95;
  p.window = kLongRunWindow;
  {
    double join = 0.0;
    p.residuals = shooting::EvaluateResiduals(sh, optimum, &join, nullptr);
    for (std::size_t l = 0; l < data.size(); ++l)
      for (std::size_t k = 0; k < p.residuals[l].size(); ++k)
        p.residuals[l][k] *= data[l].weight[k];
  }
  // The variance scale of the linearised intervals, s² × (1+ρ)/(1−ρ): the profile's threshold is
  // at least χ² times it, so that the two kinds differ where the cost is not quadratic (and
  // where the residuals' long-run variance along the profile is larger), not by a thinner noise
  // estimate.
  p.min_variance =
      res->residual_scale * res->residual_scale * res->interval_inflation * res->interval_inflation;
  p.covariance = cov;
  for (const FreeValue& v : free) {
    p.free_indices.push_back(v.index);
    p.lower.push_back(v.slot >= 0 ? sh.lower[v.slot] : -std::numeric_limits<double>::infinity());
    p.upper.push_back(v.slot >= 0 ? sh.upper[v.slot] : std::numeric_limits<double>::infinity());
  }
  double lowest = p.cost;
  for (std::size_t i = 0; i < free.size(); ++i) {
    FittedParameter* fp = ReportedOf(free[i], res);
    const shooting::ProfileInterval iv = shooting::Profile(p, i);
    res->profile_solves += iv.solves;
    fp->profile_solves = iv.solves;
    lowest = std::min(lowest, iv.lowest_cost);
    if (!iv.ok) {
      fp->interval = "linearised (the profile failed: " + iv.why + ")";
      continue;
    }
    // Offsets are reported modulo a revolution: the interval moves with the value.
    const double shift = free[i].log >= 0 ? fp->value - optimum.blocks[free[i].index] : 0.0;
    fp->ci95_lo = iv.lo * free[i].scale + shift;
    fp->ci95_hi = iv.hi * free[i].scale + shift;
    fp->open_lo = iv.open_lo;
    fp->open_hi = iv.open_hi;
    fp->interval = "profile";
    if (iv.open_lo || iv.open_hi) {
      res->identifiable = false;
      res->warnings.push_back(free[i].name + " is not bounded by the data " +
                              (iv.open_lo && iv.open_hi ? std::string("on either side")
                               : iv.open_lo             ? std::string("below")
                                                        : std::string("above")) +
                              " within its bounds (its profile stays below the 95 % rise): not "
                              "identifiable from these logs");
    }
  }
  if (lowest < p.cost - 0.5 * p.chi_square * p.min_variance)
    res->warnings.push_back("a profile re-solve reached a cost " + Fmt(0.5 * (p.cost - lowest)) +
                            " below the fit's end: the fit had not converged (raise "
                            "max_iterations); its intervals are approximate");
}

// The fit takes the currents' fitted series as exact, but their coefficients carry the channels'
// noise, and the torque's strength (a, σ), the coil angles and the offsets inherit it: on a long
// AC run that error was 2–3 times a's own standard error (a missed its interval in 6 of 10 runs
// with 2 mA of channel noise, and hit the truth with noiseless channels). Propagated to first
// order: from its optimum the fit takes kDriveSteps steps with each coefficient of each driven
// log's series moved by its standard error (FourierSmooth's modes), and the squared moves of every
// free value are added to both kinds of interval (each side, in quadrature); the interval method
// says so.
void PropagateDriveUncertainty(const Shared& sh, const Freedom& freedom,
                               const std::vector<LogData>& data, const ceres::Solver::Options& so,
                               const std::vector<FreeValue>& free, const Shooting& optimum,
                               TrajectoryFitResult* res) {
  std::vector<double> extra(free.size(), 0.0);
  int solves = 0;
  ceres::Solver::Options steps = so;
  steps.max_num_iterations = kDriveSteps;
  for (std::size_t l = 0; l < data.size(); ++l)
    for (int coil = 0; coil < 2; ++coil)
      for (const auto& mode : coil == 0 ? data[l].current_modes_1 : data[l].current_modes_2) {
        std::vector<LogData> moved = data;
        std::vector<double>& i = coil == 0 ? moved[l].i1 : moved[l].i2;
        for (std::size_t k = 0; k < i.size(); ++k) i[k] += mode[k];
        Shooting s = optimum;
        for (shooting::Segment& seg : s.segments)
          seg.data = &moved[static_cast<std::size_t>(seg.log)];
        ceres::Problem problem;
        shooting::BuildProblem(sh, freedom, &s, &problem);
        ceres::Solver::Summary summary;
        ceres::Solve(steps, &problem, &summary);
        ++solves;
        if (!summary.IsSolutionUsable()) continue;
        for (std::size_t j = 0; j < free.size(); ++j) {
          const double d =
              (s.blocks[free[j].index] - optimum.blocks[free[j].index]) * free[j].scale;
          extra[j] += d * d;
        }
      }
  if (solves == 0) return;
  for (std::size_t j = 0; j < free.size(); ++j) {
    FittedParameter* p = ReportedOf(free[j], res);
    if (p == nullptr) continue;
    const double e = 1.96 * std::sqrt(extra[j]);
    const auto widen = [&](double* lo, double* hi) {
      if (!std::isfinite(*lo) || !std::isfinite(*hi)) return;
      *lo = p->value - std::hypot(p->value - *lo, e);
      *hi = p->value + std::hypot(*hi - p->value, e);
    };
    widen(&p->linear_lo, &p->linear_hi);
    if (p->interval == "profile") {
      widen(&p->ci95_lo, &p->ci95_hi);
    } else {
      p->ci95_lo = p->linear_lo;
      p->ci95_hi = p->linear_hi;
    }
    if (std::isfinite(p->std_error)) p->std_error = std::hypot(p->std_error, std::sqrt(extra[j]));
  }
  res->interval_method += "; with the drive currents' uncertainty (their fitted series' " +
                          std::to_string(solves) +
                          " coefficients, from the current channels' noise) propagated";
}

// After a usable solve: traces and residual statistics, the fitted parameters and offsets,
// their covariance, intervals (linearised, then profile) and correlations (see the header).
void Summarise(ModelKind model, const PendulumParameters& start, const TrajectoryFitOptions& opt,
               const std::vector<bool>& is_free, bool tied, const Freedom& freedom,
               const Shared& sh, Shooting* s, const std::vector<LogData>& data,
               const ceres::Solver::Options& so, double threshold, ceres::Problem* problem,
               TrajectoryFitResult* res) {
  std::vector<std::vector<double>> model_theta;
  const auto r = shooting::EvaluateResiduals(sh, *s, &res->rms_continuity_rad, &model_theta);
  res->traces.assign(data.size(), {});
  for (std::size_t l = 0; l < data.size(); ++l) {
    FittedTrace& tr = res->traces[l];
    tr.source = data[l].source;
    tr.currents = data[l].currents;
    tr.t_s = data[l].t;
    tr.theta_model_rad = model_theta[l];
    for (double th : data[l].theta) tr.theta_data_rad.push_back(th - *s->offset(l));
  }
  const std::vector<FreeValue> free = FreeValues(freedom, sh, data);
  ResidualStatistics(r, data, threshold, static_cast<int>(free.size()), res);
  if (tied) s->x()[kAlpha2] = s->x()[kAlpha1] * sh.scale[kAlpha1] / sh.scale[kAlpha2];
  for (int k = 0; k < kNumParams; ++k) Set(&res->fitted, k, s->x()[k] * sh.scale[k]);
  if (!is_free[kEpsilon]) res->fitted.epsilon_override = start.epsilon_override;
  const double alpha_1 = s->x()[kAlpha1] * sh.scale[kAlpha1];
  const double alpha_2 = s->x()[kAlpha2] * sh.scale[kAlpha2];
  res->fitted.alpha_rad = 0.5 * (alpha_1 + alpha_2);
  if ((is_free[kAlpha1] || is_free[kAlpha2]) && !tied)
    res->warnings.push_back(
        "the models have one coil angle: a spec that takes this fit's "
        "parameters (from_fit) gets alpha = (alpha_1 + alpha_2)/2 = " +
        Fmt(res->fitted.alpha_rad) + " rad (alpha_1 - alpha_2 = " + Fmt(alpha_1 - alpha_2) +
        " rad)");

  Eigen::MatrixXd cov;  // block units
  const bool have_cov = FreeCovariance(free, so.num_threads, *res, s, problem, &cov);
  if (!have_cov) {
    res->identifiable = false;
    res->warnings.push_back(
        "the covariance could not be computed: the Jacobian is rank deficient, so the free "
        "parameters are not identifiable together from these logs (free fewer, e.g. fix J)");
  }
  ReportValues(model, start, is_free, tied, free, cov, have_cov, *s, data, sh, opt.bound_factor,
               res);
  res->interval_method = "linearised (covariance x s^2 x AR(1) factor, +-1.96 sigma)";
  const auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  if (have_cov && opt.intervals == "profile") {
    const auto t = std::chrono::steady_clock::now();
    ProfileIntervals(sh, freedom, opt, data, so, free, cov, *s, res->cost, res);
    res->seconds_profile = since(t);
    res->interval_method =
        "profile likelihood (rise of chi2_1(0.95) x the larger of s^2 x AR(1) factor and the "
        "long-run variance along the profile); linearised beside";
  }
  if (have_cov) {
    const auto t = std::chrono::steady_clock::now();
    PropagateDriveUncertainty(sh, freedom, data, so, free, *s, res);
    res->seconds_drive = since(t);
  }
  for (const FreeValue& v : free) {
    const FittedParameter* fp = ReportedOf(v, res);
    if (v.log < 0 && fp != nullptr && std::isfinite(fp->ci95_lo) &&
        0.5 * (fp->ci95_hi - fp->ci95_lo) > std::abs(fp->value)) {
      res->identifiable = false;
      res->warnings.push_back(v.name + " is not identifiable: its 95 % interval [" +
                              Fmt(fp->ci95_lo) + ", " + Fmt(fp->ci95_hi) +
                              "] is wider than its value (" + Fmt(fp->value) + ")");
    }
  }
  // A bound guessed from the start values (×/÷ bound_factor) must not decide a fit.
  res->ok = have_cov && res->at_bound.empty();
  if (have_cov && !res->at_bound.empty()) {
    std::string names;
    for (const std::string& n : res->at_bound) names += (names.empty() ? "" : ", ") + n;
    res->message = names + " ended at a bound set from the start values (start ×/÷ " +
                   Fmt(opt.bound_factor) +
                   "), not by physics: the bound, not the data, decided the "
                   "value; start nearer (--set, a spec's parameters) or hold it fixed";
  }
}

}  // namespace

double FitModelAcceleration(ModelKind model, const PendulumParameters& p, double theta,
                            double velocity, double i1, double i2) {
  Shared sh{};
  sh.model = model;
  double x[kNumParams];
  for (int k = 0; k < kNumParams; ++k) {
    sh.scale[k] = 1.0;
    x[k] = Get(p, k);
  }
  return shooting::Acceleration(sh, x, theta, velocity, i1, i2);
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
  bool tied = false;
  res.message = CheckRequest(model, start, logs.size(), opt, &is_free, &tied);
  if (!res.message.empty()) return res;
  std::vector<LogData> data;
  double noise = 0.0;
  if (!PrepareLogs(logs, opt, &data, &noise, &res.warnings, &res.message)) return res;
  res.noise_rad = noise;

  const Shared sh = MakeShared(model, start, noise, opt, tied);
  const std::vector<double> x0 = StartBlock(sh, start);
  StartOffsets(sh, x0, opt.velocity_half_window, &data);
  Freedom freedom{is_free, {}};
  for (const LogData& d : data) freedom.offset.push_back(!d.offset_known);
  {
    std::vector<double> x = x0;  // the parameters' estimates are not kept: only the offsets'
    EquationErrorStart(sh, freedom, opt.velocity_half_window,
                       shooting::SolverOptions(opt).num_threads, &x, &data);
  }
  Shooting s = shooting::CutSegments(data, opt.segment_s, x0);
  res.samples = s.samples;
  res.segments = static_cast<int>(s.segments.size());
  ceres::Problem problem;
  shooting::BuildProblem(sh, freedom, &s, &problem);

  const ceres::Solver::Options so = shooting::SolverOptions(opt);
  const RobustSolution solution =
      RobustSolve(so, opt, sh, &s, &data, &problem, &res.rms_continuity_rad);
  const ceres::Solver::Summary& summary = solution.summary;
  res.initial_cost = solution.initial_cost;
  res.iterations = solution.iterations;
  res.cost = summary.final_cost;
  res.converged = summary.termination_type == ceres::CONVERGENCE;
  res.message = summary.BriefReport();
  if (!summary.IsSolutionUsable()) {
    res.message = "the fit failed: " + summary.message;
    // Ceres says only that an evaluation failed: say where to look.
    if (summary.message.find("evaluation failed") != std::string::npos)
      res.message +=
          " (the model gave a non-finite θ̈ or Jacobian along a segment: a start "
          "value far from the data's pendulum, or a step of the solver into it; check "
          "the start values against `magpend identify` on a free decay, the logs' "
          "counts per revolution and their currents)";
    return res;
  }
  Summarise(model, start, opt, is_free, tied, freedom, sh, &s, data, so, solution.threshold,
            &problem, &res);
  if (!res.converged)
    res.warnings.push_back("Ceres stopped without convergence: " + summary.message);
  if (!res.ok)  // the solve ended, its covariance did not: say that, not Ceres' report
    res.message =
        "the covariance could not be computed: the Jacobian at the optimum is rank "
        "deficient, so the free parameters and offsets are not identifiable together "
        "from these logs (free fewer, or give the log's angle offset); Ceres: " +
        summary.BriefReport();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

nlohmann::json TrajectoryFitResult::ToJson() const {
  using nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  const auto entry = [&](const FittedParameter& p) {
    return json{{"key", p.key},
                {"symbol", p.symbol},
                {"unit", p.unit},
                {"free", p.free},
                {"start", p.start},
                {"value", p.value},
                {"std_error", num(p.std_error)},
                {"ci95", json::array({num(p.ci95_lo), num(p.ci95_hi)})},
                {"ci95_linearised", json::array({num(p.linear_lo), num(p.linear_hi)})},
                {"interval", p.interval},
                {"open", json::array({p.open_lo, p.open_hi})},
                {"profile_solves", p.profile_solves}};
  };
  json params = json::object(), values = json::object();
  for (const auto& p : parameters) {
    params[p.name] = entry(p);
    if (p.key != "alpha_1_rad" && p.key != "alpha_2_rad") values[p.key] = p.value;
  }
  values["alpha_rad"] = fitted.alpha_rad;
  json offsets_json = json::array();
  for (const auto& o : offsets) {
    json e = entry(o.offset);
    e["source"] = o.source;
    e["revolutions_removed"] = o.revolutions;
    offsets_json.push_back(e);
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
          {"offsets", offsets_json},
          {"free", free_names},
          {"correlation", corr},
          {"identifiable", identifiable},
          {"warnings", warnings},
          {"initial_cost", initial_cost},
          {"cost", cost},
          {"rms_residual_rad", rms_residual_rad},
          {"rms_continuity_rad", rms_continuity_rad},
          {"noise_rad", noise_rad},
          {"residual_to_noise", residual_to_noise},
          {"explains_data_to_noise", explains_data},
          {"residual_scale", residual_scale},
          {"residual_lag1_correlation", residual_lag1_correlation},
          {"interval_inflation", interval_inflation},
          {"interval_method", interval_method},
          {"profile_solves", profile_solves},
          {"samples", samples},
          {"segments", segments},
          {"iterations", iterations},
          {"seconds", seconds},
          {"seconds_profile", seconds_profile},
          {"seconds_drive_currents", seconds_drive},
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
            {"current_harmonics", options.current_harmonics},
            {"intervals", options.intervals}}}};
}

PendulumParameters ParametersFromFitJson(const nlohmann::json& fit, PendulumParameters base) {
  if (!fit.is_object() || !fit.contains("parameter_values") || !fit["parameter_values"].is_object())
    throw std::runtime_error("fit result has no object 'parameter_values'");
  for (const auto& [key, v] : fit["parameter_values"].items()) {
    if (!v.is_number()) throw std::runtime_error("fit result: '" + key + "' is not a number");
    if (key == "alpha_rad") {
      base.alpha_rad = v.get<double>();
      continue;
    }
    const int k = FitParameterIndex(key);
    if (k < 0) throw std::runtime_error("fit result: unknown parameter '" + key + "'");
    Set(&base, k, v.get<double>());
  }
  return base;
}

}  // namespace magpend
