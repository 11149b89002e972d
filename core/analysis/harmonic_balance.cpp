// harmonic_balance.cpp: see harmonic_balance.hpp for the method.
#include "core/analysis/harmonic_balance.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>

#include <Eigen/Dense>

#include "core/model/drive.hpp"
#include "core/model/torque.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

bool Fail(std::string* why, const std::string& text) {
  if (why != nullptr) *why = text;
  return false;
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Residual and its analytic Jacobian in one pass, so Newton costs one quadrature per iteration.
struct Evaluation {
  Eigen::Vector2d r;
  Eigen::Matrix2d jac;
};

// The nodes' cos, sin and currents do not depend on (A, B): tabulated once per drive point, they
// save the trigonometry that would otherwise dominate every Newton iteration.
struct Nodes {
  double half_omega = 0.0;  // ω/2, rad/s
  std::vector<double> c, s;
  std::vector<Currents> currents;
};

Nodes MakeNodes(const Pendulum& p, double frequency_hz, int points) {
  Nodes n;
  n.half_omega = kPi * frequency_hz;
  const double tp = 2.0 / frequency_hz;
  for (int k = 0; k < points; ++k) {
    const double t = tp * k / points;
    n.c.push_back(std::cos(n.half_omega * t));
    n.s.push_back(std::sin(n.half_omega * t));
    n.currents.push_back(p.drive().At(t));
  }
  return n;
}

Evaluation Evaluate(const Pendulum& p, const Nodes& n, double a, double b) {
  const double w = n.half_omega;
  const double j = p.parameters().j_kg_m2;
  Evaluation e{Eigen::Vector2d::Zero(), Eigen::Matrix2d::Zero()};
  const std::size_t points = n.c.size();
  for (std::size_t k = 0; k < points; ++k) {
    const double c = n.c[k], s = n.s[k];
    const double theta = a * c + b * s;
    const double v = w * (b * c - a * s);
    const Currents cur = n.currents[k];
    const double r = -j * w * w * theta + p.FrictionTorque(v) + p.RestoringTorque(theta) -
                     p.MagneticTorque(theta, cur);
    const double stiff = p.RestoringSlope(theta) - p.MagneticTorqueSlope(theta, cur) - j * w * w;
    const double damp = p.FrictionSlope(v) * w;
    const double dr_da = stiff * c - damp * s;
    const double dr_db = stiff * s + damp * c;
    e.r(0) += r * c;
    e.r(1) += r * s;
    e.jac(0, 0) += dr_da * c;
    e.jac(0, 1) += dr_db * c;
    e.jac(1, 0) += dr_da * s;
    e.jac(1, 1) += dr_db * s;
  }
  e.r *= 2.0 / static_cast<double>(points);
  e.jac *= 2.0 / static_cast<double>(points);
  return e;
}

struct NewtonOutcome {
  bool converged = false;
  Eigen::Vector2d x;
  double residual = 0.0;
  int iterations = 0;
};

NewtonOutcome Newton(const Pendulum& p, const Nodes& nodes, Eigen::Vector2d x,
                     const HarmonicBalanceOptions& o) {
  NewtonOutcome out;
  Evaluation e = Evaluate(p, nodes, x(0), x(1));
  double norm = e.r.norm();
  for (int it = 0; it <= o.max_iterations; ++it) {
    out.iterations = it;
    if (!std::isfinite(norm)) return out;
    if (norm <= o.newton_tolerance_nm) {
      out.converged = true;
      break;
    }
    if (it == o.max_iterations) break;
    const double det = e.jac.determinant();
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return out;
    Eigen::Vector2d step = -e.jac.partialPivLu().solve(e.r);
    // A bounded step keeps a start from leaping onto the θ³-dominated far field, where the
    // approximate model (and the balance) is meaningless.
    const double len = step.norm();
    if (len > o.max_newton_step_rad) step *= o.max_newton_step_rad / len;
    // Backtracking on |R|: plain Newton cycles near the folds of the response curve.
    double lambda = 1.0;
    Evaluation trial{};
    double trial_norm = 0.0;
    for (int half = 0; half < 12; ++half) {
      const Eigen::Vector2d y = x + lambda * step;
      trial = Evaluate(p, nodes, y(0), y(1));
      trial_norm = trial.r.norm();
      if (trial_norm < norm) break;
      lambda *= 0.5;
    }
    if (!(trial_norm < norm)) {
      // No decrease along the Newton direction: converged as far as round-off allows, or stuck.
      break;
    }
    x += lambda * step;
    e = trial;
    norm = trial_norm;
    if (x.norm() > 2.0 * o.max_branch_amplitude_rad) break;  // diverging: not worth finishing
  }
  out.x = x;
  out.residual = norm;
  return out;
}

// The (A,B) ~ (−A,−B) representative with phase in (−π/2, π/2].
Eigen::Vector2d Canonical(Eigen::Vector2d x) {
  if (x(0) < 0.0 || (x(0) == 0.0 && x(1) < 0.0)) x = -x;
  return x;
}

void Compare(HarmonicBalanceResult* r, double tolerance) {
  std::vector<double> ours;
  for (const HbBranch& b : r->branches)
    if (!b.trivial) ours.push_back(b.amplitude_rad);
  const std::vector<double>& paper = r->paper_roots_rad;
  std::vector<bool> used(paper.size(), false);
  r->pairings.clear();
  r->max_disagreement_relative = 0.0;
  if (!paper.empty()) {
    for (double th : ours) {
      std::size_t best = 0;
      for (std::size_t k = 1; k < paper.size(); ++k)
        if (std::abs(paper[k] - th) < std::abs(paper[best] - th)) best = k;
      used[best] = true;
      HbPairing pr;
      pr.ours_rad = th;
      pr.paper_rad = paper[best];
      pr.difference_rad = th - paper[best];
      pr.relative = std::abs(pr.difference_rad) / std::max(th, paper[best]);
      r->max_disagreement_relative = std::max(r->max_disagreement_relative, pr.relative);
      r->pairings.push_back(pr);
    }
  }
  r->unpaired_paper_roots_rad.clear();
  for (std::size_t k = 0; k < paper.size(); ++k)
    if (!used[k]) r->unpaired_paper_roots_rad.push_back(paper[k]);

  const bool same_count = ours.size() == paper.size();
  const bool close = r->max_disagreement_relative <= tolerance;
  r->agrees = same_count && close && r->unpaired_paper_roots_rad.empty();

  std::string text = "ours θm = [";
  for (std::size_t k = 0; k < ours.size(); ++k) text.append(k ? ", " : "").append(Num(ours[k]));
  text.append("] rad (non-trivial), paper Eq. (20) θm = [");
  for (std::size_t k = 0; k < paper.size(); ++k) text.append(k ? ", " : "").append(Num(paper[k]));
  text.append("] rad; ");
  if (r->agrees) {
    text.append("agree within ").append(Num(tolerance)).append(" relative (max ");
    text.append(Num(r->max_disagreement_relative)).append(")");
  } else {
    text.append("DISAGREE: ");
    if (!same_count)
      text.append(std::to_string(ours.size()))
          .append(" branches vs ")
          .append(std::to_string(paper.size()))
          .append(" roots; ");
    if (ours.empty() || paper.empty()) {
      text.append("nothing to pair");
    } else {
      text.append("max nearest-pair relative difference ")
          .append(Num(r->max_disagreement_relative))
          .append(" (tolerance ")
          .append(Num(tolerance))
          .append(")");
    }
  }
  r->comparison = text;
}

}  // namespace

