// free_decay.cpp: IdentifyFreeDecay (free_decay.hpp): swing analysis, starts from the data, one
// single-shooting Ceres fit per friction law on doubling windows, noise, BIC and intervals.
#include "fits/free_decay.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <sstream>

#include <ceres/ceres.h>
#include <ceres/dynamic_autodiff_cost_function.h>
#include <Eigen/Dense>

#include "core/io/format.hpp"

namespace magpend {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.80665;  // m/s², for the equivalent simple pendulum's length

double Median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

// Least-squares slope of y against x.
double Slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  if (x.size() < 2) return 0.0;
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : 0.0;
}

// The swings of θ about `centre`: zero crossings (linear interpolation, with a hysteresis of
// `h` so that noise near the centre makes none) and the extreme between each two.
struct Swings {
  std::vector<double> crossing_t;
  std::vector<double> extreme_t, extreme_value;  // signed θ − centre
};

Swings FindSwings(const std::vector<double>& t, const std::vector<double>& theta, double centre,
                  double h, std::size_t end) {
  Swings s;
  int side = 0;  // +1 above centre + h, −1 below centre − h
  std::size_t last_non_positive = 0, last_non_negative = 0;
  double best = 0, best_t = 0;
  for (std::size_t k = 0; k < end; ++k) {
    const double x = theta[k] - centre;
    const int now = x > h ? 1 : (x < -h ? -1 : 0);
    if (now != 0 && now != side) {
      if (side != 0) {
        const std::size_t j = now > 0 ? last_non_positive : last_non_negative;
        const double x0 = theta[j] - centre, x1 = theta[j + 1] - centre;
        const double f = x1 != x0 ? -x0 / (x1 - x0) : 0.5;
        if (!s.crossing_t.empty()) {  // the extreme of the half-swing just closed
          s.extreme_t.push_back(best_t);
          s.extreme_value.push_back(best);
        }
        s.crossing_t.push_back(t[j] + std::clamp(f, 0.0, 1.0) * (t[j + 1] - t[j]));
      }
      side = now;
      best = 0;
    }
    if (x <= 0) last_non_positive = k;
    if (x >= 0) last_non_negative = k;
    if (std::abs(x) > std::abs(best) && (side == 0 || x * side > 0)) {
      best = x;
      best_t = t[k];
    }
  }
  return s;
}

// What the data of one log says before any fit.
struct LogData {
  std::vector<double> t, theta;
  std::vector<char> used;   // 0: excluded by the reader
  std::size_t fit_end = 0;  // samples [0, fit_end) are fitted
  double q = 0;             // resolution, rad
  FreeDecayLog info;
  double omega0 = 0;  // start
  double theta0 = 0, velocity0 = 0;
  double b = 0, c = 0, d = 0;  // envelope starts
  std::string problem;         // why this log cannot be identified
};

