#include "core/analysis/bifurcation_curve.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include "core/analysis/periodic_orbit.hpp"

namespace magpend {

std::string CurveKindName(CurveKind k) {
  return k == CurveKind::kFold ? "fold" : "period_doubling";
}

bool CurveOptions::IsValid(std::string* why) const {
  std::string w;
  if (!(to[0] > from[0] && to[1] > from[1]))
    w = "the parameter box needs to > from in both parameters";
  else if (!(initial_step > 0) || !(min_step > 0) || !(max_step >= initial_step) ||
           !(initial_step >= min_step))
    w = "steps must satisfy 0 < min_step <= initial_step <= max_step";
  else if (max_points < 2)
    w = "max_points must be >= 2";
  else if (max_corrector_iterations < 1)
    w = "max_corrector_iterations must be >= 1";
  else if (stall_points < 0 || !(stall_distance >= 0))
    w = "stall_points and stall_distance must be >= 0";
  else if (!(max_turn_rad > 0) || !(fd_step > 0) || !(tolerance > 0) || !(max_residual > 0) ||
           !(max_multiplier > 1))
    w = "max_turn_rad, fd_step, tolerance and max_residual must be > 0, max_multiplier > 1";
  else if (!solver.IsValid(&w))
    w = "solver: " + w;
  if (w.empty()) return true;
  if (why) *why = w;
  return false;
}

namespace {

// The extended residual G(z) = (Pⁿ(x) − x, g) at z = (x, p1, p2), with the monodromy.
struct Extended {
  bool ok = false;
  std::string message;
  Eigen::VectorXd f;  // Pⁿ(x) − x
  double g = 0.0;
  Eigen::MatrixXd m;  // monodromy

  [[nodiscard]] Eigen::VectorXd G() const {
    Eigen::VectorXd r(f.size() + 1);
    r.head(f.size()) = f;
    r[f.size()] = g;
    return r;
  }
};

class CurveFollower {
 public:
  CurveFollower(const SystemAt2& at, CurveKind kind, int period, const CurveOptions& o)
      : at_(at), kind_(kind), n_(period), o_(o) {}

  long shots = 0;

  Extended Evaluate(const Eigen::VectorXd& z) {
    Extended e;
    const long d = z.size() - 2;
    const SweptSystem s = at_(z[d], z[d + 1]);
    const std::vector<double> x(z.data(), z.data() + d);
    ++shots;
    const FlowWithMonodromy f = Flow(*s.system, 0.0, x, n_ * s.drive_period_s, o_.solver);
    if (!f.ok) {
      e.message = f.message;
      return e;
    }
    e.ok = true;
    e.f = Eigen::Map<const Eigen::VectorXd>(f.y.data(), d) - z.head(d);
    e.m = f.phi;
    const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(d, d);
    e.g = kind_ == CurveKind::kFold ? (e.m - eye).determinant() : (e.m + eye).determinant();
    return e;
  }

  // The (d + 1) × (d + 2) Jacobian of G at z (e: G at z), by forward differences of the flow and
  // of M in every unknown but the block M − I.
  bool Jacobian(const Eigen::VectorXd& z, const Extended& e, Eigen::MatrixXd* j, std::string* why) {
    const long d = z.size() - 2;
    j->resize(d + 1, d + 2);
    j->topLeftCorner(d, d) = e.m - Eigen::MatrixXd::Identity(d, d);
    for (long c = 0; c < d + 2; ++c) {
      const double h = o_.fd_step * (1.0 + std::abs(z[c]));
      Eigen::VectorXd zc = z;
      zc[c] += h;
      const Extended ec = Evaluate(zc);
      if (!ec.ok) {
        *why = ec.message;
        return false;
      }
      if (c >= d) j->block(0, c, d, 1) = (ec.f - e.f) / h;  // x columns: the exact M − I
      (*j)(d, c) = (ec.g - e.g) / h;
    }
    return true;
  }