bool HarmonicBalanceOptions::IsValid(std::string* why) const {
  if (quadrature_points < 16) return Fail(why, "quadrature_points must be >= 16");
  if (start_amplitudes < 1) return Fail(why, "start_amplitudes must be >= 1");
  if (start_phases < 1) return Fail(why, "start_phases must be >= 1");
  if (!(max_amplitude_rad > 0.0)) return Fail(why, "max_amplitude_rad must be > 0");
  if (!(max_branch_amplitude_rad > 0.0)) return Fail(why, "max_branch_amplitude_rad must be > 0");
  if (!(max_newton_step_rad > 0.0)) return Fail(why, "max_newton_step_rad must be > 0");
  if (!(newton_tolerance_nm > 0.0)) return Fail(why, "newton_tolerance_nm must be > 0");
  if (max_iterations < 1) return Fail(why, "max_iterations must be >= 1");
  if (!(distinct_tolerance_rad > 0.0)) return Fail(why, "distinct_tolerance_rad must be > 0");
  if (!(trivial_amplitude_rad >= 0.0)) return Fail(why, "trivial_amplitude_rad must be >= 0");
  if (floquet_steps < 16) return Fail(why, "floquet_steps must be >= 16");
  if (!(agreement_tolerance > 0.0)) return Fail(why, "agreement_tolerance must be > 0");
  return true;
}

