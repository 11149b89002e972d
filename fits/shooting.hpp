// shooting.hpp: the multiple-shooting problem of a trajectory fit (internal to fits/; see
// trajectory_fit.hpp for the method): the prepared logs, their segments, the parameter blocks and
// the Ceres problem over them. trajectory_fit.cpp solves it and reports; profile.cpp re-solves it
// with one value held for the profile-likelihood intervals.
#pragma once

#include <string>
#include <vector>

#include <ceres/ceres.h>

#include "core/model/equation_of_motion.hpp"
#include "core/model/fit_parameters.hpp"
#include "core/model/pendulum.hpp"

namespace magpend::shooting {

constexpr int kNumParams = fit_slot::kCount;

// One log's fitted window, ready for the integrator.
struct LogData {
  std::string source;
  std::vector<double> t, theta, i1, i2, velocity;
  std::vector<double> acceleration;  // Savitzky–Golay, for the offset's start
  std::vector<double> mask;          // 0 for samples the reader excluded (glitches), else 1
  std::vector<double> weight;        // mask × the Huber weight of the last robust round
  std::string currents;              // how the drive was obtained
  double current_rms_a = 0.0;        // logged currents minus their fitted series (sine runs)
  // Sine runs with logged currents: each coefficient of a coil's fitted series, its standard
  // error times its basis function at the samples (empty otherwise).
  std::vector<std::vector<double>> current_modes_1, current_modes_2;
  long revolutions = 0;       // whole revolutions removed from θ before the fit
  double offset_start = 0.0;  // the offset's start value (or its known value), rad
  bool offset_known = false;  // held fixed
};

struct Segment {
  const LogData* data;
  int log;          // which log (its offset block)
  int first, last;  // sample indices; residuals at first..last-1 (and last for the final one)
  bool final;
};

// What every residual block shares: the model, the scale of each parameter (|start|, or 1 where
// the start is 0 or not finite), the bounds of the scaled parameters, 1/σ_θ, the RK4 substeps,
// whether α₂ follows α₁, the continuity weights and how the Jacobian is computed.
struct Shared {
  ModelKind model;
  double scale[kNumParams];
  double lower[kNumParams], upper[kNumParams];
  double inv_sigma;
  int substeps;
  bool tied_alpha;
  double inv_c_theta, inv_c_velocity;
  bool autodiff = false;  // the Jacobian by autodiff over all blocks (the reference path), not
                          // by the segments' forward sensitivities
};

// The segments and the parameter blocks, in one array: the model parameters x (scaled), one
// offset per log (rad), then each segment's start state (θ, θ̇). ceres::Covariance orders its
// columns by the blocks' addresses, so one array keeps its last bits independent of where the
// heap happens to place them. Copying a Shooting copies the blocks (the logs are shared).
struct Shooting {
  std::vector<Segment> segments;
  std::size_t logs = 0;
  int samples = 0;             // data residuals over all segments
  std::vector<double> blocks;  // x (kNumParams), offsets (logs), then (θ, θ̇) per segment
  double* x() { return blocks.data(); }
  [[nodiscard]] const double* x() const { return blocks.data(); }
  double* offset(std::size_t l) { return blocks.data() + kNumParams + l; }
  [[nodiscard]] const double* offset(std::size_t l) const { return blocks.data() + kNumParams + l; }
  double* state(std::size_t s) { return blocks.data() + kNumParams + logs + 2 * s; }
  [[nodiscard]] const double* state(std::size_t s) const {
    return blocks.data() + kNumParams + logs + 2 * s;
  }
};

// Which blocks move: the free slots of x and the free offsets.
struct Freedom {
  std::vector<bool> slot;    // kNumParams
  std::vector<bool> offset;  // one per log
};

// Cuts every log into segments of about segment_s (at least 2 samples; a short tail joins the
// last segment), started at the logged θ less the offset's start and the smoothed velocity.
Shooting CutSegments(const std::vector<LogData>& data, double segment_s,
                     const std::vector<double>& x0);

// The problem over s's blocks: bounds (sh.lower/upper) on the free slots, the fixed ones held
// by a SubsetManifold (x constant when none is free), fixed offsets constant, one residual block
// per segment.
void BuildProblem(const Shared& sh, const Freedom& f, Shooting* s, ceres::Problem* problem);

ceres::Solver::Options SolverOptions(const TrajectoryFitOptions& opt);

// The residuals in noise units, unweighted (θ_model + offset − θ at every sample), per log;
// *rms_continuity receives the RMS θ mismatch at the segment joins, and *model (when given) the
// model's θ at every sample of every log.
std::vector<std::vector<double>> EvaluateResiduals(const Shared& sh, const Shooting& s,
                                                   double* rms_continuity,
                                                   std::vector<std::vector<double>>* model);

// The equation's coefficients from parameter values P[slot] (models 1 and 2: η, μ are unused).
template <class T>
ModelCoefficients<T> CoefficientsFromSlots(const T* P, bool tied_alpha) {
  using namespace fit_slot;
  ModelCoefficients<T> m;
  m.j = P[kJ];
  m.beta = P[kBeta];
  m.c = P[kC];
  m.gamma = P[kGamma];
  m.mc = P[kMc];
  m.ms = P[kMs];
  m.vs = P[kVs];
  m.chi = P[kChi];
  m.alpha_1 = P[kAlpha1];
  m.alpha_2 = tied_alpha ? P[kAlpha1] : P[kAlpha2];
  m.sigma = P[kSigma];
  m.epsilon = P[kEpsilon];
  m.a = P[kA];
  m.b = P[kB];
  return m;
}

// θ̈ from the scaled parameter block (the fit's slots), for doubles.
double Acceleration(const Shared& sh, const double* x, double theta, double velocity, double i1,
                    double i2);

}  // namespace magpend::shooting