  [[nodiscard]] bool Converged(const Eigen::VectorXd& z, const Extended& e) const {
    const long d = z.size() - 2;
    const double amp = std::max(1.0, e.m.norm());
    return e.f.norm() < o_.tolerance * (1.0 + z.head(d).norm()) * amp &&
           e.f.norm() < o_.max_residual && std::abs(e.g) < o_.tolerance * (1.0 + amp * amp);
  }

  // Chord Newton on G(z) = 0, τ·(z − anchor) = s from anchor + s τ with the Jacobian j (renewed
  // when the residual does not halve). On success *e is G at *z.
  bool Correct(const Eigen::VectorXd& anchor, const Eigen::VectorXd& tau, double s,
               Eigen::MatrixXd j, Eigen::VectorXd* z, Extended* e, int* iterations) {
    const long m = j.rows();
    *z = anchor + s * tau;
    double last = std::numeric_limits<double>::infinity();
    for (int it = 0; it <= o_.max_corrector_iterations; ++it) {
      *e = Evaluate(*z);
      if (!e->ok) return false;
      const double arc = tau.dot(*z - anchor) - s;
      if (Converged(*z, *e) && std::abs(arc) < 1e-10) {
        *iterations = it;
        return true;
      }
      if (it == o_.max_corrector_iterations) break;
      const double size = e->G().norm() + std::abs(arc);
      if (it > 0 && size > 0.5 * last) {
        std::string why;
        if (!Jacobian(*z, *e, &j, &why)) return false;
      }
      last = size;
      Eigen::MatrixXd a(m + 1, m + 1);
      a.topRows(m) = j;
      a.row(m) = tau.transpose();
      Eigen::VectorXd rhs(m + 1);
      rhs.head(m) = -e->G();
      rhs[m] = -arc;
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
      if (lu.rank() < m + 1) return false;
      const Eigen::VectorXd dz = lu.solve(rhs);
      if (!dz.allFinite()) return false;
      // An unstable orbit amplifies the integration error by |μ|: a Newton step below the
      // tolerance is convergence where the residual is within 10³ of it.
      if (dz.norm() < o_.tolerance * (1.0 + z->norm())) {
        const double amp = std::max(1.0, e->m.norm());
        if (e->f.norm() < 1e3 * o_.tolerance * (1.0 + z->norm()) * amp &&
            e->f.norm() < o_.max_residual &&
            std::abs(e->g) < 1e3 * o_.tolerance * (1.0 + amp * amp) && std::abs(arc) < 1e-8) {
          *iterations = it;
          return true;
        }
      }
      *z += dz;
    }
    return false;
  }

  CurvePoint MakePoint(const Eigen::VectorXd& z, const Extended& e, double arclength) const {
    const long d = z.size() - 2;
    CurvePoint q;
    q.p = {z[d], z[d + 1]};
    q.state.assign(z.data(), z.data() + d);
    q.multipliers = FloquetMultipliers(e.m);
    q.residual = e.f.norm();
    q.test = e.g;
    q.arclength = arclength;
    const double critical = kind_ == CurveKind::kFold ? 1.0 : -1.0;
    double far = -1.0;
    for (const auto& mu : q.multipliers)
      if (std::abs(mu - critical) > far) {
        far = std::abs(mu - critical);
        q.other_modulus = std::abs(mu);
      }
    return q;
  }