LogData Analyse(const EncoderLog& log) {
  LogData d;
  d.theta = log.ThetaRad();
  d.t = log.t_s;
  const std::size_t n = d.t.size();
  d.info.source = log.source.string();
  d.info.samples = n;
  d.used.assign(n, 1);
  for (std::size_t k : log.excluded)
    if (k < n) d.used[k] = 0;
  d.q = 2 * kPi / log.counts_per_rev;
  d.info.resolution_rad = d.q;
  if (n < 20) {
    d.problem = "has " + std::to_string(n) + " samples; a free decay needs several swings";
    return d;
  }
  const double t0 = d.t.front();
  for (double& x : d.t) x -= t0;
  d.info.duration_s = d.t.back();
  std::vector<double> dt;
  for (std::size_t k = 1; k < n; ++k) dt.push_back(d.t[k] - d.t[k - 1]);
  d.info.median_interval_s = Median(dt);

  double centre = Median(d.theta);
  double amax = 0;
  for (double x : d.theta) amax = std::max(amax, std::abs(x - centre));
  const double h = std::max({4 * d.q, 0.01 * amax});
  Swings s = FindSwings(d.t, d.theta, centre, h, n);
  // The centre from the extremes: (e₋ + 2e + e₊)/4 cancels a linear decay.
  std::vector<double> centres;
  for (std::size_t k = 1; k + 1 < s.extreme_value.size(); ++k)
    if (std::abs(s.extreme_value[k]) > 5 * h)
      centres.push_back(
          centre + (s.extreme_value[k - 1] + 2 * s.extreme_value[k] + s.extreme_value[k + 1]) / 4);
  if (!centres.empty()) {
    centre = Median(centres);
    s = FindSwings(d.t, d.theta, centre, h, n);
  }
  d.info.centre_rad = centre;
  if (s.crossing_t.size() < 5) {
    d.problem = "crosses its centre " + std::to_string(s.crossing_t.size()) +
                " time(s): a free decay needs several periods (at least 5 crossings)";
    return d;
  }
  // ω₀ from full periods, corrected for amplitude.
  std::vector<double> w, periods;
  for (std::size_t k = 0; k + 2 < s.crossing_t.size(); ++k) {
    const double period = s.crossing_t[k + 2] - s.crossing_t[k];
    const double a = 0.5 * (std::abs(s.extreme_value[k]) + std::abs(s.extreme_value[k + 1]));
    periods.push_back(period);
    if (a > 5 * h) w.push_back(2 * kPi * LargeAmplitudePeriodFactor(a) / period);
  }
  d.info.period_s = Median(periods);
  if (w.empty()) {
    d.problem = "has no swing well above its resolution";
    return d;
  }
  d.omega0 = Median(w);
  // The fitted window: up to half a period after the last swing (the rest after it tells
  // nothing of ω₀ or the friction, and a dry friction's sticking is not in the models).
  const double end_t = s.crossing_t.back() + 0.75 * kPi / d.omega0;
  d.fit_end =
      static_cast<std::size_t>(std::upper_bound(d.t.begin(), d.t.end(), end_t) - d.t.begin());
  d.info.fitted_samples = d.fit_end;
  for (std::size_t k = 0; k < s.extreme_value.size(); ++k) {
    d.info.peak_t_s.push_back(s.extreme_t[k]);
    d.info.peak_amplitude_rad.push_back(std::abs(s.extreme_value[k]));
  }
  d.info.amplitude_start_rad = d.info.peak_amplitude_rad.front();
  d.info.amplitude_end_rad = d.info.peak_amplitude_rad.back();
  // Envelope starts: ln A, A and 1/A against time.
  std::vector<double> et, ln_a, a, inv_a;
  for (std::size_t k = 0; k < s.extreme_value.size(); ++k) {
    const double x = std::abs(s.extreme_value[k]);
    if (x < 5 * h) continue;
    et.push_back(s.extreme_t[k]);
    ln_a.push_back(std::log(x));
    a.push_back(x);
    inv_a.push_back(1 / x);
  }
  d.b = std::max(-2 * Slope(et, ln_a), 0.0);
  d.c = std::max(-Slope(et, a) * kPi * d.omega0 / 2, 0.0);
  d.d = std::max(3 * kPi * Slope(et, inv_a) / (4 * d.omega0), 0.0);
  // The initial state: a quadratic through the samples of the first tenth of a period.
  const double span = 0.1 * 2 * kPi / d.omega0;
  Eigen::MatrixXd A;
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < n && d.t[k] <= span; ++k) idx.push_back(k);
  if (idx.size() < 3) idx = {0, 1, 2};
  A.resize(static_cast<Eigen::Index>(idx.size()), 3);
  Eigen::VectorXd y(static_cast<Eigen::Index>(idx.size()));
  for (std::size_t i = 0; i < idx.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    A(r, 0) = 1;
    A(r, 1) = d.t[idx[i]];
    A(r, 2) = d.t[idx[i]] * d.t[idx[i]];
    y(r) = d.theta[idx[i]] - centre;
  }
  const Eigen::Vector3d p = A.colPivHouseholderQr().solve(y);
  d.theta0 = p(0);
  d.velocity0 = p(1);
  return d;
}

struct Setup {
  const FrictionLaw* law;
  double epsilon;  // dry friction's smoothing, rad/s
};

// θ̈ of the law at (θ, v) from coefficient values x[term] (0 for terms the law lacks).
template <class T>
T Acceleration(const T* x, const T& theta, const T& v, double epsilon) {
  using std::abs;
  using std::exp;
  using std::sin;
  using std::tanh;
  T f = x[kViscousPerJ] * v + x[kQuadraticPerJ] * v * abs(v);
  const T dry = tanh(v / epsilon);
  const T ratio = v / x[kStribeckVelocity];
  f += (x[kCoulombPerJ] + (x[kStaticPerJ] - x[kCoulombPerJ]) * exp(-ratio * ratio)) * dry;
  return -x[kOmega0Squared] * sin(theta) - f;
}

// The model of one log at its samples [0, end): RK4 from (θ0, v0), `substeps` steps between
// samples; θ_measured = θ + offset.
template <class T>
void Simulate(const T* x, const T& theta0, const T& v0, const T& offset, const LogData& d,
              std::size_t end, int substeps, double epsilon, T* out) {
  T th = theta0, v = v0;
  for (std::size_t k = 0; k < end; ++k) {
    if (k > 0) {
      const double h = (d.t[k] - d.t[k - 1]) / substeps;
      for (int s = 0; s < substeps; ++s) {
        const T a1 = Acceleration(x, th, v, epsilon);
        const T v1 = v;
        const T a2 = Acceleration(x, T(th + 0.5 * h * v1), T(v + 0.5 * h * a1), epsilon);
        const T v2 = v + 0.5 * h * a1;
        const T a3 = Acceleration(x, T(th + 0.5 * h * v2), T(v + 0.5 * h * a2), epsilon);
        const T v3 = v + 0.5 * h * a2;
        const T a4 = Acceleration(x, T(th + h * v3), T(v + h * a3), epsilon);
        const T v4 = v + h * a3;
        th += h / 6 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
        v += h / 6 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
      }
    }
    out[k] = th + offset;
  }
}