bool SubharmonicAmplitudeOptions::IsValid(std::string* why) const {
  if (!(transient_drive_periods >= 0.0) || !std::isfinite(transient_drive_periods))
    return Fail(why, "transient_drive_periods must be finite and >= 0");
  if (sample_response_periods < 1) return Fail(why, "sample_response_periods must be >= 1");
  if (samples_per_response_period < 8) return Fail(why, "samples_per_response_period must be >= 8");
  if (component < 0) return Fail(why, "component must be >= 0");
  if (!(escape_angle_rad > 0.0)) return Fail(why, "escape_angle_rad must be > 0");
  std::string inner;
  if (!solver.IsValid(&inner)) return Fail(why, std::string("solver: ").append(inner));
  return true;
}

bool HbSweepOptions::IsValid(std::string* why) const {
  std::string inner;
  if (!balance.IsValid(&inner)) return Fail(why, std::string("balance: ").append(inner));
  if (!simulation.IsValid(&inner)) return Fail(why, std::string("simulation: ").append(inner));
  if (!simulated_models.empty() && initial_state.size() != 2)
    return Fail(why, "initial_state must hold (theta, theta_dot)");
  return true;
}

std::array<double, 2> GalerkinResidual(const Pendulum& pendulum, double frequency_hz, double a_rad,
                                       double b_rad, int points) {
  const Evaluation e = Evaluate(pendulum, MakeNodes(pendulum, frequency_hz, points), a_rad, b_rad);
  return {e.r(0), e.r(1)};
}

std::array<std::complex<double>, 2> AnsatzFloquetMultipliers(const Pendulum& pendulum,
                                                             double frequency_hz, double a_rad,
                                                             double b_rad, int steps) {
  const double half_omega = kPi * frequency_hz;
  const double tp = 2.0 / frequency_hz;
  const double h = tp / steps;
  auto jac = [&](double t) {
    const double c = std::cos(half_omega * t), s = std::sin(half_omega * t);
    const double y[2] = {a_rad * c + b_rad * s, half_omega * (b_rad * c - a_rad * s)};
    double m[4];
    pendulum.Jacobian(t, y, m);
    Eigen::Matrix2d out;
    out << m[0], m[1], m[2], m[3];
    return out;
  };
  // Classical RK4 on the 2x2 fundamental matrix: the coefficient matrix is known in closed form
  // at every stage time, so a fixed step is simpler than an adaptive solver and converges at h⁴.
  Eigen::Matrix2d phi = Eigen::Matrix2d::Identity();
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    const Eigen::Matrix2d j0 = jac(t), jm = jac(t + 0.5 * h), j1 = jac(t + h);
    const Eigen::Matrix2d k1 = j0 * phi;
    const Eigen::Matrix2d k2 = jm * (phi + 0.5 * h * k1);
    const Eigen::Matrix2d k3 = jm * (phi + 0.5 * h * k2);
    const Eigen::Matrix2d k4 = j1 * (phi + h * k3);
    phi += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  Eigen::EigenSolver<Eigen::Matrix2d> es(phi, false);
  std::array<std::complex<double>, 2> lambda{es.eigenvalues()(0), es.eigenvalues()(1)};
  if (std::abs(lambda[0]) < std::abs(lambda[1])) std::swap(lambda[0], lambda[1]);
  return lambda;
}

