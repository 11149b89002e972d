#include "core/analysis/quasi_static.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

namespace magpend {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

bool RampOptions::IsValid(std::string* why) const {
  if (!(window_s > 0) || !(jump_rad > 0) || !(settle_s >= 0) || !(skip_s >= 0)) {
    *why = "window_s and jump_rad must be > 0, settle_s and skip_s >= 0";
    return false;
  }
  return true;
}

RampReading ReadRamp(const std::vector<double>& t_s, const std::vector<double>& theta_rad,
                     const std::vector<double>& current_a, const RampOptions& o) {
  RampReading out;
  const std::size_t n = std::min({t_s.size(), theta_rad.size(), current_a.size()});
  if (n == 0) return out;
  // Window means.
  std::vector<RampPoint>& pts = out.points;
  const double t0 = t_s.front() + o.skip_s;
  double sum_t = 0, sum_th = 0, sum_i = 0;
  int count = 0;
  long window = -1;
  auto flush = [&] {
    if (count == 0) return;
    pts.push_back({.t_s = sum_t / count, .current_a = sum_i / count, .theta_rad = sum_th / count});
    sum_t = sum_th = sum_i = 0;
    count = 0;
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (t_s[k] < t0 || !std::isfinite(current_a[k]) || !std::isfinite(theta_rad[k])) continue;
    const long w = static_cast<long>(std::floor((t_s[k] - t0) / o.window_s));
    if (w != window) flush();
    window = w;
    sum_t += t_s[k];
    sum_th += theta_rad[k];
    sum_i += current_a[k];
    ++count;
  }
  flush();
  // Directions: the sign of the current's change around each window; a window where it does not
  // change (a hold, a turning point) takes its neighbour's.
  const std::size_t m = pts.size();
  for (std::size_t k = 0; k < m; ++k) {
    const double d = pts[std::min(k + 1, m - 1)].current_a - pts[k == 0 ? 0 : k - 1].current_a;
    pts[k].direction = std::abs(d) > 1e-9 ? (d > 0 ? 1 : -1) : 0;
  }
  for (std::size_t k = 1; k < m; ++k)
    if (pts[k].direction == 0) pts[k].direction = pts[k - 1].direction;
  for (std::size_t k = m; k-- > 1;)
    if (pts[k - 1].direction == 0) pts[k - 1].direction = pts[k].direction;
  // Jumps: the window mean moves by more than jump_rad within kSpan_s (a jump near a fold can
  // creep before it runs, as the passage past a saddle-node is slow). The fold is the last window
  // before the first step above a quarter of jump_rad; the jump lasts while such steps go on, and
  // the windows within settle_s after it are unsettled.
  constexpr double kSpan_s = 1.0;
  const double creep = 0.25 * o.jump_rad;
  std::size_t k = 0;
  while (k + 1 < m) {
    std::size_t hit = 0;
    for (std::size_t j = k + 1; j < m && pts[j].t_s <= pts[k].t_s + kSpan_s + 1e-9; ++j)
      if (std::abs(pts[j].theta_rad - pts[k].theta_rad) > o.jump_rad) {
        hit = j;
        break;
      }
    if (hit == 0) {
      ++k;
      continue;
    }
    std::size_t before = k;
    for (std::size_t j = k; j < hit; ++j)
      if (std::abs(pts[j + 1].theta_rad - pts[j].theta_rad) > creep) {
        before = j;
        break;
      }
    std::size_t last = hit;
    while (last + 1 < m && std::abs(pts[last + 1].theta_rad - pts[last].theta_rad) > creep) ++last;
    std::size_t after = last;
    for (std::size_t j = before + 1; j < m; ++j) {
      if (j > last && pts[j].t_s > pts[last].t_s + o.settle_s) break;
      pts[j].settled = false;
      after = j;
    }
    after = std::min(after + 1, m - 1);
    out.folds.push_back({.direction = pts[before].direction,
                         .current_a = pts[before].current_a,
                         .theta_before_rad = pts[before].theta_rad,
                         .theta_after_rad = pts[after].theta_rad,
                         .t_s = pts[before].t_s});
    k = after;
  }
  return out;
}

QuasiStaticPath FollowStableBranch(const BranchSet& b, double start_theta_rad, int direction,
                                   double jump_rad) {
  QuasiStaticPath p;
  const std::size_t n = std::min(b.current_a.size(), b.stable_theta_rad.size());
  double prev = start_theta_rad;
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t k = direction >= 0 ? s : n - 1 - s;
    const auto& st = b.stable_theta_rad[k];
    if (st.empty()) continue;
    double best = st.front();
    for (double th : st)
      if (std::abs(th - prev) < std::abs(best - prev)) best = th;
    if (!p.current_a.empty() && std::abs(best - prev) > jump_rad)
      p.folds.push_back({.direction = direction >= 0 ? 1 : -1,
                         .current_a = p.current_a.back(),
                         .theta_before_rad = prev,
                         .theta_after_rad = best});
    p.current_a.push_back(b.current_a[k]);
    p.theta_rad.push_back(best);
    prev = best;
  }
  return p;
}