  const SystemAt2& at_;
  CurveKind kind_;
  int n_;
  const CurveOptions& o_;
};

}  // namespace

BifurcationCurve ContinueBifurcationCurve(const SystemAt2& at, CurveKind kind, int period,
                                          std::array<double, 2> p, const std::vector<double>& x,
                                          int direction, const CurveOptions& o) {
  BifurcationCurve res;
  res.kind = kind;
  res.period = period;
  std::string why;
  if (!o.IsValid(&why)) {
    res.message = "invalid curve options: " + why;
    return res;
  }
  if (period < 1 || period > kMaxOrbitPeriod || x.empty()) {
    res.message = "a curve needs an orbit of period 1..10 and a state";
    return res;
  }
  CurveFollower c(at, kind, period, o);
  const long d = static_cast<long>(x.size());
  Eigen::VectorXd z(d + 2);
  z.head(d) = Eigen::Map<const Eigen::VectorXd>(x.data(), d);
  z[d] = p[0];
  z[d + 1] = p[1];

  // Onto the curve with p2 held: Newton in (x, p1) on G = 0.
  Extended e;
  Eigen::MatrixXd j;
  bool on = false;
  for (int it = 0; it < 20; ++it) {
    e = c.Evaluate(z);
    if (!e.ok) {
      res.message = "the start's integration failed: " + e.message;
      return res;
    }
    if (c.Converged(z, e)) {
      on = true;
      break;
    }
    if (!c.Jacobian(z, e, &j, &why)) {
      res.message = "the start's Jacobian failed: " + why;
      return res;
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(j.leftCols(d + 1));
    if (lu.rank() < d + 1) {
      res.message = "the start's Jacobian in (x, p1) is singular";
      return res;
    }
    const Eigen::VectorXd dz = lu.solve(-e.G());
    if (!dz.allFinite()) break;
    z.head(d + 1) += dz;
  }
  if (!on) {
    res.message = "the start did not converge onto the " + CurveKindName(kind) + " curve";
    res.shots = c.shots;
    return res;
  }
  if (!c.Jacobian(z, e, &j, &why)) {
    res.message = "the start's Jacobian failed: " + why;
    return res;
  }
  Eigen::VectorXd guide = Eigen::VectorXd::Zero(d + 2);
  guide[d + 1] = direction >= 0 ? 1.0 : -1.0;
  Eigen::VectorXd tau = ArclengthTangent(j, guide);
  if (std::abs(tau[d + 1]) < 1e-3) {  // the curve runs along p1 here: orient by p1
    guide.setZero();
    guide[d] = direction >= 0 ? 1.0 : -1.0;
    tau = ArclengthTangent(j, guide);
  }
  const Eigen::VectorXd z_start = z;
  double arclength = 0.0;
  res.points.push_back(c.MakePoint(z, e, arclength));
  double ds = o.initial_step;
  res.end_reason = "max points";
  while (static_cast<int>(res.points.size()) < o.max_points) {
    Eigen::VectorXd zn, taun;
    Extended en;
    Eigen::MatrixXd jn;
    int iterations = 0;
    bool accepted = false;
    while (ds >= o.min_step) {
      if (c.Correct(z, tau, ds, j, &zn, &en, &iterations) && c.Jacobian(zn, en, &jn, &why)) {
        taun = ArclengthTangent(jn, tau);
        const double turn = std::acos(std::clamp(taun.dot(tau), -1.0, 1.0));
        if (turn <= o.max_turn_rad || ds <= 2 * o.min_step) {
          accepted = true;
          break;
        }
      }
      ds *= 0.5;
    }
    if (!accepted) {
      res.end_reason = "step below min_step";
      break;
    }
    arclength += ds;
    res.points.push_back(c.MakePoint(zn, en, arclength));
    z = zn;
    tau = taun;
    j = jn;
    const CurvePoint& last = res.points.back();
    if (!last.multipliers.empty() && std::abs(last.multipliers.front()) > o.max_multiplier) {
      res.end_reason = "multiplier above max_multiplier";
      break;
    }
    if (z[d] < o.from[0] || z[d] > o.to[0] || z[d + 1] < o.from[1] || z[d + 1] > o.to[1]) {
      res.end_reason = "parameter bound";
      break;
    }
    if (res.points.size() > 10 && (z - z_start).norm() < 0.5 * ds) {
      res.end_reason = "closed loop";
      break;
    }
    if (o.stall_points > 0 && static_cast<int>(res.points.size()) > o.stall_points) {
      double moved = 0.0;
      const std::size_t n = res.points.size();
      for (std::size_t k = n - std::size_t(o.stall_points); k < n; ++k)
        moved += std::hypot((res.points[k].p[0] - res.points[k - 1].p[0]) / (o.to[0] - o.from[0]),
                            (res.points[k].p[1] - res.points[k - 1].p[1]) / (o.to[1] - o.from[1]));
      if (moved < o.stall_distance) {
        res.end_reason = "stalled in the parameters";
        break;
      }
    }
    if (iterations <= 2)
      ds = std::min(o.max_step, ds * 1.5);
    else if (iterations >= 5)
      ds = std::max(o.min_step, ds * 0.7);
  }
  res.shots = c.shots;
  res.ok = true;
  return res;
}

FollowedCurve JoinCurve(const BifurcationCurve& down, const BifurcationCurve& up) {
  FollowedCurve fc;
  fc.shots = down.shots + up.shots;
  if (!down.ok || !up.ok) {
    fc.message = !down.ok ? down.message : up.message;
    return fc;
  }
  for (auto it = down.points.rbegin(); it != down.points.rend(); ++it)
    if (std::next(it) != down.points.rend()) fc.points.push_back(*it);
  fc.points.insert(fc.points.end(), up.points.begin(), up.points.end());
  fc.end_first = down.end_reason;
  fc.end_last = up.end_reason;
  return fc;
}

double DistanceToCurve(const std::vector<CurvePoint>& points, double f, double a, double sf,
                       double sa) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double x0 = points[k].p[0] / sf, y0 = points[k].p[1] / sa;
    if (k + 1 == points.size()) {
      best = std::min(best, std::hypot(f / sf - x0, a / sa - y0));
      break;
    }
    const double x1 = points[k + 1].p[0] / sf, y1 = points[k + 1].p[1] / sa;
    const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((f / sf - x0) * dx + (a / sa - y0) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(f / sf - (x0 + t * dx), a / sa - (y0 + t * dy)));
  }
  return best;
}