// Without a static term the dry level is Mc at every speed (Ms = Mc: no Stribeck bump).
template <class T>
void TieStatic(const std::vector<int>& terms, T* x) {
  if (std::find(terms.begin(), terms.end(), kStaticPerJ) == terms.end())
    x[kStaticPerJ] = x[kCoulombPerJ];
}

// A value and, for a jet, every derivative finite.
inline bool AllFinite(double x) { return std::isfinite(x); }
template <class T, int N>
bool AllFinite(const ceres::Jet<T, N>& j) {
  return std::isfinite(j.a) && j.v.allFinite();
}

// Ceres residuals of one log: the law's coefficients (one block each), then (θ0, v0, offset).
struct LogCost {
  const LogData* d;
  std::vector<int> terms;     // block b < terms.size() is coefficient terms[b]
  std::vector<double> fixed;  // values of the terms not fitted
  std::size_t end;
  int substeps;
  double epsilon;
  template <class T>
  bool operator()(T const* const* p, T* r) const {
    T x[kFreeDecayTerms];
    for (int k = 0; k < kFreeDecayTerms; ++k) x[k] = T(fixed[static_cast<std::size_t>(k)]);
    for (std::size_t b = 0; b < terms.size(); ++b) x[terms[b]] = p[b][0];
    TieStatic(terms, x);
    const T* s = p[terms.size()];
    std::vector<T> model(end);
    Simulate(x, s[0], s[1], s[2], *d, end, substeps, epsilon, model.data());
    // A trial step that makes the trajectory blow up (a Stribeck law far from the data, say) is
    // an evaluation that failed: Ceres rejects the step and shrinks its region, where a NaN
    // residual would be reported at length on stderr.
    for (std::size_t k = 0; k < end; ++k) {
      if (!AllFinite(model[k])) return false;
      r[k] = d->used[k] ? T(model[k] - d->theta[k]) : T(0.0);
    }
    return true;
  }
};

struct TermInfo {
  const char* key;
  const char* symbol;
  const char* unit;
  const char* name;  // in words
};
const TermInfo kTerms[kFreeDecayTerms] = {
    {"omega0_sq_per_s2", "ω₀²", "s⁻²", "ω₀² = γ/J"},
    {"viscous_per_s", "β/J", "s⁻¹", "viscous friction β/J"},
    {"coulomb_per_s2", "Mc/J", "s⁻²", "dry (Coulomb) friction Mc/J"},
    {"quadratic_per_rad", "d/J", "rad⁻¹", "quadratic (air) drag d/J"},
    {"static_per_s2", "Ms/J", "s⁻²", "static (Stribeck) friction Ms/J"},
    {"stribeck_velocity_rad_s", "vs", "rad/s", "Stribeck velocity vs"},
};

double Lag1Correlation(const std::vector<double>& r) {
  double num = 0, den = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    den += r[k] * r[k];
    if (k > 0) num += r[k] * r[k - 1];
  }
  return den > 0 ? std::clamp(num / den, 0.0, 0.99) : 0.0;
}

// The covariance of every fitted value at the optimum, (JᵀJ)⁻¹ from Ceres' Jacobian over
// `blocks` (in their order); false when a singular value is below 1e-10 of the largest after each
// column is scaled to unit length: a direction the data do not see.
bool Covariance(ceres::Problem* problem, const std::vector<double*>& blocks, Eigen::MatrixXd* cov) {
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = blocks;
  ceres::CRSMatrix crs;
  if (!problem->Evaluate(eo, nullptr, nullptr, nullptr, &crs)) return false;
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int i = crs.rows[static_cast<std::size_t>(r)];
         i < crs.rows[static_cast<std::size_t>(r) + 1]; ++i)
      jac(r, crs.cols[static_cast<std::size_t>(i)]) = crs.values[static_cast<std::size_t>(i)];
  const Eigen::VectorXd norm = jac.colwise().norm();
  if (norm.size() == 0 || !(norm.minCoeff() > 0)) return false;
  for (Eigen::Index c = 0; c < norm.size(); ++c) jac.col(c) /= norm(c);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac, Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  if (!(sv(sv.size() - 1) > 1e-10 * sv(0))) return false;
  const Eigen::MatrixXd v = svd.matrixV();
  const Eigen::VectorXd inv = sv.array().square().inverse().matrix();
  *cov = norm.asDiagonal().inverse() * (v * inv.asDiagonal() * v.transpose()) *
         norm.asDiagonal().inverse();
  return true;
}