double PathAngleAt(const QuasiStaticPath& p, double current_a) {
  if (p.current_a.size() < 2) return kNaN;
  const auto [lo, hi] = std::minmax_element(p.current_a.begin(), p.current_a.end());
  const double spacing = (*hi - *lo) / static_cast<double>(p.current_a.size() - 1);
  if (current_a < *lo - spacing || current_a > *hi + spacing) return kNaN;
  std::size_t best = 0;
  for (std::size_t k = 1; k < p.current_a.size(); ++k)
    if (std::abs(p.current_a[k] - current_a) < std::abs(p.current_a[best] - current_a)) best = k;
  return p.theta_rad[best];
}

namespace {

// Linear least squares of θ on (1, e^{στ} cos ωτ, e^{στ} sin ωτ); returns the residual sum of
// squares and (when `coef`) the coefficients.
double Project(const std::vector<double>& tau, const std::vector<double>& th, double sigma,
               double omega, std::array<double, 3>* coef) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d aty = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < tau.size(); ++k) {
    const double e = std::exp(sigma * tau[k]);
    const Eigen::Vector3d row(1.0, e * std::cos(omega * tau[k]), e * std::sin(omega * tau[k]));
    ata += row * row.transpose();
    aty += row * th[k];
  }
  const Eigen::Vector3d c = ata.ldlt().solve(aty);
  double ssr = 0.0;
  for (std::size_t k = 0; k < tau.size(); ++k) {
    const double e = std::exp(sigma * tau[k]);
    const double r =
        th[k] - c[0] - e * (c[1] * std::cos(omega * tau[k]) + c[2] * std::sin(omega * tau[k]));
    ssr += r * r;
  }
  if (coef) *coef = {c[0], c[1], c[2]};
  return std::isfinite(ssr) ? ssr : std::numeric_limits<double>::infinity();
}

}  // namespace