int CurveNear(const std::vector<FollowedCurve>& curves, CurveKind kind, int period, double p1,
              double p2, double scale1, double scale2, double tolerance) {
  for (std::size_t c = 0; c < curves.size(); ++c)
    if (curves[c].kind == kind && curves[c].period == period &&
        DistanceToCurve(curves[c].points, p1, p2, scale1, scale2) < tolerance)
      return int(c);
  return -1;
}

CurveStartEvents CurveStarts(const std::vector<const ContinuationResult*>& branches,
                             double max_residual) {
  CurveStartEvents out;
  for (const ContinuationResult* r : branches)
    for (const BranchEvent& e : r->events) {
      if (!e.located || (e.kind != "fold" && e.kind != "period_doubling")) continue;
      if (e.orbit.residual < max_residual)
        out.events.push_back(e);
      else
        ++out.above_max_residual;
    }
  return out;
}

std::array<std::array<double, 2>, 2> CurveRange(const std::vector<CurvePoint>& points) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::array<std::array<double, 2>, 2> r = {{{kNaN, kNaN}, {kNaN, kNaN}}};
  for (const CurvePoint& q : points)
    for (std::size_t i = 0; i < 2; ++i) {
      r[i][0] = std::isnan(r[i][0]) ? q.p[i] : std::min(r[i][0], q.p[i]);
      r[i][1] = std::isnan(r[i][1]) ? q.p[i] : std::max(r[i][1], q.p[i]);
    }
  return r;
}

