#include "core/analysis/periodic_orbit.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>
#include <sstream>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "core/analysis/claims.hpp"

namespace magpend {

namespace {

constexpr double kPi = std::numbers::pi;

// (y, Φ) ↦ (f(t, y), J(t, y) Φ), Φ row-major. The scratch Jacobian makes Rhs non-reentrant; each
// Flow call owns its instance.
class VariationalSystem final : public OdeSystem {
 public:
  explicit VariationalSystem(const OdeSystem& base)
      : base_(base), n_(base.Dimension()), jac_(n_ * n_), a_(n_), b_(n_), y_(n_) {}
  [[nodiscard]] std::size_t Dimension() const override { return n_ + n_ * n_; }
  void Rhs(double t, const double* y, double* dydt) const override {
    base_.Rhs(t, y, dydt);
    BaseJacobian(t, y);
    const double* phi = y + n_;
    double* dphi = dydt + n_;
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = 0; j < n_; ++j) {
        double s = 0.0;
        for (std::size_t k = 0; k < n_; ++k) s += jac_[i * n_ + k] * phi[k * n_ + j];
        dphi[i * n_ + j] = s;
      }
  }

 private:
  // The base system's Jacobian at (t, y) into jac_ (analytic, else central differences).
  void BaseJacobian(double t, const double* y) const {
    if (base_.HasJacobian()) {
      base_.Jacobian(t, y, jac_.data());
      return;
    }
    // Central differences of Rhs, column by column.
    for (std::size_t j = 0; j < n_; ++j) {
      std::copy(y, y + n_, y_.begin());
      const double h = 1e-7 * (1.0 + std::abs(y[j]));
      y_[j] = y[j] + h;
      base_.Rhs(t, y_.data(), a_.data());
      y_[j] = y[j] - h;
      base_.Rhs(t, y_.data(), b_.data());
      for (std::size_t i = 0; i < n_; ++i) jac_[i * n_ + j] = (a_[i] - b_[i]) / (2 * h);
    }
  }
  const OdeSystem& base_;
  std::size_t n_;
  mutable std::vector<double> jac_, a_, b_, y_;
};

// The residual tolerance at a monodromy m: the integration error of Pⁿ(x) is amplified by up to
// ‖M‖, so an unstable orbit's residual cannot fall below noise·‖M‖; the tolerance grows with it.
double Amplification(const Eigen::MatrixXd& m) { return std::max(1.0, m.norm()); }

double Norm(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

double Distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

Eigen::VectorXd ToEigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<double> ToStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

// Fills the multipliers, stability and the sampled period of a converged orbit. The period is
// sampled segment by segment from the nodes (one segment, from orbit->state, in single shooting),
// so an unstable orbit's samples do not drift off it over the period.
void Finish(const OdeSystem& system, const ShootingOptions& o,
            const std::vector<std::vector<double>>& nodes, PeriodicOrbit* orbit) {
  orbit->multipliers = FloquetMultipliers(orbit->monodromy);
  orbit->stable = !orbit->multipliers.empty() &&
                  std::abs(orbit->multipliers.front()) < 1.0 - o.stability_margin;
  const int samples = o.samples_per_period * orbit->period;
  const double span = orbit->period * orbit->drive_period_s;
  const int m = static_cast<int>(nodes.size());
  orbit->times_s = {orbit->t0_s};
  orbit->states = {orbit->state};
  int next = 1;  // the next sample k of t0 + span k / samples
  for (int j = 0; j < m; ++j) {
    TrajectoryRequest req;
    req.t0 = orbit->t0_s + span * j / m;
    req.y0 = nodes[std::size_t(j)];
    req.t_end = orbit->t0_s + span * (j + 1) / m;
    // Samples in (t_j, t_{j+1}]; the segment's end is the last one when it is a sample time.
    for (; next <= samples && next * m <= (j + 1) * samples; ++next)
      req.output_times.push_back(orbit->t0_s + span * next / samples);
    if (system.Dimension() >= 2) {
      Event max;
      max.g = [](double, const double* y) { return y[1]; };
      max.direction = -1;
      req.events.push_back(max);
    }
    const TrajectoryResult r = Integrate(system, req, o.solver);
    if (!r.ok()) break;
    orbit->times_s.insert(orbit->times_s.end(), r.times.begin(), r.times.end());
    orbit->states.insert(orbit->states.end(), r.states.begin(), r.states.end());
    for (const EventHit& e : r.events)
      if (!e.y.empty()) orbit->maxima.push_back(e.y[0]);
  }
  orbit->max_component0 = orbit->min_component0 = orbit->state[0];
  for (const auto& st : orbit->states) {
    orbit->max_component0 = std::max(orbit->max_component0, st[0]);
    orbit->min_component0 = std::min(orbit->min_component0, st[0]);
  }
  for (double mx : orbit->maxima) orbit->max_component0 = std::max(orbit->max_component0, mx);
  // The f/2 component (rectangle rule over the uniform samples of one whole period: exact for a
  // trigonometric polynomial of lower degree than the sample count), t from the drive's t = 0.
  if (orbit->period % 2 == 0 && orbit->states.size() == std::size_t(samples) + 1) {
    const double w = kPi / orbit->drive_period_s;  // πf = ω/2
    double a = 0.0, b = 0.0;
    for (int k = 0; k < samples; ++k) {
      const double t = orbit->times_s[std::size_t(k)];
      a += orbit->states[std::size_t(k)][0] * std::cos(w * t);
      b += orbit->states[std::size_t(k)][0] * std::sin(w * t);
    }
    orbit->half_frequency_amplitude = 2.0 * std::hypot(a, b) / samples;
  }
}

// The multipliers of a product of m > 1 segment matrices in two dimensions: the product's small
// eigenvalue is lost to cancellation when the large one is big (its error is eps·‖M‖), so a real
// pair takes the small one from det M = Π det Φ_j, which the segments give accurately.
void RefineSmallMultiplier(double det, std::vector<std::complex<double>>* mu) {
  if (mu->size() != 2 || (*mu)[0].imag() != 0.0 || (*mu)[1].imag() != 0.0) return;
  if (std::abs((*mu)[0]) > 0) (*mu)[1] = det / (*mu)[0].real();
}

// Newton on the nodes of (multiple) shooting; see ShootPeriodicOrbit and ShootingOptions.
PeriodicOrbit ShootNodes(const OdeSystem& system, double drive_period_s, double t0_s, int n,
                         std::vector<std::vector<double>> nodes, const ShootingOptions& o);

}  // namespace

bool ShootingOptions::IsValid(std::string* why) const {
  std::string w;
  if (max_iterations < 1)
    w = "max_iterations must be >= 1";
  else if (!(tolerance > 0))
    w = "tolerance must be > 0";
  else if (!(max_newton_step > 0))
    w = "max_newton_step must be > 0";
  else if (samples_per_period < 2)
    w = "samples_per_period must be >= 2";
  else if (!(stability_margin >= 0))
    w = "stability_margin must be >= 0";
  else if (!(max_residual >= 0))
    w = "max_residual must be >= 0";
  else if (nodes_per_period < 0 || nodes_per_period > kMaxNodesPerPeriod)
    w = "nodes_per_period must be from 0 to " + std::to_string(kMaxNodesPerPeriod);
  else if (!solver.IsValid(&w))
    w = "solver: " + w;
  if (w.empty()) return true;
  if (why) *why = w;
  return false;
}

FlowWithMonodromy Flow(const OdeSystem& system, double t0_s, const std::vector<double>& y0,
                       double duration_s, const IntegratorOptions& solver, int periods) {
  FlowWithMonodromy f;
  const std::size_t n = system.Dimension();
  VariationalSystem v(system);
  TrajectoryRequest req;
  req.t0 = t0_s;
  req.t_end = t0_s + duration_s;
  req.y0.assign(n + n * n, 0.0);
  std::copy(y0.begin(), y0.end(), req.y0.begin());
  for (std::size_t i = 0; i < n; ++i) req.y0[n + i * n + i] = 1.0;
  for (int k = 1; k < periods; ++k) req.output_times.push_back(t0_s + duration_s * k / periods);
  const TrajectoryResult r = Integrate(v, req, solver);
  if (!r.ok() || r.y_final.size() != n + n * n) {
    f.message = r.message.empty() ? "integration failed" : r.message;
    return f;
  }
  f.ok = true;
  f.y.assign(r.y_final.begin(), r.y_final.begin() + static_cast<long>(n));
  f.phi.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      f.phi(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = r.y_final[n + i * n + j];
  for (const auto& s : r.states) f.at_periods.emplace_back(s.begin(), s.begin() + long(n));
  if (periods >= 1) f.at_periods.push_back(f.y);
  return f;
}

std::vector<std::complex<double>> FloquetMultipliers(const Eigen::MatrixXd& m) {
  if (m.size() == 0) return {};
  Eigen::EigenSolver<Eigen::MatrixXd> es(m, /*computeEigenvectors=*/false);
  const Eigen::VectorXcd ev = es.eigenvalues();
  std::vector<std::complex<double>> mu(ev.data(), ev.data() + ev.size());
  std::sort(mu.begin(), mu.end(), [](std::complex<double> a, std::complex<double> b) {
    const double da = std::abs(a), db = std::abs(b);
    if (std::abs(da - db) > 1e-12 * std::max(1.0, std::max(da, db))) return da > db;
    return a.imag() > b.imag();
  });
  return mu;
}

namespace {

// The nodes of shooting from a guess: the guess itself (single shooting), or the flow from it to
// every node time (multiple shooting, the strobe points first when they are given).
bool StartNodes(const OdeSystem& system, double drive_period_s, double t0_s, int n,
                const std::vector<std::vector<double>>& strobe, const ShootingOptions& o,
                std::vector<std::vector<double>>* nodes, std::string* why) {
  const int k = std::max(1, o.nodes_per_period);
  if (o.nodes_per_period == 0) {
    *nodes = {strobe.front()};
    return true;
  }
  nodes->clear();
  std::vector<double> x = strobe.front();
  for (int p = 0; p < n; ++p) {
    if (std::size_t(p) < strobe.size()) x = strobe[std::size_t(p)];
    for (int i = 0; i < k; ++i) {
      nodes->push_back(x);
      if (i + 1 == k && std::size_t(p + 1) < strobe.size()) break;  // the next strobe point
      TrajectoryRequest req;
      req.t0 = t0_s + (p + double(i) / k) * drive_period_s;
      req.y0 = x;
      req.t_end = req.t0 + drive_period_s / k;
      const TrajectoryResult r = Integrate(system, req, o.solver);
      if (!r.ok()) {
        *why = "integration of the starting nodes failed: " + r.message;
        return false;
      }
      x = r.y_final;
    }
  }
  return true;
}

}  // namespace

PeriodicOrbit ShootPeriodicOrbit(const OdeSystem& system, double drive_period_s, double t0_s, int n,
                                 const std::vector<double>& guess, const ShootingOptions& o) {
  return ShootPeriodicOrbitFromStrobe(system, drive_period_s, t0_s, n, {guess}, o);
}

PeriodicOrbit ShootPeriodicOrbitFromStrobe(const OdeSystem& system, double drive_period_s,
                                           double t0_s, int n,
                                           const std::vector<std::vector<double>>& strobe,
                                           const ShootingOptions& o) {
  PeriodicOrbit orbit;
  orbit.period = n;
  orbit.drive_period_s = drive_period_s;
  orbit.t0_s = t0_s;
  std::string why;
  const std::size_t dim = system.Dimension();
  if (!o.IsValid(&why)) {
    orbit.message = "invalid shooting options: " + why;
    return orbit;
  }
  const bool sizes = !strobe.empty() && std::all_of(strobe.begin(), strobe.end(),
                                                    [&](const auto& x) { return x.size() == dim; });
  if (n < 1 || n > kMaxOrbitPeriod || !(drive_period_s > 0) || !sizes) {
    orbit.message = "shooting needs 1 <= n <= 10, T > 0 and a guess of the system's dimension";
    return orbit;
  }
  std::vector<std::vector<double>> nodes;
  if (!StartNodes(system, drive_period_s, t0_s, n, strobe, o, &nodes, &why)) {
    orbit.message = why;
    orbit.state = strobe.front();
    return orbit;
  }
  return ShootNodes(system, drive_period_s, t0_s, n, std::move(nodes), o);
}

namespace {

PeriodicOrbit ShootNodes(const OdeSystem& system, double drive_period_s, double t0_s, int n,
                         std::vector<std::vector<double>> x, const ShootingOptions& o) {
  PeriodicOrbit orbit;
  orbit.period = n;
  orbit.drive_period_s = drive_period_s;
  orbit.t0_s = t0_s;
  const std::size_t dim = system.Dimension();
  const int m = static_cast<int>(x.size());  // segments: 1 in single shooting, n·k in multiple
  const long d = long(dim);
  const double h = n * drive_period_s / m;
  // Strobe points of the nodes: node j·k is the state at t0 + jT (single shooting: the flow's).
  const int per = m / n;
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(d, d);
  std::vector<FlowWithMonodromy> f(static_cast<std::size_t>(m));
  for (int it = 0; it <= o.max_iterations; ++it) {
    double residual = 0.0, scale = 0.0;  // the largest mismatch; the largest node norm
    bool within = true;                  // every mismatch within its tolerance
    Eigen::VectorXd r(d * m);
    for (int j = 0; j < m; ++j) {
      const std::size_t js = std::size_t(j);
      f[js] = Flow(system, t0_s + j * h, x[js], h, o.solver, m == 1 ? n : 0);
      if (!f[js].ok) {
        orbit.message =
            "integration failed at Newton iteration " + std::to_string(it) + ": " + f[js].message;
        orbit.state = x.front();
        return orbit;
      }
      const Eigen::VectorXd rj = ToEigen(f[js].y) - ToEigen(x[std::size_t((j + 1) % m)]);
      r.segment(j * d, d) = rj;
      residual = std::max(residual, rj.norm());
      scale = std::max(scale, Norm(x[js]));
      within = within && rj.norm() < o.tolerance * (1.0 + Norm(x[js])) * Amplification(f[js].phi);
    }
    orbit.residual = residual;
    orbit.iterations = it;
    const bool absolute = o.max_residual <= 0 || residual < o.max_residual;
    double det = 1.0;  // Π det Φ_j, with the monodromy at convergence
    const auto converged = [&]() {
      orbit.ok = true;
      orbit.state = x.front();
      orbit.monodromy = f[0].phi;
      det = f[0].phi.determinant();
      for (int j = 1; j < m; ++j) {
        orbit.monodromy = f[std::size_t(j)].phi * orbit.monodromy;
        det *= f[std::size_t(j)].phi.determinant();
      }
      orbit.strobe.clear();
      if (m == 1) {
        orbit.strobe = {x.front()};
        for (int k = 0; k + 1 < n; ++k) orbit.strobe.push_back(f[0].at_periods[std::size_t(k)]);
      } else {
        for (int k = 0; k < n; ++k) orbit.strobe.push_back(x[std::size_t(k * per)]);
      }
    };
    const auto finish = [&]() {
      Finish(system, o, x, &orbit);
      if (m > 1) RefineSmallMultiplier(det, &orbit.multipliers);
      return orbit;
    };
    if (absolute && within) {
      converged();
      // Minimal period: the first d | n whose strobe point returns to x.
      for (int dd = 1; dd < n; ++dd) {
        if (n % dd != 0) continue;
        if (Distance(orbit.strobe[std::size_t(dd)], orbit.state) <
            1e3 * o.tolerance * (1.0 + Norm(orbit.state))) {
          const std::vector<std::vector<double>> first(orbit.strobe.begin(),
                                                       orbit.strobe.begin() + dd);
          PeriodicOrbit shorter =
              ShootPeriodicOrbitFromStrobe(system, drive_period_s, t0_s, dd, first, o);
          if (shorter.ok) {
            shorter.iterations += it;
            return shorter;
          }
          break;
        }
      }
      return finish();
    }
    if (it == o.max_iterations) break;
    // The Jacobian of the mismatches in the nodes: Φ_j on the diagonal, −I beside (cyclic).
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(d * m, d * m);
    for (int j = 0; j < m; ++j) {
      jac.block(j * d, j * d, d, d) += f[std::size_t(j)].phi;
      jac.block(j * d, ((j + 1) % m) * d, d, d) -= eye;
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(jac);
    if (lu.rank() < d * m) {
      orbit.message = (m == 1 ? "M − I" : "the shooting Jacobian") +
                      std::string(" is singular at Newton iteration ") + std::to_string(it);
      orbit.state = x.front();
      return orbit;
    }
    Eigen::VectorXd dx = -lu.solve(r);
    double len = 0.0;  // the longest node step
    for (int j = 0; j < m; ++j) len = std::max(len, dx.segment(j * d, d).norm());
    // The step criterion of the corrector (unstable orbits: the residual is noise times |μ|).
    if (absolute && len < o.tolerance * (1.0 + scale) &&
        residual < 1e3 * o.tolerance * (1.0 + scale)) {
      converged();
      return finish();
    }
    if (!std::isfinite(len)) {
      orbit.message = "non-finite Newton step";
      orbit.state = x.front();
      return orbit;
    }
    if (len > o.max_newton_step) dx *= o.max_newton_step / len;
    for (int j = 0; j < m; ++j)
      for (std::size_t i = 0; i < dim; ++i) x[std::size_t(j)][i] += dx[j * d + long(i)];
  }
  std::ostringstream ss;
  ss << "Newton did not converge in " << o.max_iterations << " iterations (residual "
     << orbit.residual << ")";
  orbit.message = ss.str();
  orbit.state = x.front();
  return orbit;
}

}  // namespace

std::vector<OrbitGuess> CloseReturns(const std::vector<std::vector<double>>& strobe, int max_period,
                                     double radius, int max_guesses, int max_per_period) {
  std::vector<std::vector<OrbitGuess>> per_n;
  const int count = static_cast<int>(strobe.size());
  for (int n = 1; n <= std::min(max_period, kMaxOrbitPeriod); ++n) {
    std::vector<double> d;
    for (int k = 0; k + n < count; ++k)
      d.push_back(Distance(strobe[std::size_t(k)], strobe[std::size_t(k + n)]));
    std::vector<OrbitGuess> g;
    for (int k = 0; k < static_cast<int>(d.size()); ++k) {
      const bool left = k == 0 || d[std::size_t(k)] <= d[std::size_t(k - 1)];
      const bool right = k + 1 == int(d.size()) || d[std::size_t(k)] <= d[std::size_t(k + 1)];
      if (left && right && d[std::size_t(k)] < radius)
        g.push_back({n,
                     strobe[std::size_t(k)],
                     d[std::size_t(k)],
                     k,
                     {strobe.begin() + k, strobe.begin() + k + n}});
    }
    std::sort(g.begin(), g.end(),
              [](const OrbitGuess& a, const OrbitGuess& b) { return a.closure < b.closure; });
    if (max_per_period > 0 && static_cast<int>(g.size()) > max_per_period)
      g.resize(std::size_t(max_per_period));
    per_n.push_back(std::move(g));
  }
  std::vector<OrbitGuess> out;
  // Round robin over the periods, best first within each.
  for (std::size_t round = 0; static_cast<int>(out.size()) < max_guesses; ++round) {
    bool any = false;
    for (auto& g : per_n) {
      if (round < g.size() && static_cast<int>(out.size()) < max_guesses) {
        out.push_back(g[round]);
        any = true;
      }
    }
    if (!any) break;
  }
  return out;
}

std::vector<std::vector<double>> StrobeSequence(const OdeSystem& system, double drive_period_s,
                                                double t0_s, const std::vector<double>& y0,
                                                int transient_periods, int count,
                                                const IntegratorOptions& solver,
                                                std::string* error) {
  TrajectoryRequest req;
  req.t0 = t0_s;
  req.y0 = y0;
  req.t_end = t0_s + (transient_periods + count) * drive_period_s;
  for (int k = 1; k <= count; ++k)
    req.output_times.push_back(t0_s + (transient_periods + k) * drive_period_s);
  const TrajectoryResult r = Integrate(system, req, solver);
  if (!r.ok()) {
    if (error) *error = r.message;
    return {};
  }
  return r.states;
}

std::vector<PeriodicOrbit> OrbitsFromGuesses(const OdeSystem& system, double drive_period_s,
                                             double t0_s, const std::vector<OrbitGuess>& guesses,
                                             const ShootingOptions& options) {
  std::vector<PeriodicOrbit> found;
  for (const OrbitGuess& g : guesses) {
    const bool nodes = options.nodes_per_period > 0 && int(g.strobe.size()) == g.period;
    PeriodicOrbit o =
        nodes ? ShootPeriodicOrbitFromStrobe(system, drive_period_s, t0_s, g.period, g.strobe,
                                             options)
              : ShootPeriodicOrbit(system, drive_period_s, t0_s, g.period, g.state, options);
    if (!o.ok) continue;
    const bool known = std::any_of(found.begin(), found.end(), [&](const PeriodicOrbit& f) {
      if (f.period != o.period) return false;
      for (const auto& s : f.strobe)
        if (Distance(s, o.state) < 1e-6 * (1.0 + Norm(s))) return true;
      return false;
    });
    if (!known) found.push_back(std::move(o));
  }
  return found;
}

bool OrbitSearchOptions::IsValid(std::string* why) const {
  std::string w;
  if (transient_periods < 0)
    w = "transient_periods must be >= 0";
  else if (max_period < 1 || max_period > kMaxOrbitPeriod)
    w = "max_period must be in 1..10";
  else if (search_periods <= max_period)
    w = "search_periods must exceed max_period";
  else if (!(radius > 0))
    w = "radius must be > 0";
  else if (max_guesses < 1)
    w = "max_guesses must be >= 1";
  else if (only_period < 0 || only_period > kMaxOrbitPeriod)
    w = "period must be in 1..10";
  else if (max_guesses_per_period < 0)
    w = "max_guesses_per_period must be >= 0";
  else if (!shooting.IsValid(&w))
    w = "shooting: " + w;
  if (w.empty()) return true;
  if (why) *why = w;
  return false;
}

OrbitSearchResult FindOrbits(const OdeSystem& system, double drive_period_s, double t0_s,
                             const std::vector<double>& y0, const OrbitSearchOptions& o) {
  OrbitSearchResult r;
  std::string why;
  if (!o.IsValid(&why)) {
    r.message = "invalid orbit search options: " + why;
    return r;
  }
  r.strobe = StrobeSequence(system, drive_period_s, t0_s, y0, o.transient_periods, o.search_periods,
                            o.shooting.solver, &why);
  if (r.strobe.empty()) {
    r.message = "the strobe sequence failed: " + why;
    return r;
  }
  std::vector<OrbitGuess> all =
      CloseReturns(r.strobe, o.only_period > 0 ? o.only_period : o.max_period, o.radius,
                   o.only_period > 0 ? 1000 : o.max_guesses, o.max_guesses_per_period);
  for (const OrbitGuess& g : all)
    if ((o.only_period == 0 || g.period == o.only_period) &&
        static_cast<int>(r.guesses.size()) < o.max_guesses)
      r.guesses.push_back(g);
  // The strobe points are at t0 + kT for every k, and the drive has period T: shoot from t0.
  r.orbits = OrbitsFromGuesses(system, drive_period_s, t0_s, r.guesses, o.shooting);
  r.ok = true;
  return r;
}

// --- continuation ------------------------------------------------------------------------------

namespace {

// A converged orbit's period, stability, largest |μ| and residual into a check.
void TakeOrbit(const PeriodicOrbit& q, ClassCheck* c) {
  c->converged = true;
  c->orbit_period = q.period;
  c->stable = q.stable;
  c->max_multiplier = q.multipliers.empty() ? 0.0 : std::abs(q.multipliers.front());
  c->residual = q.residual;
}

}  // namespace

ClassCheck ConfirmPeriodicClass(const OdeSystem& system, double drive_period_s,
                                const std::vector<double>& x, int code,
                                const ClassCheckOptions& o) {
  ClassCheck c;
  c.code = c.refined_code = code;
  const PeriodicOrbit q = ShootPeriodicOrbit(system, drive_period_s, 0.0, code, x, o.shooting);
  if (!q.ok) {
    c.outcome = "not converged";
    return c;
  }
  TakeOrbit(q, &c);
  if (q.stable) {
    c.refined_code = q.period;
    c.outcome = "confirmed";
  } else {
    c.refined_code = kMaxOrbitPeriod + 1;
    c.outcome = "periodic orbit unstable";
  }
  return c;
}

ClassCheck CheckClassByShooting(const OdeSystem& system, double drive_period_s,
                                const std::vector<double>& x, int code, double lambda,
                                const ClassCheckOptions& o) {
  ClassCheck c;
  c.code = c.refined_code = code;
  const bool periodic = code >= 1 && code <= kMaxOrbitPeriod;
  c.candidate =
      std::isfinite(lambda) && ((periodic && lambda > o.positive_per_s) ||
                                (code == kMaxOrbitPeriod + 1 && lambda < -o.negative_per_s));
  if (!c.candidate) return c;
  if (periodic) {
    ClassCheck confirmed = ConfirmPeriodicClass(system, drive_period_s, x, code, o);
    confirmed.candidate = true;
    return confirmed;
  }
  const auto take = [&c](const PeriodicOrbit& q) { TakeOrbit(q, &c); };
  OrbitSearchOptions so;
  so.transient_periods = 0;
  so.search_periods = o.search_periods;
  so.max_period = kMaxOrbitPeriod;
  so.radius = 1e9;  // every local minimum of the return distance is a guess
  so.max_guesses = o.max_guesses;
  so.shooting = o.shooting;
  const OrbitSearchResult r = FindOrbits(system, drive_period_s, 0.0, x, so);
  for (const PeriodicOrbit& q : r.orbits)
    if (q.stable) {
      take(q);
      c.refined_code = q.period;
      c.outcome = "settles on period " + std::to_string(q.period);
      return c;
    }
  if (!r.orbits.empty()) take(r.orbits.front());
  c.outcome = r.orbits.empty() ? "not converged" : "no stable orbit found";
  return c;
}

Eigen::VectorXd ArclengthTangent(const Eigen::MatrixXd& j, const Eigen::VectorXd& previous) {
  const long m = j.rows();
  Eigen::MatrixXd a(m + 1, m + 1);
  a.topRows(m) = j;
  a.row(m) = previous.transpose();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m + 1);
  rhs[m] = 1.0;
  Eigen::VectorXd t = a.fullPivLu().solve(rhs);
  t.normalize();
  if (t.dot(previous) < 0) t = -t;
  return t;
}

bool ContinuationOptions::IsValid(std::string* why) const {
  std::string w;
  if (!(to > from))
    w = "to must exceed from";
  else if (direction != 1 && direction != -1)
    w = "direction must be +1 or -1";
  else if (!(initial_step > 0) || !(min_step > 0) || !(max_step >= initial_step) ||
           !(min_step <= initial_step))
    w = "steps must satisfy 0 < min_step <= initial_step <= max_step";
  else if (max_points < 2)
    w = "max_points must be >= 2";
  else if (max_corrector_iterations < 1)
    w = "max_corrector_iterations must be >= 1";
  else if (!(max_turn_rad > 0))
    w = "max_turn_rad must be > 0";
  else if (!(parameter_fd_step > 0))
    w = "parameter_fd_step must be > 0";
  else if (!shooting.IsValid(&w))
    w = "shooting: " + w;
  if (w.empty()) return true;
  if (why) *why = w;
  return false;
}

namespace {

// The residual F(z) with z = (nodes, p): Pⁿ(x) − x in single shooting, the segments'
// mismatches φ(x_j) − x_{j+1} in multiple shooting; its Jacobian [∂F/∂x | ∂F/∂p] and the
// monodromy.
struct Linearised {
  bool ok = false;
  std::string message;
  Eigen::VectorXd f;
  Eigen::MatrixXd g;  // unknowns × (unknowns + 1)
  Eigen::MatrixXd monodromy;
  double amplification = 1.0;  // the largest ‖Φ_j‖ (single shooting: ‖M‖), at least 1
  std::vector<std::vector<double>> strobe;
  std::vector<std::vector<double>> nodes;
  double drive_period_s = 0.0;
};

// The branch's unknowns are z = (x_0, …, x_{m−1}, p): m = 1 node in single shooting, n·k nodes at
// t = j·nT(p)/m in multiple shooting (ShootingOptions::nodes_per_period = k), so the nodes move
// with the drive period when p is the frequency.
class Continuer {
 public:
  Continuer(const SystemAt& at, int period, std::size_t dimension, const ContinuationOptions& o)
      : at_(at),
        n_(period),
        dim_(long(dimension)),
        m_(o.shooting.nodes_per_period > 0 ? period * o.shooting.nodes_per_period : 1),
        o_(o) {}

  long shots = 0;

  // z from one state x at p: the nodes on the flow from x.
  bool Lift(const std::vector<double>& x, double p, Eigen::VectorXd* z) const {
    z->resize(dim_ * m_ + 1);
    (*z)[dim_ * m_] = p;
    const SweptSystem s = at_(p);
    const double h = n_ * s.drive_period_s / m_;
    std::vector<double> y = x;
    for (int j = 0; j < m_; ++j) {
      z->segment(j * dim_, dim_) = ToEigen(y);
      if (j + 1 == m_) break;
      TrajectoryRequest req;
      req.t0 = j * h;
      req.y0 = y;
      req.t_end = (j + 1) * h;
      const TrajectoryResult r = Integrate(*s.system, req, o_.shooting.solver);
      if (!r.ok()) return false;
      y = r.y_final;
    }
    return true;
  }

  Linearised Evaluate(const Eigen::VectorXd& z) {
    Linearised l;
    const long u = z.size() - 1;  // unknowns besides p: dim_ · m_
    const long d = dim_;
    const double p = z[u];
    const SweptSystem s = at_(p);
    const double span = n_ * s.drive_period_s / m_;
    const double hp = o_.parameter_fd_step * (1.0 + std::abs(p));
    const SweptSystem s2 = at_(p + hp);
    const double span2 = n_ * s2.drive_period_s / m_;
    l.f.resize(u);
    l.g = Eigen::MatrixXd::Zero(u, u + 1);
    l.monodromy = Eigen::MatrixXd::Identity(d, d);
    for (int j = 0; j < m_; ++j) {
      const std::vector<double> x(z.data() + j * d, z.data() + (j + 1) * d);
      l.nodes.push_back(x);
      ++shots;
      FlowWithMonodromy f =
          Flow(*s.system, j * span, x, span, o_.shooting.solver, m_ == 1 ? n_ : 0);
      if (!f.ok) {
        l.message = f.message;
        return l;
      }
      TrajectoryRequest req;
      req.t0 = j * span2;
      req.y0 = x;
      req.t_end = (j + 1) * span2;
      const TrajectoryResult r2 = Integrate(*s2.system, req, o_.shooting.solver);
      if (!r2.ok()) {
        l.message = r2.message;
        return l;
      }
      const long next = ((j + 1) % m_) * d;
      l.f.segment(j * d, d) = ToEigen(f.y) - z.segment(next, d);
      l.g.block(j * d, j * d, d, d) += f.phi;
      l.g.block(j * d, next, d, d) -= Eigen::MatrixXd::Identity(d, d);
      l.g.block(j * d, u, d, 1) = (ToEigen(r2.y_final) - ToEigen(f.y)) / hp;
      l.monodromy = f.phi * l.monodromy;
      l.amplification = std::max(l.amplification, Amplification(f.phi));
      if (m_ == 1) {
        l.strobe = {x};
        for (int k = 0; k + 1 < n_; ++k) l.strobe.push_back(f.at_periods[std::size_t(k)]);
      }
    }
    if (m_ > 1)
      for (int k = 0; k < n_; ++k) l.strobe.push_back(l.nodes[std::size_t(k * (m_ / n_))]);
    l.ok = true;
    l.drive_period_s = s.drive_period_s;
    return l;
  }

  // Newton on F(z) = 0, τ·(z − anchor) = s from anchor + s τ. On success *lin is at the result.
  bool Correct(const Eigen::VectorXd& anchor, const Eigen::VectorXd& tau, double s,
               Eigen::VectorXd* z, Linearised* lin, int* iterations) {
    const long d = anchor.size() - 1;
    *z = anchor + s * tau;
    for (int it = 0; it < o_.max_corrector_iterations; ++it) {
      *lin = Evaluate(*z);
      if (!lin->ok) return false;
      const double scale = (1.0 + z->head(d).norm()) * lin->amplification;
      const double arc = tau.dot(*z - anchor) - s;
      const bool absolute = Absolute(*lin);
      if (absolute && lin->f.norm() < o_.shooting.tolerance * scale && std::abs(arc) < 1e-10) {
        *iterations = it;
        return true;
      }
      Eigen::MatrixXd a(d + 1, d + 1);
      a.topRows(d) = lin->g;
      a.row(d) = tau.transpose();
      Eigen::VectorXd rhs(d + 1);
      rhs.head(d) = -lin->f;
      rhs[d] = -arc;
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
      if (lu.rank() < d + 1) return false;
      Eigen::VectorXd dz = lu.solve(rhs);
      if (!dz.allFinite()) return false;
      // An unstable orbit amplifies the integration error of F by |μ|: where the residual
      // cannot fall below the tolerance, a Newton step below it is convergence (at z, where lin
      // was evaluated), provided the residual is within 10³ of the tolerance.
      if (absolute && dz.norm() < o_.shooting.tolerance * scale &&
          lin->f.norm() < 1e3 * o_.shooting.tolerance * scale && std::abs(arc) < 1e-8) {
        *iterations = it;
        return true;
      }
      *z += dz;
      if (z->size() > 0 && !std::isfinite((*z)[d])) return false;
    }
    *lin = Evaluate(*z);
    if (!lin->ok) return false;
    *iterations = o_.max_corrector_iterations;
    return Absolute(*lin) &&
           lin->f.norm() < o_.shooting.tolerance * (1.0 + z->head(d).norm()) * lin->amplification;
  }

  // The absolute bound on the residual (ShootingOptions::max_residual), where one is set: the
  // tolerance scaled by ‖Φ‖ alone would excuse any residual where a segment stretches strongly.
  bool Absolute(const Linearised& lin) const {
    return o_.shooting.max_residual <= 0 || lin.f.norm() < o_.shooting.max_residual;
  }

  BranchPoint MakePoint(const Eigen::VectorXd& z, const Linearised& lin, const Eigen::VectorXd& tau,
                        double arclength) {
    const long d = z.size() - 1;
    const SweptSystem s = at_(z[d]);
    BranchPoint b;
    b.parameter = z[d];
    b.tangent_parameter = tau[d];
    b.arclength = arclength;
    PeriodicOrbit& o = b.orbit;
    o.ok = true;
    o.period = n_;
    o.drive_period_s = lin.drive_period_s;
    o.state = ToStd(z.head(dim_));
    o.strobe = lin.strobe;
    o.monodromy = lin.monodromy;
    o.residual = lin.f.norm();
    Finish(*s.system, o_.shooting, lin.nodes, &o);
    Tests(lin.monodromy, o.multipliers, &b);
    return b;
  }

  static void Tests(const Eigen::MatrixXd& m, const std::vector<std::complex<double>>& mu,
                    BranchPoint* b) {
    const long d = m.rows();
    const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(d, d);
    b->test_fold = (m - eye).determinant();
    b->test_period_doubling = (m + eye).determinant();
    std::complex<double> ns = 1.0;
    for (std::size_t i = 0; i < mu.size(); ++i)
      for (std::size_t j = i + 1; j < mu.size(); ++j) ns *= mu[i] * mu[j] - 1.0;
    b->test_neimark_sacker = ns.real();
  }

  const SystemAt& at_;
  int n_;
  long dim_;
  int m_;
  const ContinuationOptions& o_;
};

double TestOf(const BranchPoint& b, int which) {
  return which == 0 ? b.test_fold : which == 1 ? b.test_period_doubling : b.test_neimark_sacker;
}

bool HasComplexPairNearCircle(const std::vector<std::complex<double>>& mu) {
  for (const auto& m : mu)
    if (std::abs(m.imag()) > 1e-6 && std::abs(std::abs(m) - 1.0) < 1e-2) return true;
  return false;
}

bool HasMultiplierNear(const std::vector<std::complex<double>>& mu, double target) {
  for (const auto& m : mu)
    if (std::abs(m - target) < 0.05) return true;
  return false;
}

// Continues from the converged point z (lin: its linearisation) along the tangent oriented by
// `guide`, appending points and events to *res.
void Follow(Continuer* c, Eigen::VectorXd z, Linearised lin, const Eigen::VectorXd& guide,
            const ContinuationOptions& o, ContinuationResult* res) {
  const long d = z.size() - 1;
  Eigen::VectorXd tau = ArclengthTangent(lin.g, guide);
  double arclength = 0.0;
  const Eigen::VectorXd z_start = z;
  res->points.push_back(c->MakePoint(z, lin, tau, arclength));
  double ds = o.initial_step;
  std::vector<double> gaps;  // collapse_period > 0: ‖x_n − x_0‖ along the branch
  res->end_reason = "max points";
  while (static_cast<int>(res->points.size()) < o.max_points) {
    Eigen::VectorXd zn;
    Linearised ln;
    int iterations = 0;
    bool accepted = false;
    Eigen::VectorXd taun;
    while (ds >= o.min_step) {
      if (c->Correct(z, tau, ds, &zn, &ln, &iterations)) {
        taun = ArclengthTangent(ln.g, tau);
        const double turn = std::acos(std::clamp(taun.dot(tau), -1.0, 1.0));
        if (turn <= o.max_turn_rad || ds <= 2 * o.min_step) {
          accepted = true;
          break;
        }
      }
      ds *= 0.5;
    }
    if (!accepted) {
      res->end_reason = "step below min_step";
      break;
    }
    const double step_taken = ds;
    arclength += step_taken;
    BranchPoint b = c->MakePoint(zn, ln, taun, arclength);
    const BranchPoint& a = res->points.back();
    // Test functions: a sign change between a and b is an event, located on this step.
    for (int which = 0; which < 3; ++which) {
      const double ta = TestOf(a, which), tb = TestOf(b, which);
      if (!(ta * tb < 0)) continue;
      if (std::abs(ta) < o.noise_floor && std::abs(tb) < o.noise_floor) continue;
      BranchEvent e;
      e.after_point = static_cast<int>(res->points.size()) - 1;
      // Illinois regula falsi on the arclength s in [0, step_taken] from a along τ_a.
      double s_lo = 0.0, s_hi = step_taken, f_lo = ta, f_hi = tb;
      int side = 0;
      BranchPoint best = std::abs(ta) < std::abs(tb) ? a : b;
      double best_s = std::abs(ta) < std::abs(tb) ? 0.0 : step_taken;
      bool failed = false;
      const Eigen::VectorXd za = z;  // point a
      for (int k = 0; k < 60 && o.locate && s_hi - s_lo > o.locate_tolerance; ++k) {
        const double sm = (s_lo * f_hi - s_hi * f_lo) / (f_hi - f_lo);
        Eigen::VectorXd zm;
        Linearised lm;
        int its = 0;
        if (!c->Correct(za, tau, sm, &zm, &lm, &its)) {
          failed = true;
          break;
        }
        BranchPoint m = c->MakePoint(zm, lm, ArclengthTangent(lm.g, tau), a.arclength + sm);
        const double fm = TestOf(m, which);
        best = m;
        best_s = sm;
        if (fm == 0.0) break;
        if (fm * f_lo < 0) {
          s_hi = sm, f_hi = fm;
          if (side == -1) f_lo *= 0.5;
          side = -1;
        } else {
          s_lo = sm, f_lo = fm;
          if (side == +1) f_hi *= 0.5;
          side = +1;
        }
        if (std::abs(fm) < 1e-13) break;
      }
      (void)best_s;
      e.located = o.locate && !failed;
      e.parameter = best.parameter;
      e.orbit = best.orbit;
      e.test_value = TestOf(best, which);
      if (which == 0)
        e.kind = (a.tangent_parameter * b.tangent_parameter < 0) ? "fold" : "branch_point";
      else if (which == 1)
        e.kind = "period_doubling";
      else
        e.kind = "neimark_sacker";
      if (which == 2 && !HasComplexPairNearCircle(best.orbit.multipliers)) continue;
      // A sign change that is not a multiplier at ±1 (a jump of the test function through a
      // multiplier at infinity, or a bracket spanning two sheets) is no bifurcation.
      if (which < 2 && !HasMultiplierNear(best.orbit.multipliers, which == 0 ? 1.0 : -1.0))
        continue;
      res->events.push_back(std::move(e));
    }
    res->points.push_back(std::move(b));
    z = zn;
    tau = taun;
    const PeriodicOrbit& last = res->points.back().orbit;
    if (!last.multipliers.empty() && std::abs(last.multipliers.front()) > o.max_multiplier) {
      res->end_reason = "multiplier above max_multiplier";
      break;
    }
    if (z[d] < o.from || z[d] > o.to) {
      res->end_reason = "parameter bound";
      break;
    }
    if (res->points.size() > 10 && (z - z_start).norm() < 0.5 * ds) {
      res->end_reason = "closed loop";
      break;
    }
    // A period-2n branch from a period doubling ends where it rejoins a period-n orbit (the far
    // end of a bubble): its strobe points n periods apart come together, below collapse_distance
    // or, where a step passes through the crossing onto the orbit's shifted copy, to a minimum
    // below 20 times it.
    if (o.collapse_period > 0 && static_cast<int>(last.strobe.size()) > o.collapse_period) {
      const double gap = Distance(last.strobe[std::size_t(o.collapse_period)], last.strobe[0]);
      const bool minimum = gaps.size() >= 2 && gaps.back() < gaps[gaps.size() - 2] &&
                           gap > gaps.back() && gaps.back() < 20 * o.collapse_distance;
      gaps.push_back(gap);
      if (gap < o.collapse_distance || minimum) {
        res->end_reason = "rejoined the period-" + std::to_string(o.collapse_period) + " orbit";
        break;
      }
    }
    // Newton from the predictor typically needs 2–3 iterations; more means the step is long.
    if (iterations <= 3)
      ds = std::min(o.max_step, ds * 1.5);
    else if (iterations >= 6)
      ds = std::max(o.min_step, ds * 0.7);
  }
  res->shots = c->shots;
  res->ok = true;
}

}  // namespace

ContinuationResult ContinueOrbit(const SystemAt& at, double p0, const PeriodicOrbit& start,
                                 const ContinuationOptions& o) {
  ContinuationResult res;
  res.period = start.period;
  std::string why;
  if (!o.IsValid(&why)) {
    res.message = "invalid continuation options: " + why;
    return res;
  }
  const SweptSystem s0 = at(p0);
  const PeriodicOrbit first =
      ShootPeriodicOrbit(*s0.system, s0.drive_period_s, 0.0, start.period, start.state, o.shooting);
  if (!first.ok) {
    res.message = "the starting orbit did not converge: " + first.message;
    return res;
  }
  res.period = first.period;
  Continuer c(at, first.period, first.state.size(), o);
  Eigen::VectorXd z;
  if (!c.Lift(first.state, p0, &z)) {
    res.message = "the starting orbit's nodes could not be integrated";
    return res;
  }
  const long d = z.size() - 1;
  Linearised lin = c.Evaluate(z);
  if (!lin.ok) {
    res.message = "the starting orbit's linearisation failed: " + lin.message;
    return res;
  }
  Eigen::VectorXd guide = Eigen::VectorXd::Zero(d + 1);
  guide[d] = o.direction;
  Follow(&c, z, lin, guide, o, &res);
  return res;
}

BranchSwitch SwitchAtPeriodDoubling(const SystemAt& at, const BranchEvent& pd,
                                    const ContinuationOptions& o, double offset) {
  BranchSwitch sw;
  sw.from_period = pd.orbit.period;
  sw.parameter = pd.parameter;
  std::string why;
  if (!o.IsValid(&why)) {
    sw.message = "invalid continuation options: " + why;
    return sw;
  }
  const int n = pd.orbit.period;
  if (2 * n > kMaxOrbitPeriod) {
    sw.message = "period " + std::to_string(2 * n) + " exceeds " + std::to_string(kMaxOrbitPeriod);
    return sw;
  }
  const long d = pd.orbit.monodromy.rows();
  if (d == 0 || pd.orbit.state.size() != std::size_t(d) || !(offset > 0)) {
    sw.message = "the period doubling has no monodromy (or the offset is not > 0)";
    return sw;
  }
  // v: the eigenvector of the multiplier nearest −1 (real at a period doubling).
  const Eigen::EigenSolver<Eigen::MatrixXd> es(pd.orbit.monodromy);
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < es.eigenvalues().size(); ++i)
    if (std::abs(es.eigenvalues()[i] + 1.0) < std::abs(es.eigenvalues()[best] + 1.0)) best = i;
  sw.multiplier = es.eigenvalues()[best];
  Eigen::VectorXd v = es.eigenvectors().col(best).real();
  if (!(v.norm() > 0) || std::abs(sw.multiplier + 1.0) > 0.1) {
    sw.message = "no multiplier near −1 at the period doubling";
    return sw;
  }
  v.normalize();
  sw.direction = ToStd(v);
  // The period-2n branch crosses the period-n orbit at the doubling with the tangent (v, 0):
  // predictor z_pd + s (v, 0), corrector on P²ⁿ(x) − x = 0 with v·(x − x_pd) = s, so the
  // parameter is solved for (sub- and supercritical alike) and the corrector is regular.
  Continuer c(at, 2 * n, std::size_t(d), o);
  Eigen::VectorXd anchor, tau;
  if (o.shooting.nodes_per_period == 0) {
    anchor.resize(d + 1);
    tau = Eigen::VectorXd::Zero(d + 1);
    anchor.head(d) = ToEigen(pd.orbit.state);
    anchor[d] = pd.parameter;
    tau.head(d) = v;
  } else {
    // Multiple shooting: the nodes of x_pd and of x_pd + εv along the flow, so that τ carries v
    // to every node.
    constexpr double kEps = 1e-6;
    Eigen::VectorXd moved;
    if (!c.Lift(pd.orbit.state, pd.parameter, &anchor) ||
        !c.Lift(ToStd(ToEigen(pd.orbit.state) + kEps * v), pd.parameter, &moved)) {
      sw.message = "the nodes at the period doubling could not be integrated";
      return sw;
    }
    tau = (moved - anchor) / kEps;
    tau[tau.size() - 1] = 0.0;
    tau.normalize();
  }
  for (const double s : {offset, 0.5 * offset, 2 * offset, 0.25 * offset}) {
    Eigen::VectorXd z;
    Linearised lin;
    int iterations = 0;
    if (!c.Correct(anchor, tau, s, &z, &lin, &iterations)) continue;
    // A genuine period-2n orbit: its strobe points n periods apart differ (by about 2s).
    if (lin.strobe.size() <= std::size_t(n) ||
        Distance(lin.strobe[std::size_t(n)], lin.strobe[0]) < 0.5 * s) {
      continue;
    }
    sw.offset = s;
    ContinuationOptions bo = o;
    bo.collapse_period = n;
    bo.collapse_distance = 0.5 * s;
    sw.branch.period = 2 * n;
    Follow(&c, z, lin, tau, bo, &sw.branch);
    sw.branch.shots = c.shots;
    // Where the branch meets a period-n orbit (its start, a bubble's far end) a multiplier of
    // P²ⁿ is +1 by the crossing itself: no fold or branch point of the period-2n orbits.
    std::erase_if(sw.branch.events, [&](const BranchEvent& e) {
      return (e.kind == "fold" || e.kind == "branch_point") &&
             e.orbit.strobe.size() > std::size_t(n) &&
             Distance(e.orbit.strobe[std::size_t(n)], e.orbit.strobe[0]) <
                 20 * bo.collapse_distance;
    });
    sw.ok = true;
    return sw;
  }
  sw.message = "no period-" + std::to_string(2 * n) + " orbit converged from the doubling at " +
               std::to_string(pd.parameter);
  sw.branch.shots = c.shots;
  return sw;
}

bool CascadeOptions::IsValid(std::string* why) const {
  std::string w;
  if (levels < 0 || levels > 3)
    w = "levels must be in 0..3";
  else if (max_switches_per_level < 1)
    w = "max_switches_per_level must be >= 1";
  else if (!(offset > 0))
    w = "offset must be > 0";
  else if (!(same_point_tolerance > 0))
    w = "same_point_tolerance must be > 0";
  if (w.empty()) return true;
  if (why) *why = w;
  return false;
}

std::vector<CascadeBranch> FollowCascade(const SystemAt& at, const ContinuationResult& root,
                                         const ContinuationOptions& o, const CascadeOptions& co) {
  std::vector<CascadeBranch> out;
  if (!co.IsValid(nullptr) || !root.ok) return out;
  // Branches of the previous level: -1 is the root.
  std::vector<int> previous = {-1};
  for (int level = 1; level <= co.levels; ++level) {
    std::vector<int> current;
    int switches = 0;
    for (const int parent : previous) {
      // A copy: `out` grows below.
      const std::vector<BranchEvent> events =
          parent < 0 ? root.events : out[std::size_t(parent)].sw.branch.events;
      const int period = parent < 0 ? root.period : out[std::size_t(parent)].sw.branch.period;
      if (2 * period > kMaxOrbitPeriod) continue;
      for (std::size_t k = 0; k < events.size() && switches < co.max_switches_per_level; ++k) {
        const BranchEvent& e = events[k];
        if (e.kind != "period_doubling") continue;
        // The far end of a bubble already followed from this parent (its branch rejoined the
        // parent there) or a doubling already switched at: the same period-2n branch.
        const bool known = std::any_of(out.begin(), out.end(), [&](const CascadeBranch& b) {
          if (b.parent != parent) return false;
          const double tol = co.same_point_tolerance * (1.0 + std::abs(e.parameter));
          if (std::abs(b.sw.parameter - e.parameter) < tol) return true;
          // A bubble's far end: the branch rejoined the parent there (within a step of it, close
          // to the doubling's orbit).
          const auto& pts = b.sw.branch.points;
          if (b.sw.branch.end_reason.rfind("rejoined", 0) != 0 || pts.empty()) return false;
          for (std::size_t i = pts.size() >= 2 ? pts.size() - 2 : 0; i < pts.size(); ++i) {
            if (std::abs(pts[i].parameter - e.parameter) > 1e-3 * (1.0 + std::abs(e.parameter)))
              continue;
            for (const auto& x : pts[i].orbit.strobe)
              for (const auto& y : e.orbit.strobe)
                if (Distance(x, y) < 20 * b.sw.offset) return true;
          }
          return false;
        });
        if (known) continue;
        CascadeBranch b;
        b.level = level;
        b.parent = parent;
        b.parent_event = int(k);
        b.sw = SwitchAtPeriodDoubling(at, e, o, co.offset);
        ++switches;
        out.push_back(std::move(b));
        if (out.back().sw.ok) current.push_back(int(out.size()) - 1);
      }
    }
    previous = current;
    if (previous.empty()) break;
  }
  return out;
}

std::string BranchEventName(const std::string& kind) {
  if (kind == "fold") return "fold";
  if (kind == "branch_point") return "branch point";
  if (kind == "period_doubling") return "period doubling";
  if (kind == "neimark_sacker") return "Neimark–Sacker";
  return kind;
}

const PeriodicOrbit* StartingOrbit(const std::vector<PeriodicOrbit>& orbits) {
  if (orbits.empty()) return nullptr;
  for (const PeriodicOrbit& q : orbits)
    if (q.stable) return &q;
  return &orbits.front();
}

JoinedBranch JoinBranches(const ContinuationResult& down, const ContinuationResult& up) {
  JoinedBranch b;
  for (auto it = down.points.rbegin(); it != down.points.rend(); ++it)
    if (std::next(it) != down.points.rend()) b.points.push_back(&*it);
  for (const BranchPoint& p : up.points) b.points.push_back(&p);
  for (auto it = down.events.rbegin(); it != down.events.rend(); ++it) b.events.push_back(&*it);
  for (const BranchEvent& e : up.events) b.events.push_back(&e);
  return b;
}

BranchCoverage CoverageOf(const std::vector<const BranchPoint*>& points) {
  BranchCoverage c;
  c.from = c.to = std::numeric_limits<double>::quiet_NaN();
  for (const BranchPoint* b : points) {
    c.stable_points += b->orbit.stable;
    c.from = std::isnan(c.from) ? b->parameter : std::min(c.from, b->parameter);
    c.to = std::isnan(c.to) ? b->parameter : std::max(c.to, b->parameter);
  }
  return c;
}

BranchCoverage CoverageOf(const std::vector<BranchPoint>& points) {
  std::vector<const BranchPoint*> p;
  for (const BranchPoint& b : points) p.push_back(&b);
  return CoverageOf(p);
}

DiagramDoublings DoublingsOfDiagram(const std::vector<double>& branch,
                                    const std::vector<double>& value,
                                    const std::vector<double>& period_code) {
  DiagramDoublings out;
  out.sweep_step = std::numeric_limits<double>::quiet_NaN();
  const auto name = [](double b) { return b == 0 ? "fixed" : b == 1 ? "up" : "down"; };
  for (std::size_t k = 0; k + 1 < value.size(); ++k) {
    if (branch[k] != branch[k + 1]) continue;
    if (std::isnan(out.sweep_step)) out.sweep_step = value[k + 1] - value[k];
    const int c0 = int(period_code[k]), c1 = int(period_code[k + 1]);
    const double mid = 0.5 * (value[k] + value[k + 1]);
    if (c0 >= 1 && c0 <= 5 && c1 == 2 * c0) out.doublings.push_back({mid, c0, name(branch[k])});
    if (c1 >= 1 && c1 <= 5 && c0 == 2 * c1) out.doublings.push_back({mid, c1, name(branch[k])});
  }
  return out;
}

DoublingComparison CompareDoublings(const std::vector<std::pair<int, const BranchEvent*>>& events,
                                    const DiagramDoublings& diagram) {
  DoublingComparison out;
  const double step = diagram.sweep_step;
  std::vector<std::pair<int, double>> seen;
  for (const auto& item : events) {
    // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
    const int index = item.first;
    const BranchEvent* e = item.second;
    if (e->kind != "period_doubling") continue;
    const double p = e->parameter;
    if (std::any_of(seen.begin(), seen.end(), [&](const std::pair<int, double>& q) {
          return q.first == index && std::abs(q.second - p) < 1e-5 * (1.0 + std::abs(p));
        }))
      continue;
    seen.emplace_back(index, p);
    const DiagramDoubling* best = nullptr;
    for (const DiagramDoubling& d : diagram.doublings)
      if (d.from_period == e->orbit.period &&
          (!best || std::abs(d.value - p) < std::abs(best->value - p)))
        best = &d;
    DoublingMatch m;
    m.branch = index;
    m.parameter = p;
    m.period = e->orbit.period;
    if (best) {
      m.matched = true;
      m.brute_force = best->value;
      m.brute_force_branch = best->branch;
      m.difference = p - best->value;
      m.within_step = std::abs(p - best->value) <= step;
      ++out.compared;
      out.within_step += m.within_step;
    }
    out.matches.push_back(m);
  }
  return out;
}

ClassCheckSelection SelectClassChecks(const BifurcationResult& r, int max_checks) {
  ClassCheckSelection s;
  for (std::size_t b = 0; b < r.branches.size(); ++b)
    for (std::size_t k = 0; k < r.branches[b].points.size(); ++k) {
      const BifurcationPoint& q = r.branches[b].points[k];
      if (!q.ok) continue;
      const bool agrees = LyapunovAgreesWithPeriod(q.period_code, q.lyapunov_per_s);
      if (q.period_code >= 1 && q.period_code <= kMaxOrbitPeriod && agrees) {
        ++s.robust_periodic;
        if (static_cast<int>(s.robust.size()) < max_checks) s.robust.push_back({b, k});
      }
      if (agrees) continue;
      if (q.period_code == 0) {
        ++s.unstable_rest;
        continue;
      }
      ++s.disagreeing;
      if (static_cast<int>(s.candidates.size()) < max_checks) s.candidates.push_back({b, k});
    }
  return s;
}

ConfirmationTally TallyConfirmations(const std::vector<ClassCheck>& confirmations) {
  ConfirmationTally t;
  for (const ClassCheck& c : confirmations) {
    if (!c.converged) {
      ++t.not_converged;
      continue;
    }
    if (!c.stable) {
      ++t.unstable;
      continue;
    }
    ++t.stable;
    t.shorter_period += c.orbit_period != c.code;
    t.largest_multiplier = std::max(t.largest_multiplier, c.max_multiplier);
  }
  return t;
}

RefinedDiagram ApplyClassChecks(const BifurcationResult& r,
                                const std::vector<DiagramPointRef>& checked,
                                const std::vector<ClassCheck>& checks) {
  RefinedDiagram out;
  out.diagram = r;
  for (std::size_t i = 0; i < checked.size(); ++i) {
    const ClassCheck& c = checks[i];
    BifurcationPoint& q = out.diagram.branches[checked[i].branch].points[checked[i].point];
    out.changed += c.refined_code != q.period_code;
    out.stable_orbit +=
        c.converged && c.stable && !LyapunovAgreesWithPeriod(c.refined_code, q.lyapunov_per_s);
    const std::string key = c.outcome.rfind("settles on period", 0) == 0
                                ? std::string("settles on a stable orbit")
                                : c.outcome;
    ++out.outcomes[key];
    q.period_code = c.refined_code;
  }
  return out;
}

std::vector<OrbitsOfPeriod> OrbitsPerPeriod(const OrbitSearchResult& r, int max_period) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<OrbitsOfPeriod> out;
  for (int n = 1; n <= max_period; ++n) {
    OrbitsOfPeriod p;
    p.period = n;
    double lo = kNaN, hi = kNaN;
    for (const PeriodicOrbit& q : r.orbits) {
      if (q.period != n) continue;
      ++p.orbits;
      p.unstable += !q.stable;
      const double mu = q.multipliers.empty() ? kNaN : std::abs(q.multipliers.front());
      lo = std::isnan(lo) ? mu : std::min(lo, mu);
      hi = std::isnan(hi) ? mu : std::max(hi, mu);
      p.max_residual = std::max(p.max_residual, q.residual);
    }
    for (const OrbitGuess& g : r.guesses) p.guesses += g.period == n;
    p.min_abs_multiplier = lo;
    p.max_abs_multiplier = hi;
    out.push_back(p);
  }
  return out;
}