// `w2` and `amax`: the logs' mean ω₀² start and their largest first amplitude.
FreeDecayFit FitLaw(const FrictionLaw& law, const std::vector<LogData>& data, double w2,
                    double amax, double epsilon, int substeps, const FreeDecayOptions& opt) {
  FreeDecayFit fit;
  fit.law = law.name;
  fit.formula = law.formula;
  std::vector<int> terms = {kOmega0Squared};
  terms.insert(terms.end(), law.terms.begin(), law.terms.end());
  const auto uses = [&](int t) { return std::find(terms.begin(), terms.end(), t) != terms.end(); };
  // Starts from the first log's envelope (the logs are one pendulum), shared between the terms
  // that explain the same decay.
  const LogData& d0 = data.front();
  const int dissipative = static_cast<int>(uses(kViscousPerJ)) +
                          static_cast<int>(uses(kCoulombPerJ)) +
                          static_cast<int>(uses(kQuadraticPerJ));
  const double share = 1.0 / std::max(1, dissipative);
  const double omega0 = std::sqrt(w2);
  std::vector<double> value(kFreeDecayTerms, 0.0), lower(kFreeDecayTerms, 0.0),
      upper(kFreeDecayTerms, std::numeric_limits<double>::infinity());
  value[kOmega0Squared] = w2;
  lower[kOmega0Squared] = w2 / 4;
  upper[kOmega0Squared] = w2 * 4;
  const double floor_b = 1e-4 * omega0, floor_c = 1e-4 * w2 * amax;
  value[kViscousPerJ] = std::max(d0.b * share, floor_b);
  value[kCoulombPerJ] = std::max(d0.c * share, floor_c);
  value[kQuadraticPerJ] = std::max(d0.d * share, 1e-4 / std::max(amax, 1e-3));
  value[kStaticPerJ] = 2 * value[kCoulombPerJ];
  lower[kStribeckVelocity] = 2 * epsilon;
  upper[kStribeckVelocity] = omega0 * amax;
  value[kStribeckVelocity] = std::clamp(0.2 * omega0 * d0.info.amplitude_end_rad + 4 * epsilon,
                                        2.5 * epsilon, omega0 * amax);
  std::vector<double> fixed(kFreeDecayTerms, 0.0);
  fixed[kStribeckVelocity] = 1.0;  // any: without a static term Ms = Mc, and exp(·) multiplies 0

  std::vector<std::array<double, 3>> states(data.size());
  for (std::size_t l = 0; l < data.size(); ++l)
    states[l] = {data[l].theta0, data[l].velocity0, data[l].info.centre_rad};
  std::vector<double> x(terms.size());
  for (std::size_t b = 0; b < terms.size(); ++b) x[b] = value[static_cast<std::size_t>(terms[b])];

  double longest = 0;
  for (const LogData& d : data) longest = std::max(longest, d.t[d.fit_end - 1]);
  const double period = 2 * kPi / omega0;
  std::vector<double> windows;
  for (double w = 4 * period; w < longest; w *= 2) windows.push_back(w);
  windows.push_back(longest);
  ceres::Solver::Summary summary;
  std::unique_ptr<ceres::Problem> problem;
  bool unevaluable = false;
  for (double window : windows) {
    problem = std::make_unique<ceres::Problem>();
    for (std::size_t l = 0; l < data.size(); ++l) {
      const LogData& d = data[l];
      const auto end = static_cast<std::size_t>(
          std::upper_bound(d.t.begin(), d.t.begin() + static_cast<std::ptrdiff_t>(d.fit_end),
                           window) -
          d.t.begin());
      auto* cost = new LogCost{&d, terms, fixed, end, substeps, epsilon};
      auto* f = new ceres::DynamicAutoDiffCostFunction<LogCost, 10>(cost);
      std::vector<double*> blocks;
      for (std::size_t b = 0; b < terms.size(); ++b) {
        f->AddParameterBlock(1);
        blocks.push_back(&x[b]);
      }
      f->AddParameterBlock(3);
      blocks.push_back(states[l].data());
      f->SetNumResiduals(static_cast<int>(end));
      problem->AddResidualBlock(f, nullptr, blocks);
    }
    for (std::size_t b = 0; b < terms.size(); ++b) {
      const auto t = static_cast<std::size_t>(terms[b]);
      problem->SetParameterLowerBound(&x[b], 0, lower[t]);
      if (std::isfinite(upper[t])) problem->SetParameterUpperBound(&x[b], 0, upper[t]);
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = opt.max_iterations;
    so.logging_type = ceres::SILENT;
    so.function_tolerance = 1e-10;
    so.parameter_tolerance = 1e-10;
    // The longer window from the shorter one's solution: a law that cannot be evaluated there
    // (its trajectory or derivatives blow up) has failed, said here rather than by Ceres' log.
    ceres::CRSMatrix start_jacobian;
    if (!problem->Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr,
                           &start_jacobian)) {
      unevaluable = true;
      break;
    }
    ceres::Solve(so, problem.get(), &summary);
    fit.iterations += static_cast<int>(summary.iterations.size());
    if (!summary.IsSolutionUsable()) break;
  }
  fit.converged =
      !unevaluable && summary.IsSolutionUsable() && summary.termination_type == ceres::CONVERGENCE;
  if (unevaluable)
    fit.problems.push_back(
        "the law's trajectory cannot be evaluated over the longer window from "
        "the shorter one's solution (it blows up): the law does not fit");
  else if (!fit.converged)
    fit.problems.push_back("the solver did not converge (" + summary.message + ")");

  // Residuals, the trajectory over each whole log, the envelope.
  std::vector<double> all(kFreeDecayTerms);
  for (int k = 0; k < kFreeDecayTerms; ++k)
    all[static_cast<std::size_t>(k)] = fixed[static_cast<std::size_t>(k)];
  for (std::size_t b = 0; b < terms.size(); ++b) all[static_cast<std::size_t>(terms[b])] = x[b];
  TieStatic(terms, all.data());
  std::vector<double> residual;
  std::size_t n = 0;
  for (std::size_t l = 0; l < data.size(); ++l) {
    const LogData& d = data[l];
    std::vector<double> model(d.t.size());
    Simulate(all.data(), states[l][0], states[l][1], states[l][2], d, d.t.size(), substeps, epsilon,
             model.data());
    for (std::size_t k = 0; k < d.fit_end; ++k)
      if (d.used[k]) {
        residual.push_back(model[k] - d.theta[k]);
        ++n;
      }
    const double h = std::max(4 * d.q, 0.01 * d.info.amplitude_start_rad);
    const Swings s = FindSwings(d.t, model, states[l][2], h, d.fit_end);
    fit.peak_t_s.push_back(s.extreme_t);
    std::vector<double> amp;
    for (double e : s.extreme_value) amp.push_back(std::abs(e));
    fit.peak_amplitude_rad.push_back(amp);
    fit.theta_model_rad.push_back(std::move(model));
    fit.offset_rad.push_back(states[l][2]);
    fit.theta0_rad.push_back(states[l][0]);
    fit.velocity0_rad_s.push_back(states[l][1]);
  }
  fit.rss = 0;
  for (double r : residual) fit.rss += r * r;
  fit.rms_residual_rad = std::sqrt(fit.rss / static_cast<double>(std::max<std::size_t>(n, 1)));
  fit.k = static_cast<int>(terms.size() + 3 * data.size());
  const double nn = static_cast<double>(n);
  const double ln = nn * std::log(std::max(fit.rss, 1e-300) / nn);
  fit.bic = ln + fit.k * std::log(nn);
  fit.aic = ln + 2.0 * fit.k;

  // Intervals.
  const double rho = Lag1Correlation(residual);
  const double scale = fit.rss / std::max(1.0, nn - fit.k) * (1 + rho) / (1 - rho);
  std::vector<double*> blocks;
  for (std::size_t b = 0; b < terms.size(); ++b) blocks.push_back(&x[b]);
  for (auto& st : states) blocks.push_back(st.data());
  Eigen::MatrixXd cov;
  const bool have_cov = fit.converged && Covariance(problem.get(), blocks, &cov);
  if (fit.converged && !have_cov)
    fit.problems.push_back(
        "no intervals: the Jacobian is rank deficient (the law's terms are not "
        "told apart by this data)");
  fit.parameters.clear();
  for (std::size_t b = 0; b < terms.size(); ++b) {
    const auto t = static_cast<std::size_t>(terms[b]);
    FreeDecayValue v;
    v.key = kTerms[t].key;
    v.symbol = kTerms[t].symbol;
    v.unit = kTerms[t].unit;
    v.value = x[b];
    v.start = value[t];
    v.lower = lower[t];
    v.upper = upper[t];
    v.physical_lower = t != kOmega0Squared && t != kStribeckVelocity;
    if (have_cov) {
      const double c = cov(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(b));
      const double half = 1.96 * std::sqrt(std::max(c, 0.0) * scale);
      v.ci95_lo = v.value - half;
      v.ci95_hi = v.value + half;
      if (v.physical_lower) v.ci95_lo = std::max(v.ci95_lo, 0.0);
    }
    const double tol = 1e-6;
    const bool at_lower =
        v.value <= v.lower + tol * std::max(std::abs(v.lower), 1e-12 + 1e-6 * v.start);
    const bool at_upper = std::isfinite(v.upper) && v.value >= v.upper * (1 - tol);
    v.at_zero = v.physical_lower && at_lower;
    v.at_bound = (at_lower && !v.physical_lower) || at_upper;
    if (v.at_bound)
      fit.problems.push_back(std::string(kTerms[t].name) + " ended at its bound " +
                             FormatNumber(at_upper ? v.upper : v.lower, 4) + " " + v.unit +
                             ", which is a guess from the data, not physics");
    fit.parameters.push_back(v);
  }
  fit.ok = fit.converged && have_cov && fit.problems.empty();
  return fit;
}