bool GridOfCells(const std::vector<double>& f, const std::vector<double>& a,
                 const std::vector<double>& c, MapGrid* g, std::string* why) {
  std::vector<double> fs = f, as = a;
  std::sort(fs.begin(), fs.end());
  fs.erase(std::unique(fs.begin(), fs.end()), fs.end());
  std::sort(as.begin(), as.end());
  as.erase(std::unique(as.begin(), as.end()), as.end());
  if (fs.size() < 2 || as.size() < 2 || fs.size() * as.size() != c.size()) {
    *why = "the period map does not fill a grid";
    return false;
  }
  g->f = fs;
  g->a = as;
  g->code.assign(c.size(), -1);
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto i = std::lower_bound(fs.begin(), fs.end(), f[k]) - fs.begin();
    const auto j = std::lower_bound(as.begin(), as.end(), a[k]) - as.begin();
    g->code[std::size_t(i) * as.size() + std::size_t(j)] = int(c[k]);
  }
  return true;
}

namespace {
bool Periodic(int code) { return code >= 1 && code <= 10; }
}  // namespace

CurveMapComparison CompareCurvesWithMap(const MapGrid& g,
                                        const std::vector<FollowedCurve>& curves) {
  const double f0 = g.f.front(), df = (g.f.back() - f0) / double(g.f.size() - 1);
  const double a0 = g.a.front(), da = (g.a.back() - a0) / double(g.a.size() - 1);
  const auto cell = [&](double u, double v, int* code) {  // u: amplitude index, v: frequency
    const long j = std::lround(u), i = std::lround(v);
    if (i < 0 || j < 0 || i >= long(g.f.size()) || j >= long(g.a.size())) return false;
    *code = g.At(i, j);
    return true;
  };
  CurveMapComparison out;
  for (const FollowedCurve& c : curves) {
    long samples = 0, separating = 0;
    for (std::size_t k = 0; k + 1 < c.points.size(); ++k) {
      const double u0 = (c.points[k].p[1] - a0) / da, v0 = (c.points[k].p[0] - f0) / df;
      const double u1 = (c.points[k + 1].p[1] - a0) / da, v1 = (c.points[k + 1].p[0] - f0) / df;
      const double len = std::hypot(u1 - u0, v1 - v0);
      if (!(len > 0)) continue;
      const double nu = -(v1 - v0) / len, nv = (u1 - u0) / len;
      const int steps = std::max(1, int(std::ceil(len / 0.5)));
      for (int s = 0; s < steps; ++s) {
        const double t = (s + 0.5) / steps, u = u0 + t * (u1 - u0), v = v0 + t * (v1 - v0);
        int cp = 0, cm = 0;
        if (!cell(u + 1.5 * nu, v + 1.5 * nv, &cp) || !cell(u - 1.5 * nu, v - 1.5 * nv, &cm))
          continue;
        ++samples;
        separating += cp != cm;
      }
    }
    out.samples += samples;
    out.separating += separating;
    out.per_curve.push_back({samples, separating});
  }
  // Boundaries of the map near a curve: in cell units.
  const double sf = df, sa = da;
  const long nf = long(g.f.size()), na = long(g.a.size());
  for (long i = 0; i < nf; ++i)
    for (long j = 0; j < na; ++j)
      for (int dir = 0; dir < 2; ++dir) {
        const long i2 = i + (dir == 0), j2 = j + (dir == 1);
        if (i2 >= nf || j2 >= na) continue;
        const int c1 = g.At(i, j), c2 = g.At(i2, j2);
        if (c1 == c2 || c1 < 0 || c2 < 0 || !(Periodic(c1) || Periodic(c2))) continue;
        const double f = f0 + df * (double(i + i2) / 2), a = a0 + da * (double(j + j2) / 2);
        bool close = false;
        for (const FollowedCurve& c : curves)
          if (DistanceToCurve(c.points, f, a, sf, sa) <= 2.0) {
            close = true;
            break;
          }
        ++out.boundaries;
        out.boundaries_near += close;
        if (Periodic(c1) && Periodic(c2)) {
          ++out.periodic_periodic;
          out.periodic_periodic_near += close;
        }
      }
  return out;
}

}  // namespace magpend
