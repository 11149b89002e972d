// quasi_static.hpp: what a rig owner measures first, read from encoder logs (Figs 2 and 3's
// experiment): the equilibrium angle against a slowly ramped current, with the fold currents where
// the pendulum jumps to another branch, and the small oscillations after a tap (a free decay),
// whose frequency and damping are the linearisation's eigenvalues. Pure functions of sampled
// data and of the models' equilibria: the same code reads the virtual rig's logs and a user's.
//
// Ramp (ReadRamp). θ and the swept coil's logged current are averaged over consecutive windows of
// window_s; the direction of each window is the sign of the current's change around it. A change
// of the mean angle larger than jump_rad within 1 s is a jump (near a fold the pendulum may creep
// before it runs: the passage past a saddle-node is slow); the fold current is the current of the
// last window before the first step above jump_rad / 4. Windows less than settle_s after the jump
// (the pendulum still swinging about its new branch) are unsettled and left out of comparisons.
//
// Models (FollowStableBranch). A model's quasi-static path is the stable equilibrium followed
// through its sweep values in the ramp's order, each time the one nearest the previous angle; a
// step larger than jump_rad is the model's jump, and the last value before it its saddle-node
// (fold) current, to within the sweep's spacing.
//
// Free decay (FitFreeDecay). θ(t) = θeq + e^{σ τ} (a cos ω τ + b sin ω τ), τ = t − t0, fitted by
// variable projection: (θeq, a, b) by linear least squares for each (σ, ω), (σ, ω) by Nelder–Mead
// from the zero crossings' frequency and the peaks' decay. λ = σ ± iω.
//
// Against the models (CompareRampToModel, CountCoexistence, CompareDecays). A ramp is compared with
// a model's quasi-static paths in its own range: the path in the ramp's first direction from the
// first settled window's angle, then back from where it ended; the RMS angle difference over the
// settled windows (each against the path of its direction), and each fold of the ramp paired
// with the nearest unpaired fold of the model in the same direction. Two states coexist at a
// current of a grid where the rising and falling angles differ by more than jump_rad. A free
// decay is compared with the model's stable equilibrium at the nearest sweep value (then the
// nearest angle): Re the larger real part of its eigenvalues, Im the larger |Im|.
//
//   RampReading r = ReadRamp(t, theta, i2, RampOptions{});
//   QuasiStaticPath up = FollowStableBranch(model_branches, r.points.front().theta_rad, +1, 0.15);
//   RampModelComparison c = CompareRampToModel(r, model_branches, {.from_a = -2, .to_a = 2});
//   DecayFit d = FitFreeDecay(t_window, theta_window);   // d.re_per_s, d.im_per_s
//   DecayComparison e = CompareDecays({{i, d.theta_eq_rad, d.re_per_s, d.im_per_s}}, model_eq);
#pragma once

#include <map>
#include <string>
#include <vector>