std::vector<double> PaperPolynomialCoefficients(const PendulumParameters& p, double im1, double im2,
                                                double frequency_hz, double phase_rad) {
  const RationalCoefficients rc =
      ApproximateModelCoefficients(p.sigma_nm_per_a, p.Epsilon(), p.eta_reading);
  const double omega = 2.0 * kPi * frequency_hz;
  const double bp = (p.beta_nm_s_per_rad + p.chi_s_per_rad * p.ms_nm) * omega;  // β'
  const double a2 = p.alpha_rad * p.alpha_rad;
  const double u = rc.mu_rad * rc.mu_rad - a2;  // υ
  // ψ as printed uses Jω², not J(ω/2)²: kept exactly so the comparison can show its effect.
  const double psi = p.j_kg_m2 * omega * omega - p.c_nm_per_rad - p.gamma_nm;
  const double g = p.gamma_nm;
  const double w = u + 2.0 * a2;
  const double bp2 = bp * bp, psi2 = psi * psi, u2 = u * u, a4 = a2 * a2, w2 = w * w;
  const double drive2 = (im1 + im2 * std::cos(phase_rad)) * (im1 + im2 * std::cos(phase_rad)) +
                        im2 * im2 * std::sin(phase_rad) * std::sin(phase_rad);
  std::vector<double> c(7);
  c[6] = 1225.0 * g * g;
  c[5] = 5600.0 * g * (u * g + 3.0 * psi);
  c[4] = 32.0 * (72.0 * bp2 + 5.0 * g * (61.0 * u2 + 84.0 * a2 * u + 84.0 * a4) +
                 60.0 * psi * (41.0 * u * g + 30.0 * psi));
  c[3] = 256.0 * (72.0 * u * (bp2 + 15.0 * psi2) + 30.0 * g * u * w2 +
                  15.0 * g * g * psi * (37.0 * u2 + 52.0 * u * a2 + 52.0 * a4));
  c[2] = 73728.0 * (bp2 * (u2 + 2.0 * u * a2 + 2.0 * a4) +
                    psi2 * (7.0 * u2 + 10.0 * u * a2 + 10.0 * a4)) +
         256.0 * w2 * (9.0 * g * g * w2 + 456.0 * g * psi * u);
  c[1] = 36864.0 * w2 * (4.0 * u * (bp2 + 3.0 * psi2) + g * psi * w2);
  c[0] = -u2 * rc.eta * rc.eta * drive2 + 4.0 * (bp2 + psi2) * w2 * w2;
  return c;
}

std::vector<double> PaperPolynomialRoots(const std::vector<double>& coefficients) {
  std::vector<double> c = coefficients;
  while (!c.empty() && c.back() == 0.0) c.pop_back();
  std::vector<double> roots;
  const int n = static_cast<int>(c.size()) - 1;  // degree in x = θm²
  if (n < 1) return roots;
  Eigen::MatrixXd comp = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) comp(0, k) = -c[n - 1 - k] / c[n];
  for (int k = 1; k < n; ++k) comp(k, k - 1) = 1.0;
  Eigen::EigenSolver<Eigen::MatrixXd> es(comp, false);
  auto poly = [&](double x, double* dp) {
    double v = 0.0, d = 0.0;
    for (int k = n; k >= 0; --k) {
      d = d * x + v;
      v = v * x + c[k];
    }
    *dp = d;
    return v;
  };
  for (int k = 0; k < n; ++k) {
    const std::complex<double> z = es.eigenvalues()(k);
    // A double root may come back as a pair with a tiny imaginary part; accept it as real.
    if (std::abs(z.imag()) > 1e-7 * std::max(1.0, std::abs(z))) continue;
    double x = z.real();
    for (int it = 0; it < 8; ++it) {  // polish: the companion matrix loses digits on small roots
      double d = 0.0;
      const double v = poly(x, &d);
      if (d == 0.0) break;
      const double nx = x - v / d;
      if (!std::isfinite(nx)) break;
      x = nx;
    }
    if (x > 0.0) roots.push_back(std::sqrt(x));
  }
  std::sort(roots.begin(), roots.end());
  return roots;
}