DecayFit FitFreeDecay(const std::vector<double>& t_s, const std::vector<double>& theta_rad) {
  DecayFit f;
  const std::size_t n = std::min(t_s.size(), theta_rad.size());
  f.samples = static_cast<int>(n);
  if (n < 20) {
    f.message = "fewer than 20 samples";
    return f;
  }
  std::vector<double> tau(n), th(theta_rad.begin(), theta_rad.begin() + static_cast<long>(n));
  for (std::size_t k = 0; k < n; ++k) tau[k] = t_s[k] - t_s[0];
  double mean = 0.0;
  for (double v : th) mean += v;
  mean /= static_cast<double>(n);
  double peak = 0.0;
  for (double v : th) peak = std::max(peak, std::abs(v - mean));
  // Crossings of the mean with a hysteresis band, so that quantisation does not add any.
  const double band = 0.05 * peak;
  std::vector<double> crossings;
  int side = 0;
  double left_t = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = th[k] - mean;
    const int s = d > band ? 1 : (d < -band ? -1 : 0);
    if (s == 0) continue;
    if (side != 0 && s != side) crossings.push_back(0.5 * (left_t + tau[k]));
    side = s;
    left_t = tau[k];
  }
  f.crossings = static_cast<int>(crossings.size());
  if (crossings.size() < 3) {
    f.message = "fewer than 3 crossings of the equilibrium (1.5 periods) in the window";
    return f;
  }
  const double omega0 = std::numbers::pi * static_cast<double>(crossings.size() - 1) /
                        (crossings.back() - crossings.front());
  // The decay from the RMS deviation of the window's first and second halves.
  double s1 = 0, s2 = 0;
  const std::size_t half = n / 2;
  for (std::size_t k = 0; k < n; ++k) (k < half ? s1 : s2) += (th[k] - mean) * (th[k] - mean);
  const double ratio = std::sqrt((s2 / static_cast<double>(n - half)) / (s1 / half));
  double sigma0 = ratio > 0 ? std::log(ratio) / (0.5 * tau.back()) : -1.0;
  if (!std::isfinite(sigma0)) sigma0 = -1.0;
  // Nelder–Mead over (σ, ω).
  using P = std::array<double, 2>;
  auto cost = [&](const P& p) { return Project(tau, th, p[0], p[1], nullptr); };
  std::array<P, 3> x = {P{sigma0, omega0}, P{sigma0 + 0.3 * std::abs(sigma0) + 0.2, omega0},
                        P{sigma0, omega0 * 1.05}};
  std::array<double, 3> fx = {cost(x[0]), cost(x[1]), cost(x[2])};
  for (int it = 0; it < 400; ++it) {
    std::array<int, 3> o = {0, 1, 2};
    std::sort(o.begin(), o.end(), [&](int a, int b) { return fx[a] < fx[b]; });
    const P best = x[o[0]], mid = x[o[1]], worst = x[o[2]];
    const double fb = fx[o[0]], fm = fx[o[1]], fw = fx[o[2]];
    if (std::abs(fw - fb) <= 1e-14 * (std::abs(fb) + 1e-30) &&
        std::abs(worst[1] - best[1]) < 1e-9 * omega0)
      break;
    const P c = {(best[0] + mid[0]) / 2, (best[1] + mid[1]) / 2};
    auto at = [&](double t) {
      return P{c[0] + t * (worst[0] - c[0]), c[1] + t * (worst[1] - c[1])};
    };
    const P r = at(-1.0);
    const double fr = cost(r);
    P next = r;
    double fnext = fr;
    if (fr < fb) {
      const P e = at(-2.0);
      const double fe = cost(e);
      if (fe < fr) next = e, fnext = fe;
    } else if (fr >= fm) {
      const P k = fr < fw ? at(-0.5) : at(0.5);
      const double fk = cost(k);
      if (fk < std::min(fr, fw)) {
        next = k, fnext = fk;
      } else {  // shrink towards the best
        for (int j : {o[1], o[2]}) {
          x[j] = {best[0] + 0.5 * (x[j][0] - best[0]), best[1] + 0.5 * (x[j][1] - best[1])};
          fx[j] = cost(x[j]);
        }
        continue;
      }
    }
    x[o[2]] = next;
    fx[o[2]] = fnext;
  }
  const int b = static_cast<int>(std::min_element(fx.begin(), fx.end()) - fx.begin());
  std::array<double, 3> c{};
  const double ssr = Project(tau, th, x[b][0], x[b][1], &c);
  f.ok = std::isfinite(ssr) && x[b][1] > 0;
  if (!f.ok) f.message = "the fit did not converge";
  f.theta_eq_rad = c[0];
  f.re_per_s = x[b][0];
  f.im_per_s = x[b][1];
  f.cos_rad = c[1];
  f.sin_rad = c[2];
  f.amplitude_rad = std::hypot(c[1], c[2]);
  f.rms_residual_rad = std::sqrt(ssr / static_cast<double>(n));
  return f;
}