NearestOrbit OrbitNearest(const std::vector<PeriodicOrbit>& orbits,
                          const std::vector<double>& point) {
  NearestOrbit n;
  for (const PeriodicOrbit& o : orbits)
    for (const auto& x : o.strobe) {
      const double dist = std::hypot(x[0] - point[0], x[1] - point[1]);
      if (!n.orbit || dist < n.distance) n.orbit = &o, n.distance = dist;
    }
  return n;
}

BranchSimulationCheck CompareSimulationsWithBranch(const std::vector<double>& a,
                                                   const std::vector<double>& t,
                                                   const BranchStretches& b, double tolerance_rad) {
  BranchSimulationCheck out;
  out.tolerance_rad = tolerance_rad;
  const std::vector<double>&im = b.parameter, &th = b.value, &st = b.stable, &bi = b.branch;
  for (std::size_t k = 0; k < a.size() && k < t.size(); ++k) {
    if (!std::isfinite(t[k])) continue;
    double best = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t j = 0; j + 1 < im.size(); ++j) {
      if (bi[j] != bi[j + 1] || st[j] < 0.5 || st[j + 1] < 0.5) continue;
      const double lo = std::min(im[j], im[j + 1]), hi = std::max(im[j], im[j + 1]);
      if (a[k] < lo || a[k] > hi) continue;
      const double u = hi > lo ? (a[k] - im[j]) / (im[j + 1] - im[j]) : 0.0;
      const double v = th[j] + u * (th[j + 1] - th[j]);
      if (!(std::abs(v - t[k]) >= std::abs(best - t[k]))) best = v;
    }
    if (!std::isfinite(best)) continue;
    const double d = std::abs(best - t[k]);
    if (d <= tolerance_rad) {
      ++out.on_branch;
      out.largest_difference_on_branch_rad = std::max(out.largest_difference_on_branch_rad, d);
    }
    out.values.push_back({a[k], t[k], best});
  }
  return out;
}

}  // namespace magpend
