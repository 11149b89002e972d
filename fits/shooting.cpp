#include "fits/shooting.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include <ceres/manifold.h>

namespace magpend::shooting {

namespace {

using namespace fit_slot;  // NOLINT: the slots name the parameters in the equation below

// Integrates one segment from state s0, writing θ residuals (θ + offset − data) and returning
// the end state.
template <class T>
void IntegrateSegment(const Shared& sh, const Segment& seg, bool weighted, const T* x,
                      const T* offset, const T* s0, T* r, T* end) {
  T P[kNumParams];
  for (int k = 0; k < kNumParams; ++k) P[k] = x[k] * sh.scale[k];
  const ModelCoefficients<T> m = CoefficientsFromSlots(P, sh.tied_alpha);
  const LogData& d = *seg.data;
  T th = s0[0], om = s0[1];
  int n = 0;
  for (int k = seg.first;; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    if (k < seg.last || seg.final)
      r[n++] =
          (th + offset[0] - d.theta[kk]) * (weighted ? sh.inv_sigma * d.weight[kk] : sh.inv_sigma);
    if (k == seg.last) break;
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
  template <class T>
  bool operator()(const T* x, const T* offset, const T* s0, const T* s1, T* r) const {
    T end[2];
    IntegrateSegment(*sh, seg, true, x, offset, s0, r, end);
    const int n = seg.last - seg.first;
    r[n] = (end[0] - s1[0]) * sh->inv_c_theta;
    r[n + 1] = (end[1] - s1[1]) * sh->inv_c_velocity;
    return true;
  }
};

// The last segment of a log: data residuals only.
struct FinalSegmentCost {
  const Shared* sh;
  Segment seg;
  template <class T>
  bool operator()(const T* x, const T* offset, const T* s0, T* r) const {
    T end[2];
    IntegrateSegment(*sh, seg, true, x, offset, s0, r, end);
    return true;
  }
};

}  // namespace

double Acceleration(const Shared& sh, const double* x, double theta, double velocity, double i1,
                    double i2) {
  double P[kNumParams];
  for (int k = 0; k < kNumParams; ++k) P[k] = x[k] * sh.scale[k];
  return eom::Acceleration(sh.model, CoefficientsFromSlots(P, sh.tied_alpha), theta, velocity, i1,
                           i2);
}

Shooting CutSegments(const std::vector<LogData>& data, double segment_s,
                     const std::vector<double>& x0) {
  Shooting s;
  s.logs = data.size();
  s.blocks = x0;
  for (const LogData& d : data) s.blocks.push_back(d.offset_start);
  for (std::size_t l = 0; l < data.size(); ++l) {
    const LogData& d = data[l];
    const int n = static_cast<int>(d.t.size());
    const double dt = (d.t.back() - d.t.front()) / (n - 1);
    const int len = std::max(2, static_cast<int>(std::lround(segment_s / dt)));
    for (int a = 0; a < n - 1; a += len) {
      int b = std::min(a + len, n - 1);
      if (n - 1 - b < len / 2) b = n - 1;  // no short tail segment
      s.segments.push_back({&d, static_cast<int>(l), a, b, b == n - 1});
      s.blocks.push_back(d.theta[static_cast<std::size_t>(a)] - d.offset_start);
      s.blocks.push_back(d.velocity[static_cast<std::size_t>(a)]);
      s.samples += b - a + (b == n - 1 ? 1 : 0);
      if (b == n - 1) break;
    }
  }
  return s;
}

void BuildProblem(const Shared& sh, const Freedom& f, Shooting* s, ceres::Problem* problem) {
  double* const x = s->x();
  problem->AddParameterBlock(x, kNumParams);
  std::vector<int> fixed;
  for (int k = 0; k < kNumParams; ++k)
    if (!f.slot[static_cast<std::size_t>(k)]) fixed.push_back(k);
  if (static_cast<int>(fixed.size()) == kNumParams) {
    problem->SetParameterBlockConstant(x);
  } else {
    if (!fixed.empty()) problem->SetManifold(x, new ceres::SubsetManifold(kNumParams, fixed));
    for (int k = 0; k < kNumParams; ++k) {
      if (!f.slot[static_cast<std::size_t>(k)]) continue;
      problem->SetParameterLowerBound(x, k, sh.lower[k]);
      if (std::isfinite(sh.upper[k])) problem->SetParameterUpperBound(x, k, sh.upper[k]);
    }
  }
  for (std::size_t l = 0; l < s->logs; ++l) {
    problem->AddParameterBlock(s->offset(l), 1);
    if (!f.offset[l]) problem->SetParameterBlockConstant(s->offset(l));
  }
  for (std::size_t k = 0; k < s->segments.size(); ++k) {
    const Segment& seg = s->segments[k];
    const int n = seg.last - seg.first + (seg.final ? 1 : 0);
    double* const offset = s->offset(static_cast<std::size_t>(seg.log));
    if (seg.final) {
      problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<FinalSegmentCost, ceres::DYNAMIC, kNumParams, 1, 2>(
              new FinalSegmentCost{&sh, seg}, n),
          nullptr, x, offset, s->state(k));
    } else {
      problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<JoinedSegmentCost, ceres::DYNAMIC, kNumParams, 1, 2, 2>(
              new JoinedSegmentCost{&sh, seg}, n + 2),
          nullptr, x, offset, s->state(k), s->state(k + 1));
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

std::vector<std::vector<double>> EvaluateResiduals(const Shared& sh, const Shooting& s,
                                                   double* rms_continuity,
                                                   std::vector<std::vector<double>>* model) {
  std::vector<std::vector<double>> r(s.logs);
  if (model != nullptr) model->assign(s.logs, {});
  double join = 0;
  int joins = 0;
  for (std::size_t k = 0; k < s.segments.size(); ++k) {
    const Segment& seg = s.segments[k];
    const LogData& d = *seg.data;
    const auto l = static_cast<std::size_t>(seg.log);
    const int n = seg.last - seg.first + (seg.final ? 1 : 0);
    std::vector<double> rr(static_cast<std::size_t>(n)), end(2);
    IntegrateSegment(sh, seg, false, s.x(), s.offset(l), s.state(k), rr.data(), end.data());
    r[l].insert(r[l].end(), rr.begin(), rr.end());
    if (!seg.final) {
      const double* next = s.state(k + 1);
      join += (end[0] - next[0]) * (end[0] - next[0]);
      ++joins;
    }
    if (model != nullptr)
      for (int j = 0; j < n; ++j) {
        const auto jj = static_cast<std::size_t>(seg.first + j);
        (*model)[l].push_back(d.theta[jj] - *s.offset(l) +
                              rr[static_cast<std::size_t>(j)] / sh.inv_sigma);
      }
  }
  *rms_continuity = joins ? std::sqrt(join / joins) : 0.0;
  return r;
}

}  // namespace magpend::shooting