double DecayCurve(const DecayFit& f, double tau_s) {
  return f.theta_eq_rad + std::exp(f.re_per_s * tau_s) * (f.cos_rad * std::cos(f.im_per_s * tau_s) +
                                                          f.sin_rad * std::sin(f.im_per_s * tau_s));
}

double RampAngleAt(const RampReading& r, int direction, double current_a, double tol_a) {
  double best = kNaN, dist = tol_a;
  for (const RampPoint& p : r.points)
    if (p.settled && p.direction == direction && std::abs(p.current_a - current_a) <= dist)
      dist = std::abs(p.current_a - current_a), best = p.theta_rad;
  return best;
}

std::vector<double> SettledCurrentGrid(const RampReading& r, double step_a) {
  double lo = 1e300, hi = -1e300;
  for (const RampPoint& p : r.points)
    if (p.settled) lo = std::min(lo, p.current_a), hi = std::max(hi, p.current_a);
  std::vector<double> grid;
  for (double c = std::ceil(lo / step_a) * step_a; c <= hi + 1e-12; c += step_a) grid.push_back(c);
  return grid;
}

const RampPoint* FirstSettled(const RampReading& r) {
  for (const RampPoint& p : r.points)
    if (p.settled) return &p;
  return nullptr;
}

std::vector<RampFold> RampModelComparison::ModelFolds() const {
  std::vector<RampFold> f = first.folds;
  f.insert(f.end(), second.folds.begin(), second.folds.end());
  return f;
}

RampModelComparison CompareRampToModel(const RampReading& r, const BranchSet& model,
                                       const RampModelOptions& o) {
  RampModelComparison c;
  c.first_direction = o.to_a > o.from_a ? 1 : -1;
  // The ramp's range only: a model does not jump at a current the ramp never reaches.
  BranchSet in;
  for (std::size_t k = 0; k < model.current_a.size(); ++k)
    if (model.current_a[k] >= std::min(o.from_a, o.to_a) - 1e-9 &&
        model.current_a[k] <= std::max(o.from_a, o.to_a) + 1e-9) {
      in.current_a.push_back(model.current_a[k]);
      in.stable_theta_rad.push_back(model.stable_theta_rad[k]);
    }
  const RampPoint* start = FirstSettled(r);
  c.first = FollowStableBranch(in, start ? start->theta_rad : 0.0, c.first_direction, o.jump_rad);
  c.second = FollowStableBranch(in, c.first.theta_rad.empty() ? 0.0 : c.first.theta_rad.back(),
                                -c.first_direction, o.jump_rad);
  double ss = 0.0;
  for (const RampPoint& p : r.points) {
    if (!p.settled) continue;
    const double th = PathAngleAt(c.PathOf(p.direction), p.current_a);
    if (std::isnan(th)) continue;
    ss += (p.theta_rad - th) * (p.theta_rad - th);
    c.max_abs_theta_rad = std::max(c.max_abs_theta_rad, std::abs(p.theta_rad - th));
    ++c.compared_windows;
  }
  c.rms_theta_rad = c.compared_windows ? std::sqrt(ss / c.compared_windows) : kNaN;
  // Folds paired by direction, nearest current.
  const std::vector<RampFold> mf = c.ModelFolds();
  std::vector<bool> used(mf.size(), false);
  for (const RampFold& f : r.folds) {
    int best = -1;
    for (std::size_t k = 0; k < mf.size(); ++k) {
      if ((mf[k].direction > 0) != (f.direction > 0) || used[k]) continue;
      if (best < 0 || std::abs(mf[k].current_a - f.current_a) <
                          std::abs(mf[std::size_t(best)].current_a - f.current_a))
        best = static_cast<int>(k);
    }
    FoldPair pr{.direction = f.direction, .experiment_a = f.current_a};
    if (best >= 0) {
      used[std::size_t(best)] = true;
      pr.matched = true;
      pr.model_a = mf[std::size_t(best)].current_a;
      pr.difference_a = f.current_a - pr.model_a;
    }
    c.folds.push_back(pr);
  }
  for (std::size_t k = 0; k < mf.size(); ++k)
    if (!used[k]) c.unmatched_model_folds.push_back(mf[k]);
  return c;
}