HarmonicBalanceResult SolveHarmonicBalance(const PendulumParameters& p, double amplitude_1_a,
                                           double amplitude_2_a, double frequency_hz,
                                           double phase_rad, const HarmonicBalanceOptions& o) {
  HarmonicBalanceResult r;
  r.frequency_hz = frequency_hz;
  r.amplitude_1_a = amplitude_1_a;
  r.amplitude_2_a = amplitude_2_a;
  r.phase_rad = phase_rad;
  std::string why;
  if (!o.IsValid(&why)) {
    r.message = std::string("invalid options: ").append(why);
    return r;
  }
  if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz) || !std::isfinite(amplitude_1_a) ||
      !std::isfinite(amplitude_2_a) || !std::isfinite(phase_rad)) {
    r.message = "frequency_hz must be finite and > 0, currents and phase finite";
    return r;
  }
  std::unique_ptr<Pendulum> pendulum;
  try {
    pendulum = std::make_unique<Pendulum>(
        ModelKind::kApproximate, p,
        std::make_shared<SineDrive>(amplitude_1_a, amplitude_2_a, frequency_hz, phase_rad));
  } catch (const std::exception& e) {
    r.message = std::string("approximate model: ").append(e.what());
    return r;
  }
  const RationalCoefficients rc =
      ApproximateModelCoefficients(p.sigma_nm_per_a, p.Epsilon(), p.eta_reading);
  r.mu_rad = rc.mu_rad;
  r.eta = rc.eta;

  std::vector<Eigen::Vector2d> starts{Eigen::Vector2d::Zero()};
  for (int i = 1; i <= o.start_amplitudes; ++i) {
    const double amp = o.max_amplitude_rad * i / o.start_amplitudes;
    for (int k = 0; k < o.start_phases; ++k) {
      const double ph = kPi * k / o.start_phases;
      starts.emplace_back(amp * std::cos(ph), amp * std::sin(ph));
    }
  }
  const Nodes nodes = MakeNodes(*pendulum, frequency_hz, o.quadrature_points);
  std::vector<NewtonOutcome> found;
  for (const Eigen::Vector2d& s : starts) {
    NewtonOutcome n = Newton(*pendulum, nodes, s, o);
    if (!n.converged || n.x.norm() > o.max_branch_amplitude_rad) continue;
    n.x = Canonical(n.x);
    const bool seen = std::any_of(found.begin(), found.end(), [&](const NewtonOutcome& f) {
      return (f.x - n.x).norm() < o.distinct_tolerance_rad ||
             (f.x + n.x).norm() < o.distinct_tolerance_rad;
    });
    if (!seen) found.push_back(n);
  }
  for (const NewtonOutcome& n : found) {
    HbBranch b;
    b.a_rad = n.x(0);
    b.b_rad = n.x(1);
    b.amplitude_rad = n.x.norm();
    b.phase_rad = std::atan2(b.b_rad, b.a_rad);
    b.residual_nm = n.residual;
    b.iterations = n.iterations;
    b.trivial = b.amplitude_rad < o.trivial_amplitude_rad;
    b.floquet_multipliers =
        AnsatzFloquetMultipliers(*pendulum, frequency_hz, b.a_rad, b.b_rad, o.floquet_steps);
    b.stable = std::abs(b.floquet_multipliers[0]) < 1.0;
    r.branches.push_back(b);
  }
  std::sort(r.branches.begin(), r.branches.end(),
            [](const HbBranch& x, const HbBranch& y) { return x.amplitude_rad < y.amplitude_rad; });

  r.paper_coefficients =
      PaperPolynomialCoefficients(p, amplitude_1_a, amplitude_2_a, frequency_hz, phase_rad);
  r.paper_roots_rad = PaperPolynomialRoots(r.paper_coefficients);
  Compare(&r, o.agreement_tolerance);
  r.ok = true;
  r.message = std::to_string(r.branches.size())
                  .append(" branch(es) from ")
                  .append(std::to_string(starts.size()))
                  .append(" starts; ")
                  .append(r.comparison);
  return r;
}