std::string Num(double v, int digits = 4) { return FormatNumber(v, digits); }

// The noise: the resolution's quantisation, and the high-frequency part of the residual of the
// converged law with the least RSS (the most flexible one that worked), or the given σ.
void EstimateNoise(const std::vector<LogData>& data, double q, const FreeDecayOptions& options,
                   FreeDecayResult* res) {
  res->quantisation_rad = q / std::sqrt(12.0);
  int reference = -1;
  for (std::size_t i = 0; i < res->laws.size(); ++i)
    if (res->laws[i].converged &&
        (reference < 0 || res->laws[i].rss < res->laws[static_cast<std::size_t>(reference)].rss))
      reference = static_cast<int>(i);
  if (reference >= 0) {
    const FreeDecayFit& f = res->laws[static_cast<std::size_t>(reference)];
    double s = 0;
    std::size_t m = 0;
    for (std::size_t l = 0; l < data.size(); ++l) {
      const LogData& d = data[l];
      for (std::size_t k = 1; k < d.fit_end; ++k) {
        if (!d.used[k] || !d.used[k - 1]) continue;
        const double r1 = f.theta_model_rad[l][k] - d.theta[k];
        const double r0 = f.theta_model_rad[l][k - 1] - d.theta[k - 1];
        s += (r1 - r0) * (r1 - r0);
        ++m;
      }
    }
    res->high_frequency_rad = m > 0 ? std::sqrt(s / (2.0 * static_cast<double>(m))) : 0.0;
  }
  if (options.noise_rad > 0) {
    res->noise_rad = options.noise_rad;
    res->noise_source = "given";
  } else if (res->high_frequency_rad > res->quantisation_rad) {
    res->noise_rad = res->high_frequency_rad;
    res->noise_source = "the residual's high-frequency part, which exceeds the resolution's q/√12";
  } else {
    res->noise_rad = res->quantisation_rad;
    res->noise_source = "the resolution's q/√12; the residual's high-frequency part is below it";
  }
}