std::map<int, CoexistenceCount> CountCoexistence(const std::vector<double>& up,
                                                 const std::vector<double>& down,
                                                 const std::vector<int>& group, double jump_rad) {
  std::map<int, CoexistenceCount> out;
  for (std::size_t k = 0; k < up.size(); ++k) {
    if (std::isnan(up[k]) || std::isnan(down[k])) continue;
    CoexistenceCount& e = out[group[k]];
    ++e.compared;
    if (std::abs(up[k] - down[k]) > jump_rad) ++e.two_states;
  }
  return out;
}

SampleWindow WindowOf(const std::vector<double>& t_s, const std::vector<double>& theta_rad,
                      const std::vector<double>& current_a, double begin_s, double end_s) {
  SampleWindow w;
  double sum_i = 0;
  int n_i = 0;
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    if (t_s[k] < begin_s || t_s[k] >= end_s) continue;
    w.t_s.push_back(t_s[k]);
    w.theta_rad.push_back(theta_rad[k]);
    if (std::isfinite(current_a[k])) sum_i += current_a[k], ++n_i;
  }
  w.mean_current_a = n_i ? sum_i / n_i : kNaN;
  return w;
}

DecayComparison CompareDecays(const std::vector<MeasuredDecay>& decays, const ModelEquilibria& m) {
  DecayComparison c;
  double ss_re = 0, ss_im = 0, sum_re = 0, ss_rel = 0;
  for (const MeasuredDecay& e : decays) {
    std::size_t best = m.current_a.size();
    double best_c = 1e300, best_th = 1e300;
    for (std::size_t k = 0; k < m.current_a.size(); ++k) {
      if (m.stable[k] < 0.5) continue;
      const double dc = std::abs(m.current_a[k] - e.current_a);
      const double dth = std::abs(m.theta_rad[k] - e.theta_rad);
      if (dc < best_c - 1e-12 || (std::abs(dc - best_c) <= 1e-12 && dth < best_th))
        best = k, best_c = dc, best_th = dth;
    }
    if (best == m.current_a.size()) continue;
    const double im = std::max(std::abs(m.im1_per_s[best]), std::abs(m.im2_per_s[best]));
    const double re = std::max(m.re1_per_s[best], m.re2_per_s[best]);
    const double d_re = e.re_per_s - re, d_im = e.im_per_s - im;
    ss_re += d_re * d_re;
    ss_im += d_im * d_im;
    sum_re += d_re;
    if (im > 0) {
      c.max_relative_frequency_difference =
          std::max(c.max_relative_frequency_difference, std::abs(d_im) / im);
      ss_rel += (d_im / im) * (d_im / im);
    }
    ++c.compared;
    c.pairs.push_back({e, m.theta_rad[best], re, im});
  }
  const int n = c.compared;
  c.rms_re_difference_per_s = n ? std::sqrt(ss_re / n) : kNaN;
  c.mean_re_difference_per_s = n ? sum_re / n : kNaN;
  c.rms_im_difference_per_s = n ? std::sqrt(ss_im / n) : kNaN;
  c.rms_frequency_difference_hz = n ? std::sqrt(ss_im / n) / (2.0 * std::numbers::pi) : kNaN;
  c.rms_relative_frequency_difference = n ? std::sqrt(ss_rel / n) : kNaN;
  return c;
}

}  // namespace magpend
