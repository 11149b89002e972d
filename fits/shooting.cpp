#include "fits/shooting.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include <ceres/manifold.h>

namespace magpend::shooting {

namespace {

using namespace fit_slot;  // NOLINT: the slots name the parameters in the equation below

// RK4 substep s of sample interval kk: its step h and the coil currents at its start (a), its
// midpoint (m) and its end (e), linear between the logged samples. Both integrations of a
// segment (IntegrateSegment and the sensitivities) take them from here.
struct SubstepDrive {
  double h, a1, a2, m1, m2, e1, e2;
};

SubstepDrive Substep(const Shared& sh, const LogData& d, std::size_t kk, int s) {
  const double dt = d.t[kk + 1] - d.t[kk], h = dt / sh.substeps;
  const double di1 = (d.i1[kk + 1] - d.i1[kk]) / sh.substeps;
  const double di2 = (d.i2[kk + 1] - d.i2[kk]) / sh.substeps;
  const double a1 = d.i1[kk] + s * di1, a2 = d.i2[kk] + s * di2;
  return {h, a1, a2, a1 + 0.5 * di1, a2 + 0.5 * di2, a1 + di1, a2 + di2};
}

// Integrates one segment from state s0, writing θ residuals (θ + offset − data) and returning
// the end state: for doubles, and for jets on the autodiff path (Shared::autodiff).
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
    for (int s = 0; s < sh.substeps; ++s) {
      const auto [h, a1, a2, m1, m2, e1, e2] = Substep(sh, d, kk, s);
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

// ∂θ̈/∂x[slot] from the partials with respect to the coefficients (P = x × scale; with α₂ tied to
// α₁, α₁'s slot moves both coil angles and α₂'s moves nothing).
double SlotPartial(const Shared& sh, const ModelCoefficients<double>& d, int slot) {
  double p = 0.0;
  switch (slot) {
    case kJ:
      p = d.j;
      break;
    case kBeta:
      p = d.beta;
      break;
    case kC:
      p = d.c;
      break;
    case kGamma:
      p = d.gamma;
      break;
    case kMc:
      p = d.mc;
      break;
    case kMs:
      p = d.ms;
      break;
    case kVs:
      p = d.vs;
      break;
    case kChi:
      p = d.chi;
      break;
    case kAlpha1:
      p = sh.tied_alpha ? d.alpha_1 + d.alpha_2 : d.alpha_1;
      break;
    case kAlpha2:
      p = sh.tied_alpha ? 0.0 : d.alpha_2;
      break;
    case kSigma:
      p = d.sigma;
      break;
    case kEpsilon:
      p = d.epsilon;
      break;
    case kA:
      p = d.a;
      break;
    case kB:
      p = d.b;
      break;
    default:
      break;
  }
  return p * sh.scale[slot];
}

// One segment's residuals (its data, then for a joined segment the continuity with the next
// segment's start state) and their Jacobian. The Jacobian comes from the forward sensitivities
// of the RK4 steps: beside (θ, θ̇) each stage carries their derivatives in N directions (the
// start state's two, then the free slots'), and the stage's θ̈ enters as
// ∂θ̈/∂θ·∂θ + ∂θ̈/∂θ̇·∂θ̇ + ∂θ̈/∂slot, from eom::AccelerationDerivatives. This is the chain rule
// that autodiff would apply, with scalar partials in place of jets over all 19 directions of the
// blocks (14 slots, offset, two start and two end states) through every operation (the reference
// path, Shared::autodiff: 2.3–3.3 times as long, bench/bench_fits.cpp). The offset and the next
// start state enter the residuals linearly: their columns are written directly, a fixed slot's
// column is 0 (the SubsetManifold drops it). The values are IntegrateSegment's to the last bit (the
// same expressions), so the cost with and without the Jacobian is the same.
class SegmentCost final : public ceres::CostFunction {
 public:
  SegmentCost(const Shared* sh, const Segment& seg, const std::vector<bool>& free_slots)
      : sh_(sh), seg_(seg), data_rows_(seg.last - seg.first + (seg.final ? 1 : 0)) {
    for (int k = 0; k < kNumParams; ++k)
      if (free_slots[static_cast<std::size_t>(k)]) free_.push_back(k);
    set_num_residuals(data_rows_ + (seg.final ? 0 : 2));
    mutable_parameter_block_sizes()->push_back(kNumParams);
    mutable_parameter_block_sizes()->push_back(1);
    mutable_parameter_block_sizes()->push_back(2);
    if (!seg.final) mutable_parameter_block_sizes()->push_back(2);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (jacobians == nullptr) {
      double end[2];
      IntegrateSegment(*sh_, seg_, true, parameters[0], parameters[1], parameters[2], residuals,
                       end);
      if (!seg_.final) {
        residuals[data_rows_] = (end[0] - parameters[3][0]) * sh_->inv_c_theta;
        residuals[data_rows_ + 1] = (end[1] - parameters[3][1]) * sh_->inv_c_velocity;
      }
      return true;
    }
    const std::size_t directions = 2 + free_.size();
    if (directions <= 4) return EvaluateSensitivities<4>(parameters, residuals, jacobians);
    if (directions <= 6) return EvaluateSensitivities<6>(parameters, residuals, jacobians);
    if (directions <= 8) return EvaluateSensitivities<8>(parameters, residuals, jacobians);
    if (directions <= 12) return EvaluateSensitivities<12>(parameters, residuals, jacobians);
    return EvaluateSensitivities<2 + kNumParams>(parameters, residuals, jacobians);
  }

 private:
  using Partials = eom::AccelerationPartials;

  // θ̈'s derivative in every direction at a stage whose (θ, θ̇) have derivatives dt, dv.
  template <int N>
  void StageDerivative(const Partials& p, const double* dt, const double* dv, double* out) const {
    for (int i = 0; i < N; ++i) out[i] = p.theta * dt[i] + p.velocity * dv[i];
    for (std::size_t j = 0; j < free_.size(); ++j)
      out[2 + j] += SlotPartial(*sh_, p.coefficient, free_[j]);
  }

  template <int N>
  bool EvaluateSensitivities(double const* const* parameters, double* residuals,
                             double** jacobians) const {
    const Shared& sh = *sh_;
    const double* x = parameters[0];
    const double offset = parameters[1][0];
    double P[kNumParams];
    for (int k = 0; k < kNumParams; ++k) P[k] = x[k] * sh.scale[k];
    const ModelCoefficients<double> m = CoefficientsFromSlots(P, sh.tied_alpha);
    const LogData& d = *seg_.data;
    const int rows = num_residuals();
    double* jx = jacobians[0];
    double* js = jacobians[2];
    if (jx != nullptr) std::fill(jx, jx + rows * kNumParams, 0.0);
    // θ, θ̇ and their derivatives (direction 0: θ at the start, 1: θ̇ there, 2 + j: free slot j).
    double th = parameters[2][0], om = parameters[2][1];
    double st[N] = {1.0}, so[N] = {0.0, 1.0};
    // A residual row: its derivatives are those of θ (times the row's factor).
    const auto row = [&](int i, const double* dth, double dval, double factor) {
      residuals[i] = dval;
      if (js != nullptr) {
        js[2 * i] = dth[0] * factor;
        js[2 * i + 1] = dth[1] * factor;
      }
      if (jx != nullptr)
        for (std::size_t j = 0; j < free_.size(); ++j)
          jx[i * kNumParams + free_[j]] = dth[2 + j] * factor;
    };
    int n = 0;
    double k1o_d[N], k2t_d[N], k2o_d[N], k3t_d[N], k3o_d[N], k4t_d[N], k4o_d[N], tmp[N];
    for (int k = seg_.first;; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (k < seg_.last || seg_.final) {
        const double w = sh.inv_sigma * d.weight[kk];
        row(n, st, (th + offset - d.theta[kk]) * w, w);
        ++n;
      }
      if (k == seg_.last) break;
      for (int s = 0; s < sh.substeps; ++s) {
        const auto [h, a1, a2, m1, m2, e1, e2] = Substep(sh, d, kk, s);
        // The values: IntegrateSegment's expressions.
        const double k1t = om;
        const Partials p1 = eom::AccelerationDerivatives(sh.model, m, th, om, a1, a2);
        const double k1o = p1.value;
        const double k2t = om + 0.5 * h * k1o;
        const Partials p2 =
            eom::AccelerationDerivatives(sh.model, m, th + 0.5 * h * k1t, k2t, m1, m2);
        const double k2o = p2.value;
        const double k3t = om + 0.5 * h * k2o;
        const Partials p3 =
            eom::AccelerationDerivatives(sh.model, m, th + 0.5 * h * k2t, k3t, m1, m2);
        const double k3o = p3.value;
        const double k4t = om + h * k3o;
        const Partials p4 = eom::AccelerationDerivatives(sh.model, m, th + h * k3t, k4t, e1, e2);
        const double k4o = p4.value;
        // The derivatives (k1t's are so's).
        StageDerivative<N>(p1, st, so, k1o_d);
        for (int i = 0; i < N; ++i) {
          tmp[i] = st[i] + 0.5 * h * so[i];
          k2t_d[i] = so[i] + 0.5 * h * k1o_d[i];
        }
        StageDerivative<N>(p2, tmp, k2t_d, k2o_d);
        for (int i = 0; i < N; ++i) {
          tmp[i] = st[i] + 0.5 * h * k2t_d[i];
          k3t_d[i] = so[i] + 0.5 * h * k2o_d[i];
        }
        StageDerivative<N>(p3, tmp, k3t_d, k3o_d);
        for (int i = 0; i < N; ++i) {
          tmp[i] = st[i] + h * k3t_d[i];
          k4t_d[i] = so[i] + h * k3o_d[i];
        }
        StageDerivative<N>(p4, tmp, k4t_d, k4o_d);
        for (int i = 0; i < N; ++i) {
          st[i] += (h / 6.0) * (so[i] + 2.0 * k2t_d[i] + 2.0 * k3t_d[i] + k4t_d[i]);
          so[i] += (h / 6.0) * (k1o_d[i] + 2.0 * k2o_d[i] + 2.0 * k3o_d[i] + k4o_d[i]);
        }
        th = th + (h / 6.0) * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
        om = om + (h / 6.0) * (k1o + 2.0 * k2o + 2.0 * k3o + k4o);
      }
    }
    if (!seg_.final) {
      row(data_rows_, st, (th - parameters[3][0]) * sh.inv_c_theta, sh.inv_c_theta);
      row(data_rows_ + 1, so, (om - parameters[3][1]) * sh.inv_c_velocity, sh.inv_c_velocity);
    }
    if (double* jo = jacobians[1]; jo != nullptr) {  // ∂(θ + offset − data)·w / ∂offset = w
      for (int i = 0; i < data_rows_; ++i)
        jo[i] = sh.inv_sigma * d.weight[static_cast<std::size_t>(seg_.first + i)];
      for (int i = data_rows_; i < rows; ++i) jo[i] = 0.0;
    }
    if (!seg_.final)
      if (double* jn = jacobians[3]; jn != nullptr) {  // −1/c on the continuity rows
        std::fill(jn, jn + 2 * rows, 0.0);
        jn[2 * data_rows_] = -sh.inv_c_theta;
        jn[2 * (data_rows_ + 1) + 1] = -sh.inv_c_velocity;
      }
    return true;
  }

  const Shared* sh_;
  Segment seg_;
  int data_rows_;
  std::vector<int> free_;  // the free slots, in order: jet directions 2, 3, …
};

// The reference path (Shared::autodiff): the same residuals with autodiff over all blocks, kept
// to time and check the sensitivities against (bench/bench_fits.cpp).
struct JoinedSegmentCost {  // data residuals plus continuity with the next segment's start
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

struct FinalSegmentCost {  // the last segment of a log: data residuals only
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
    double* const offset = s->offset(static_cast<std::size_t>(seg.log));
    const int n = seg.last - seg.first + (seg.final ? 1 : 0);
    if (sh.autodiff && seg.final) {
      problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<FinalSegmentCost, ceres::DYNAMIC, kNumParams, 1, 2>(
              new FinalSegmentCost{&sh, seg}, n),
          nullptr, x, offset, s->state(k));
    } else if (sh.autodiff) {
      problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<JoinedSegmentCost, ceres::DYNAMIC, kNumParams, 1, 2, 2>(
              new JoinedSegmentCost{&sh, seg}, n + 2),
          nullptr, x, offset, s->state(k), s->state(k + 1));
    } else if (seg.final) {
      problem->AddResidualBlock(new SegmentCost(&sh, seg, f.slot), nullptr, x, offset, s->state(k));
    } else {
      problem->AddResidualBlock(new SegmentCost(&sh, seg, f.slot), nullptr, x, offset, s->state(k),
                                s->state(k + 1));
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