// What the data determine and what they cannot, in sentences, for the chosen law.
void Explain(const FreeDecayOptions& options, FreeDecayResult* res) {
  const FreeDecayFit& best = res->laws[static_cast<std::size_t>(res->chosen)];
  const FreeDecayValue& w = best.parameters.front();
  const double t0 = 2 * kPi / std::sqrt(w.value);
  res->determined.push_back("ω₀² = γ/J = " + Num(w.value, 6) + " s⁻² (95 %: " + Num(w.ci95_lo, 6) +
                            " to " + Num(w.ci95_hi, 6) + "): a small swing's period of " +
                            Num(t0, 5) + " s, that of a simple pendulum " +
                            Num(kGravity / w.value, 4) + " m long.");
  std::string law =
      "The friction is best described as " + best.law + " (f = " + best.formula + ", BIC)";
  if (res->runner_up >= 0) {
    const FreeDecayFit& ru = res->laws[static_cast<std::size_t>(res->runner_up)];
    law += "; the runner-up, " + ru.law + ", has a BIC higher by " + Num(res->delta_bic, 3) +
           (res->delta_bic > 10 ? " (strong evidence for the choice)"
                                : (res->delta_bic > 2 ? " (positive evidence)"
                                                      : " (the data barely tell them apart)"));
  }
  res->determined.push_back(law + ".");
  for (std::size_t i = 1; i < best.parameters.size(); ++i) {
    const FreeDecayValue& v = best.parameters[i];
    if (v.at_zero)
      res->undetermined.push_back(v.symbol +
                                  " is at 0, its physical bound: this law's term adds "
                                  "nothing the data show.");
  }
  if (options.inertia_kg_m2 > 0) {
    const double j = options.inertia_kg_m2;
    std::string s = "With J = " + Num(j, 5) + " kg m² (given): γ = " + Num(w.value * j, 5) + " N m";
    for (std::size_t i = 1; i < best.parameters.size(); ++i) {
      const FreeDecayValue& v = best.parameters[i];
      if (v.key == "stribeck_velocity_rad_s") continue;
      s += ", " + v.symbol.substr(0, v.symbol.find('/')) + " = " + Num(v.value * j, 4) + " " +
           (v.key == "viscous_per_s" ? "N m s/rad"
                                     : (v.key == "quadratic_per_rad" ? "N m s²/rad²" : "N m"));
    }
    res->determined.push_back(s + ".");
  } else {
    res->undetermined.push_back(
        "J itself, and with it γ, β and the friction torques in N m: a free decay fixes only "
        "their ratios to J (give the inertia, --inertia, to have them in N m).");
  }
  res->undetermined.push_back(
      "The coils' torque law and angles: no current flows in a free decay (fit a driven log with "
      "`magpend fit`, holding ω₀² and the friction found here).");
}

}  // namespace