namespace magpend {

struct RampOptions {
  double window_s = 0.25;  // averaging window, s
  double jump_rad = 0.15;  // a step of the window mean larger than this is a jump, rad
  double settle_s = 1.5;   // windows this soon after a jump are transient, s
  double skip_s = 0.0;     // the log's first seconds (settling at the first current) left out
  [[nodiscard]] bool IsValid(std::string* why) const;
};

struct RampPoint {
  double t_s = 0.0;        // window centre
  double current_a = 0.0;  // the swept coil's mean current over the window
  double theta_rad = 0.0;  // mean angle over the window
  int direction = 0;       // +1 current rising, −1 falling
  bool settled = true;     // not within settle_s after a jump
};

struct RampFold {
  int direction = 0;              // of the ramp where the jump happens
  double current_a = 0.0;         // the current just before the jump
  double theta_before_rad = 0.0;  // the branch left
  double theta_after_rad = 0.0;   // the branch reached (the first settled window after)
  double t_s = 0.0;               // when (ramps), 0 for a model's path
};

struct RampReading {
  std::vector<RampPoint> points;
  std::vector<RampFold> folds;
};

RampReading ReadRamp(const std::vector<double>& t_s, const std::vector<double>& theta_rad,
                     const std::vector<double>& current_a, const RampOptions& options);

// A model's stable equilibria per value of the swept current (increasing values).
struct BranchSet {
  std::vector<double> current_a;
  std::vector<std::vector<double>> stable_theta_rad;  // per value, increasing
};

struct QuasiStaticPath {
  std::vector<double> current_a, theta_rad;  // in the order followed
  std::vector<RampFold> folds;
};

// Follows the stable equilibrium nearest start_theta_rad at the first value of `direction`
// (+1: increasing currents, −1: decreasing), as described above. Values without a stable
// equilibrium are skipped.
QuasiStaticPath FollowStableBranch(const BranchSet& b, double start_theta_rad, int direction,
                                   double jump_rad);

// The model path's angle at `current_a` (the nearest of its values, never interpolated across a
// jump); NaN outside its range.
double PathAngleAt(const QuasiStaticPath& p, double current_a);

struct DecayFit {
  bool ok = false;
  std::string message;                  // why not ok
  double theta_eq_rad = 0.0;            // the equilibrium oscillated about
  double re_per_s = 0.0;                // σ: the decay rate's sign-carrying real part, 1/s
  double im_per_s = 0.0;                // ω: the angular frequency, rad/s
  double cos_rad = 0.0, sin_rad = 0.0;  // a and b
  double amplitude_rad = 0.0;           // √(a² + b²) at t0
  double rms_residual_rad = 0.0;        // of the fit
  int samples = 0;
  int crossings = 0;  // zero crossings of θ − θeq found for the start value
};

// Fits the free decay sampled at t_s (increasing; t0 = t_s.front()). Needs ≥ 3 crossings of the
// equilibrium (1.5 periods) and ≥ 20 samples.
DecayFit FitFreeDecay(const std::vector<double>& t_s, const std::vector<double>& theta_rad);
// The fitted curve at τ = t − t0.
double DecayCurve(const DecayFit& f, double tau_s);

// --- against the models --------------------------------------------------------------------------

// The angle of the settled windows of one direction (+1, −1) nearest current_a within tol_a, else
// NaN (of windows equally near, the last).
double RampAngleAt(const RampReading& r, int direction, double current_a, double tol_a);

// The currents k·step_a (k integer) from the smallest to the largest current of the settled
// windows (empty when none is settled), accumulated from the first.
std::vector<double> SettledCurrentGrid(const RampReading& r, double step_a);

// The first settled window, nullptr when none is.
const RampPoint* FirstSettled(const RampReading& r);

struct RampModelOptions {
  double from_a = 0.0;     // the ramp's first current, A
  double to_a = 1.0;       // the current it turns at, A (!= from_a)
  double jump_rad = 0.15;  // RampOptions::jump_rad: a model's step larger than this is a jump, rad
};

// A fold of the ramp and the model's fold paired with it.
struct FoldPair {
  int direction = 0;          // +1 rising, −1 falling
  double experiment_a = 0.0;  // the ramp's fold current
  bool matched = false;       // the model has an unpaired fold of this direction
  double model_a = 0.0;       // its current (matched only)
  double difference_a = 0.0;  // experiment_a − model_a (matched only)
};

struct RampModelComparison {
  int first_direction = 1;  // +1 when to_a > from_a
  QuasiStaticPath first;    // the model's path in the first direction
  QuasiStaticPath second;   // and back
  int compared_windows = 0;
  double rms_theta_rad = 0.0;                   // NaN when no window is compared
  double max_abs_theta_rad = 0.0;               // 0 when none is
  std::vector<FoldPair> folds;                  // one per fold of the ramp, in its order
  std::vector<RampFold> unmatched_model_folds;  // the first path's, then the second's
  // The path of a direction: `first` for first_direction, else `second`.
  const QuasiStaticPath& PathOf(int direction) const {
    return direction == first_direction ? first : second;
  }
  // The model's folds: the first path's, then the second's.
  std::vector<RampFold> ModelFolds() const;
};
// The ramp against one model's stable equilibria (values outside [from_a, to_a] left out, 1e-9 A
// of slack), as described above.
RampModelComparison CompareRampToModel(const RampReading& r, const BranchSet& model,
                                       const RampModelOptions& options);

// Where two states coexist: at each current k, up[k] and down[k] are the rising and falling
// angles (NaN: none), counted in group[k] (a claim's number) when both are finite, as two states
// when they differ by more than jump_rad.
struct CoexistenceCount {
  int compared = 0;
  int two_states = 0;
  double Share() const { return compared ? static_cast<double>(two_states) / compared : 0.0; }
};
std::map<int, CoexistenceCount> CountCoexistence(const std::vector<double>& up,
                                                 const std::vector<double>& down,
                                                 const std::vector<int>& group, double jump_rad);

// The samples of [begin_s, end_s) of a log and the mean of their finite currents (NaN: none).
struct SampleWindow {
  std::vector<double> t_s, theta_rad;
  double mean_current_a = 0.0;
};
SampleWindow WindowOf(const std::vector<double>& t_s, const std::vector<double>& theta_rad,
                      const std::vector<double>& current_a, double begin_s, double end_s);

// A model's equilibria along a sweep, one row each: its current, angle, stability (> 0.5: stable)
// and the two eigenvalues of the linearisation.
struct ModelEquilibria {
  std::vector<double> current_a, theta_rad, stable;
  std::vector<double> re1_per_s, im1_per_s, re2_per_s, im2_per_s;
};
// A fitted free decay: at current_a about theta_rad, λ = re_per_s ± i·im_per_s.
struct MeasuredDecay {
  double current_a = 0.0, theta_rad = 0.0, re_per_s = 0.0, im_per_s = 0.0;
};
struct DecayPair {
  MeasuredDecay experiment;
  double model_theta_rad = 0.0;  // the model's equilibrium paired with it
  double model_re_per_s = 0.0;   // its larger real part
  double model_im_per_s = 0.0;   // its larger |Im|
};
struct DecayComparison {
  int compared = 0;  // decays with a stable model equilibrium to pair with
  // Over the compared decays (NaN when none): experiment − model.
  double rms_re_difference_per_s = 0.0, mean_re_difference_per_s = 0.0;
  double rms_im_difference_per_s = 0.0, rms_frequency_difference_hz = 0.0;
  double rms_relative_frequency_difference = 0.0;  // of Im relative to the model's (Im > 0 only)
  double max_relative_frequency_difference = 0.0;  // 0 when none
  std::vector<DecayPair> pairs;
};
// Each decay against the model's stable equilibrium at the nearest current (within 1e-12 A: then
// the nearest angle), as described above.
DecayComparison CompareDecays(const std::vector<MeasuredDecay>& decays, const ModelEquilibria& m);

}  // namespace magpend