SubharmonicAmplitude SimulatedHalfFrequencyAmplitude(const OdeSystem& system, double frequency_hz,
                                                     const std::vector<double>& y0,
                                                     const SubharmonicAmplitudeOptions& o) {
  SubharmonicAmplitude out;
  std::string why;
  if (!o.IsValid(&why)) {
    out.message = std::string("invalid options: ").append(why);
    return out;
  }
  if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz)) {
    out.message = "frequency_hz must be finite and > 0";
    return out;
  }
  if (y0.size() != system.Dimension() ||
      static_cast<std::size_t>(o.component) >= system.Dimension()) {
    out.message = "y0 must hold Dimension() values and component must be < Dimension()";
    return out;
  }
  const double tp = 2.0 / frequency_hz;
  const double t_start = o.transient_drive_periods / frequency_hz;
  const int m = o.samples_per_response_period * o.sample_response_periods;
  TrajectoryRequest req;
  req.t0 = 0.0;
  req.y0 = y0;
  // Samples at t_start + k Tp/M, k = 0 … m−1: the uniform rule over whole response periods, which
  // is exact for every harmonic of f/2 below the sampling Nyquist limit except the projected one.
  req.output_times.reserve(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    const double t = t_start + tp * k / o.samples_per_response_period;
    if (t > req.t0) req.output_times.push_back(t);
  }
  req.t_end = t_start + tp * o.sample_response_periods;
  const auto comp = static_cast<std::size_t>(o.component);
  const double bound = o.escape_angle_rad;
  req.events.push_back(
      Event{[comp, bound](double, const double* y) { return y[comp] * y[comp] - bound * bound; },
            +1, true});
  req.record_event_states = false;
  const TrajectoryResult tr = Integrate(system, req, o.solver);
  if (tr.status == TrajectoryResult::Status::kStoppedByEvent) {
    out.escaped = true;
    out.message = std::string("escaped: |theta| > ")
                      .append(Num(bound))
                      .append(" rad at t = ")
                      .append(Num(tr.t_final))
                      .append(" s");
    return out;
  }
  if (!tr.ok() || tr.states.size() != req.output_times.size()) {
    out.message = std::string("integration failed: ").append(tr.message);
    return out;
  }
  std::vector<double> times = tr.times, theta;
  theta.reserve(static_cast<std::size_t>(m));
  for (const auto& s : tr.states) theta.push_back(s[static_cast<std::size_t>(o.component)]);
  if (times.size() < static_cast<std::size_t>(m)) {  // zero transient: t = 0 is the initial state
    times.insert(times.begin(), 0.0);
    theta.insert(theta.begin(), y0[static_cast<std::size_t>(o.component)]);
  }
  const double half_omega = kPi * frequency_hz;
  double a = 0.0, b = 0.0, mean = 0.0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    a += theta[k] * std::cos(half_omega * times[k]);
    b += theta[k] * std::sin(half_omega * times[k]);
    mean += theta[k];
    lo = std::min(lo, theta[k]);
    hi = std::max(hi, theta[k]);
  }
  out.a_rad = 2.0 * a / m;
  out.b_rad = 2.0 * b / m;
  out.mean_rad = mean / m;
  out.amplitude_rad = std::hypot(out.a_rad, out.b_rad);
  out.half_range_rad = 0.5 * (hi - lo);
  out.ok = true;
  return out;
}

HbSweepResult SweepHarmonicBalance(const PendulumParameters& p, double frequency_hz,
                                   double phase_rad, const std::vector<double>& currents,
                                   const HbSweepOptions& o) {
  HbSweepResult out;
  std::string why;
  if (!o.IsValid(&why)) {
    out.message = std::string("invalid options: ").append(why);
    return out;
  }
  out.ok = true;
  for (double im : currents) {
    HbSweepPoint pt;
    pt.current_amplitude_a = im;
    pt.balance = SolveHarmonicBalance(p, im, im, frequency_hz, phase_rad, o.balance);
    if (!pt.balance.ok && out.ok) {
      out.ok = false;
      out.message = std::string("Im = ").append(Num(im)).append(" A: ").append(pt.balance.message);
    }
    for (ModelKind kind : o.simulated_models) {
      SubharmonicAmplitude s;
      try {
        const Pendulum model(kind, p, std::make_shared<SineDrive>(im, im, frequency_hz, phase_rad));
        s = SimulatedHalfFrequencyAmplitude(model, frequency_hz, o.initial_state, o.simulation);
      } catch (const std::exception& e) {
        s.message = std::string("model ").append(ModelName(kind)).append(": ").append(e.what());
      }
      pt.simulated.push_back(s);
    }
    out.points.push_back(std::move(pt));
  }
  if (out.ok) out.message = std::to_string(out.points.size()).append(" points");
  return out;
}

}  // namespace magpend