double LargeAmplitudePeriodFactor(double amplitude_rad) {
  double a = 1.0, g = std::cos(std::min(std::abs(amplitude_rad), 3.1) / 2);
  for (int k = 0; k < 30 && std::abs(a - g) > 1e-15 * a; ++k) {
    const double m = 0.5 * (a + g);
    g = std::sqrt(a * g);
    a = m;
  }
  return 1.0 / a;
}

const std::vector<FrictionLaw>& FrictionLaws() {
  static const std::vector<FrictionLaw> laws = {
      {"viscous", {kViscousPerJ}, "b v"},
      {"coulomb", {kCoulombPerJ}, "c tanh(v/ε)"},
      {"quadratic", {kQuadraticPerJ}, "d v|v|"},
      {"viscous+coulomb", {kViscousPerJ, kCoulombPerJ}, "b v + c tanh(v/ε)"},
      {"viscous+quadratic", {kViscousPerJ, kQuadraticPerJ}, "b v + d v|v|"},
      {"viscous+coulomb+stribeck",
       {kViscousPerJ, kCoulombPerJ, kStaticPerJ, kStribeckVelocity},
       "b v + [c + (s − c) exp(−(v/vs)²)] tanh(v/ε)"},
  };
  return laws;
}

const FrictionLaw* FindFrictionLaw(const std::string& name) {
  for (const FrictionLaw& l : FrictionLaws())
    if (l.name == name) return &l;
  return nullptr;
}

bool FreeDecayOptions::IsValid(std::string* why) const {
  for (const std::string& l : laws)
    if (FindFrictionLaw(l) == nullptr) {
      std::string names;
      for (const FrictionLaw& f : FrictionLaws()) names += (names.empty() ? "" : ", ") + f.name;
      *why = "unknown friction law '" + l + "' (one of " + names + ")";
      return false;
    }
  if (!(inertia_kg_m2 >= 0) || !std::isfinite(inertia_kg_m2)) {
    *why = "the inertia must be a positive number of kg m² (or 0: unknown)";
    return false;
  }
  if (!(noise_rad >= 0) || !std::isfinite(noise_rad)) {
    *why = "the noise must be a positive number of rad (or 0: estimated)";
    return false;
  }
  if (!(threshold >= 1) || !std::isfinite(threshold)) {
    *why = "the residual threshold must be >= 1 (noise units)";
    return false;
  }
  if (max_iterations < 1) {
    *why = "max_iterations must be >= 1";
    return false;
  }
  return true;
}

FreeDecayResult IdentifyFreeDecay(const std::vector<EncoderLog>& logs,
                                  const FreeDecayOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  FreeDecayResult res;
  res.options = options;
  std::string why;
  if (!options.IsValid(&why)) {
    res.message = why;
    return res;
  }
  if (logs.empty()) {
    res.message = "no log";
    return res;
  }
  std::vector<LogData> data;
  for (const EncoderLog& log : logs) {
    data.push_back(Analyse(log));
    res.logs.push_back(data.back().info);
    res.t_s.push_back(data.back().t);
    res.theta_rad.push_back(data.back().theta);
    if (!data.back().problem.empty()) {
      res.message = log.source.string() + " " + data.back().problem;
      return res;
    }
  }
  double w2 = 0, q = 0, amax = 0;
  for (const LogData& d : data) {
    w2 += d.omega0 * d.omega0 / static_cast<double>(data.size());
    q = std::max(q, d.q);
    amax = std::max(amax, d.info.amplitude_start_rad);
  }
  const double omega0 = std::sqrt(w2);
  res.epsilon_rad_s = 0.002 * omega0;
  // RK4 steps: at most T₀/200, and short enough for the dry terms' slope c/ε (with room for
  // the coefficient to grow 4× in the fit).
  double c_max = 0;
  for (const LogData& d : data) c_max = std::max(c_max, d.c);
  double h_max = 2 * kPi / omega0 / 200;
  if (c_max > 0) h_max = std::min(h_max, res.epsilon_rad_s / (4 * c_max));
  double dt_max = 0;
  for (const LogData& d : data) dt_max = std::max(dt_max, d.info.median_interval_s);
  const int substeps = std::clamp(static_cast<int>(std::ceil(dt_max / h_max)), 1, 64);

  std::vector<const FrictionLaw*> laws;
  for (const FrictionLaw& l : FrictionLaws())
    if (options.laws.empty() ||
        std::find(options.laws.begin(), options.laws.end(), l.name) != options.laws.end())
      laws.push_back(&l);
  for (const FrictionLaw* l : laws)
    res.laws.push_back(FitLaw(*l, data, w2, amax, res.epsilon_rad_s, substeps, options));

  EstimateNoise(data, q, options, &res);
  for (FreeDecayFit& f : res.laws) {
    f.residual_to_noise = f.rms_residual_rad / res.noise_rad;
    f.explains_data = f.ok && f.residual_to_noise <= options.threshold;
  }

  // The choice.
  std::vector<int> order;
  for (std::size_t i = 0; i < res.laws.size(); ++i)
    if (res.laws[i].ok) order.push_back(static_cast<int>(i));
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return res.laws[static_cast<std::size_t>(a)].bic < res.laws[static_cast<std::size_t>(b)].bic;
  });
  if (order.empty()) {
    res.message = "no friction law converged inside its bounds";
    for (const FreeDecayFit& f : res.laws)
      for (const std::string& p : f.problems) res.message += "; " + f.law + ": " + p;
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return res;
  }
  res.chosen = order[0];
  if (order.size() > 1) {
    res.runner_up = order[1];
    res.delta_bic = res.laws[static_cast<std::size_t>(order[1])].bic -
                    res.laws[static_cast<std::size_t>(order[0])].bic;
  }
  const FreeDecayFit& best = res.laws[static_cast<std::size_t>(res.chosen)];
  res.ok = best.residual_to_noise <= options.threshold;
  if (!res.ok)
    res.message = "the best law (" + best.law + ") leaves a residual of " +
                  Num(best.residual_to_noise, 3) + " × the noise (" + Num(res.noise_rad, 3) +
                  " rad), above " + Num(options.threshold, 3) +
                  ": the data hold motion that no friction law here describes (a drive, a "
                  "torsion spring, a second mode of the mount, a counter that wraps)";

  Explain(options, &res);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return res;
}

nlohmann::json FreeDecayResult::ToJson() const {
  using nlohmann::json;
  const auto values = [](const FreeDecayFit& f) {
    json p = json::object();
    for (const FreeDecayValue& v : f.parameters)
      p[v.key] = {{"value", v.value},
                  {"ci95", {v.ci95_lo, v.ci95_hi}},
                  {"start", v.start},
                  {"bounds", {v.lower, std::isfinite(v.upper) ? json(v.upper) : json(nullptr)}},
                  {"symbol", v.symbol},
                  {"unit", v.unit},
                  {"at_bound", v.at_bound},
                  {"at_zero", v.at_zero}};
    return p;
  };
  json j;
  j["ok"] = ok;
  j["message"] = message;
  j["criterion"] = "BIC";
  j["threshold"] = options.threshold;
  j["noise_rad"] = noise_rad;
  j["noise_source"] = noise_source;
  j["quantisation_rad"] = quantisation_rad;
  j["high_frequency_rad"] = high_frequency_rad;
  j["epsilon_rad_s"] = epsilon_rad_s;
  j["seconds"] = seconds;
  j["logs"] = json::array();
  for (std::size_t l = 0; l < logs.size(); ++l) {
    const FreeDecayLog& g = logs[l];
    json e = {{"source", g.source},
              {"samples", g.samples},
              {"duration_s", g.duration_s},
              {"median_interval_s", g.median_interval_s},
              {"resolution_rad", g.resolution_rad},
              {"centre_rad", g.centre_rad},
              {"period_s", g.period_s},
              {"fitted_samples", g.fitted_samples},
              {"amplitude_start_rad", g.amplitude_start_rad},
              {"amplitude_end_rad", g.amplitude_end_rad}};
    if (chosen >= 0) e["offset_rad"] = laws[static_cast<std::size_t>(chosen)].offset_rad[l];
    j["logs"].push_back(e);
  }
  j["laws"] = json::array();
  for (const FreeDecayFit& f : laws)
    j["laws"].push_back({{"law", f.law},
                         {"formula", f.formula},
                         {"ok", f.ok},
                         {"explains_data", f.explains_data},
                         {"converged", f.converged},
                         {"problems", f.problems},
                         {"bic", f.bic},
                         {"aic", f.aic},
                         {"fitted_values", f.k},
                         {"rss_rad2", f.rss},
                         {"rms_residual_rad", f.rms_residual_rad},
                         {"residual_to_noise", f.residual_to_noise},
                         {"iterations", f.iterations},
                         {"parameters", values(f)}});
  j["chosen_law"] = chosen >= 0 ? json(laws[static_cast<std::size_t>(chosen)].law) : json(nullptr);
  j["runner_up_law"] =
      runner_up >= 0 ? json(laws[static_cast<std::size_t>(runner_up)].law) : json(nullptr);
  j["delta_bic"] = delta_bic;
  if (chosen >= 0) {
    const FreeDecayFit& f = laws[static_cast<std::size_t>(chosen)];
    j["parameters"] = values(f);
    j["omega0_sq_per_s2"] = j["parameters"]["omega0_sq_per_s2"];
    j["rms_residual_rad"] = f.rms_residual_rad;
    j["residual_to_noise"] = f.residual_to_noise;
  }
  if (options.inertia_kg_m2 > 0) j["inertia_kg_m2"] = options.inertia_kg_m2;
  j["determined"] = determined;
  j["undetermined"] = undetermined;
  return j;
}

}  // namespace magpend
