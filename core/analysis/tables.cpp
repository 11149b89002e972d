#include "core/analysis/tables.hpp"

#include "core/analysis/equilibria.hpp"

namespace magpend::tables {
namespace {

// Columns compared exactly (codes, labels, indices, flags), then any other per-column tolerance.
std::vector<std::pair<std::string, Tolerance>> Exact(
    std::initializer_list<const char*> columns,
    std::vector<std::pair<std::string, Tolerance>> others = {}) {
  std::vector<std::pair<std::string, Tolerance>> out;
  for (const char* c : columns) out.emplace_back(c, kExactTolerance);
  for (auto& o : others) out.push_back(std::move(o));
  return out;
}

}  // namespace

const TableSchema kEquilibria{"equilibria",
                              {"index", "theta_rad", "stable", "degenerate", "eig1_re_per_s",
                               "eig1_im_per_s", "eig2_re_per_s", "eig2_im_per_s"},
                              true,
                              "one equilibrium: θ, stability, degeneracy, Jacobian eigenvalues",
                              kNumericTolerance,
                              Exact({"index", "stable", "degenerate"})};

TableSchema SweptEquilibria(const std::string& swept_column) {
  return kEquilibria.WithLeadingColumn(swept_column);
}

TableSchema ApproximateRoots(const std::string& swept_column) {
  TableSchema s{"approximate_roots",
                {swept_column},
                true,
                "one sweep value: the roots of Eq. (13), the expected ones, their deviation"};
  for (const char* l : magpend::ApproximateRoots::kLabels)
    s.column_tolerances.emplace_back(std::string("expected_") + l, kExactTolerance);
  for (const char* l : magpend::ApproximateRoots::kLabels)
    s.columns.push_back(std::string("theta_") + l + "_rad");
  for (const char* l : magpend::ApproximateRoots::kLabels)
    s.columns.push_back(std::string("expected_") + l);
  for (const char* l : magpend::ApproximateRoots::kLabels)
    s.columns.push_back(std::string("deviation_") + l + "_rad");
  return s;
}

const TableSchema kPotential{"potential", {"theta_rad", "potential_j"}, true, "U(θ) on a grid"};
const TableSchema kExtrema{"extrema",
                           {"theta_rad", "potential_j", "minimum"},
                           true,
                           "one extremum of U",
                           kNumericTolerance,
                           Exact({"minimum"})};
const TableSchema kTrajectory{
    "trajectory",
    {"t_s", "theta_rad", "velocity_rad_per_s", "i1_a", "i2_a", "energy_j"},
    true,
    "one output sample of the trajectory"};
const TableSchema kTrajectoryMaxima{"maxima", {"t_s", "theta_rad"}, true, "one local maximum of θ"};
const TableSchema kPortrait{"portrait",
                            {"ic", "t_s", "theta_rad", "velocity_rad_per_s"},
                            true,
                            "one sample of the sampled window, per initial state",
                            kNumericTolerance,
                            Exact({"ic"})};
const TableSchema kStrobe{"strobe",
                          {"ic", "k", "t_s", "theta_rad", "velocity_rad_per_s"},
                          true,
                          "one stroboscopic point (t = kT), per initial state",
                          kNumericTolerance,
                          Exact({"ic", "k"})};
const TableSchema kSpectrum{"spectrum",
                            {"ic", "frequency_hz", "amplitude_rad"},
                            true,
                            "one bin of the amplitude spectrum of θ, per initial state",
                            kNumericTolerance,
                            Exact({"ic"})};
const TableSchema kPeaks{"peaks",
                         {"ic", "frequency_hz", "amplitude_rad", "numerator", "denominator"},
                         true,
                         "one spectral peak as a fraction of f, per initial state",
                         kNumericTolerance,
                         Exact({"ic", "numerator", "denominator"})};
const TableSchema kResponses{"responses",
                             {"ic", "theta0_rad", "velocity0_rad_per_s", "period_code",
                              "amplitude_rad", "lyapunov_per_s", "attractor"},
                             true,
                             "one response: initial state, period code, amplitude, λ, attractor",
                             kNumericTolerance,
                             Exact({"ic", "period_code", "attractor"})};

TableSchema BifurcationMaxima(const std::string& parameter_column) {
  return {"maxima",
          {"branch", parameter_column, "theta_max_rad"},
          true,
          "one local maximum of θ at one parameter value of one branch",
          kNumericTolerance,
          Exact({"branch"})};
}

TableSchema BifurcationPoints(const std::string& parameter_column) {
  return {"points",
          {"branch", parameter_column, "period_code", "amplitude_rad", "lyapunov_per_s", "ok"},
          true,
          "one parameter value of one branch",
          kNumericTolerance,
          Exact({"branch", "period_code", "ok"})};
}

TableSchema BifurcationClassChecks(const std::string& parameter_column) {
  return {"class_checks",
          {"branch", parameter_column, "period_code", "lyapunov_per_s", "refined_code", "converged",
           "orbit_period", "stable", "max_abs_multiplier", "residual"},
          true,
          "one value whose class and largest Lyapunov exponent disagree, checked by Newton "
          "shooting from its last strobe point: the class after the check",
          kNumericTolerance,
          Exact({"branch", "period_code", "refined_code", "converged", "orbit_period", "stable"},
                {{"residual", {1e-6, 0}}})};
}

const TableSchema kBalance{"balance",
                           {"amplitude_a", "kind", "theta_m_rad", "stable"},
                           true,
                           "kind 0: a branch of our balance (stable 0/1); 1: a root of Eq. (20)",
                           kNumericTolerance,
                           Exact({"kind", "stable"})};
const TableSchema kSimulated{
    "simulated",
    {"amplitude_a", "model", "theta_m_rad", "escaped"},
    true,
    "model 0 approximate, 1 model 1, 2 model 2: simulated f/2 amplitude (NaN when escaped)",
    kNumericTolerance,
    Exact({"model", "escaped"})};
const TableSchema kPeriodMap{"map",
                             {"frequency_hz", "amplitude_a", "period_code", "amplitude_rad",
                              "closure_rad", "periods_integrated", "exit_period"},
                             true,
                             "one cell of the period map",
                             kNumericTolerance,
                             Exact({"period_code", "periods_integrated", "exit_period"})};
const TableSchema kPeriodMapReference{"reference",
                                      {"frequency_hz", "amplitude_a", "map_code", "reference_code"},
                                      true,
                                      "one cell checked by SUNDIALS",
                                      kNumericTolerance,
                                      Exact({"map_code", "reference_code"})};
const TableSchema kAttractorMap{
    "attractor_map",
    {"frequency_hz", "amplitude_a", "period_code", "settled_late", "periods_integrated"},
    true,
    "one cell of the attractor map: the class after the long transient (settle_cap_periods) for "
    "cells of class 11 after the fixed one, else the fixed transient's class; settled_late 1 "
    "where a class-11 cell settled by the cap",
    kNumericTolerance,
    Exact({"period_code", "settled_late", "periods_integrated"})};
const TableSchema kBasins{"basins",
                          {"theta_index", "velocity_index", "label"},
                          true,
                          "one cell: the label of the stable equilibrium it settles to (-1 none)",
                          kNumericTolerance,
                          Exact({"theta_index", "velocity_index", "label"})};
const TableSchema kBasinEquilibria{
    "equilibria",
    {"theta_rad", "stable", "label", "potential_j", "basin_fraction"},
    true,
    "one equilibrium, its basin label and fraction",
    kNumericTolerance,
    Exact({"stable", "label"}, {{"basin_fraction", {1e-12, 0}}})};
const TableSchema kCaptureTimes{"capture_times",
                                {"theta_index", "velocity_index", "capture_time_s"},
                                false,
                                "one cell: the time it was captured",
                                kNumericTolerance,
                                Exact({"theta_index", "velocity_index"})};
const TableSchema kGeometry{"geometry",
                            {"point", "x_m", "y_m", "z_m"},
                            true,
                            "0 pivot, 1 magnet, 2 coil 1 face, 3 coil 2 face",
                            kNumericTolerance,
                            Exact({"point"})};
const TableSchema kFitTrace{"fit_trace",
                            {"log", "t_s", "theta_data_rad", "theta_model_rad"},
                            true,
                            "one sample of a fitted log: data and the fitted model",
                            kNumericTolerance,
                            Exact({"log"})};
const TableSchema kEstimates{
    "estimates",
    {"index", "start", "value", "ci95_lo", "ci95_hi", "linear_lo", "linear_hi", "truth"},
    true,
    "one fitted value (free parameters, then the logs' offsets): start, estimate, 95 % interval "
    "(profile), linearised interval, truth",
    kNumericTolerance,
    Exact({"index"})};
const TableSchema kAgreement{
    "agreement",
    {"model_index", "ic", "code_experiment", "code_model", "dominant_hz_experiment",
     "dominant_hz_model", "amplitude_experiment_rad", "amplitude_model_rad",
     "portrait_distance_rad"},
    true,
    "one model and initial state against the experiment",
    kNumericTolerance,
    Exact({"model_index", "ic", "code_experiment", "code_model"})};

const TableSchema kOrbits{
    "orbits",
    {"orbit", "period", "stable", "theta0_rad", "velocity0_rad_per_s", "theta_max_rad",
     "theta_min_rad", "max_abs_multiplier", "residual", "iterations"},
    true,
    "one periodic orbit found by shooting: its strobe point at t0, extent, "
    "largest |μ|, residual ‖Pⁿ(x) − x‖",
    kNumericTolerance,
    Exact({"orbit", "period", "stable", "iterations"}, {{"residual", {1e-6, 0}}})};
const TableSchema kOrbitMultipliers{"multipliers",
                                    {"orbit", "index", "real", "imag", "modulus"},
                                    true,
                                    "one Floquet multiplier of one orbit",
                                    kNumericTolerance,
                                    Exact({"orbit", "index"})};
const TableSchema kOrbitSamples{"orbit_samples",
                                {"orbit", "t_s", "theta_rad", "velocity_rad_per_s", "strobe"},
                                true,
                                "one sample of one period of an orbit (strobe 1 at t0 + kT)",
                                kNumericTolerance,
                                Exact({"orbit", "strobe"})};

TableSchema ContinuationBranch(const std::string& parameter_column) {
  return {
      "branch",
      {"point", "branch", parameter_column, "period", "stable", "theta_max_rad", "theta_min_rad",
       "theta0_rad", "velocity0_rad_per_s", "mu1_real", "mu1_imag", "mu2_real", "mu2_imag",
       "max_abs_multiplier", "test_fold", "test_period_doubling", "residual", "theta_half_rad"},
      true,
      "one point of a continued branch (the orbit's strobe point, extent, multipliers and f/2 "
      "amplitude theta_m, 0 for odd periods); branch 0 is the one started from, k > 0 the "
      "k-th switched at a period doubling",
      kNumericTolerance,
      Exact({"point", "branch", "period", "stable"}, {{"residual", {1e-6, 0}}})};
}

TableSchema ContinuationEvents(const std::string& parameter_column) {
  return {"branch_events",
          {"event", "branch", "kind", parameter_column, "period", "theta_max_rad", "theta0_rad",
           "velocity0_rad_per_s", "mu1_real", "mu1_imag", "mu2_real", "mu2_imag", "located",
           "theta_half_rad"},
          true,
          "one bifurcation point: kind 0 fold, 1 branch point, 2 period doubling, 3 "
          "Neimark–Sacker (theta_half_rad: the orbit's f/2 amplitude)",
          kNumericTolerance,
          Exact({"event", "branch", "kind", "period", "located"})};
}

const TableSchema kCurvePoints{
    "curve_points",
    {"curve", "point", "kind", "period", "frequency_hz", "amplitude_a", "theta0_rad",
     "velocity0_rad_per_s", "mu1_real", "mu1_imag", "mu2_real", "mu2_imag", "other_modulus",
     "residual", "test"},
    true,
    "one point of a curve of bifurcations over (f, Im1 = Im2): kind 0 fold, 2 period doubling; "
    "the orbit's strobe point and multipliers, |mu| of the non-critical multiplier",
    kNumericTolerance,
    Exact({"curve", "point", "kind", "period"}, {{"residual", {1e-6, 0}}, {"test", {1e-6, 0}}})};
const TableSchema kCurveStarts{
    "curve_starts",
    {"seed", "kind", "period", "frequency_hz", "amplitude_a", "curve", "located"},
    true,
    "one fold or period doubling on a seed's branch in f and the curve followed from it (-1: it "
    "lay on a curve already followed, -2: max_curves reached, -3: its start did not converge)",
    kNumericTolerance,
    Exact({"seed", "kind", "period", "curve", "located"})};

const TableSchema kSineSteps{
    "sine_steps",
    {"source", "visit", "level", "direction", "value", "period_code", "closure_rad",
     "half_range_rad", "theta_m_rad", "mean_rad", "lag_rad", "ok"},
    true,
    "one visit of a stepped sine read from source 0 (the experiment) or 1.. (the simulated "
    "models, in the order of analysis.summary.sources); value: frequency (Hz) or amplitude (A)",
    kNumericTolerance,
    Exact({"source", "visit", "level", "direction", "period_code", "ok"})};
const TableSchema kSineMap{
    "sine_map",
    {"frequency_hz", "amplitude_a", "period_code_up", "period_code_down", "half_range_up_rad",
     "half_range_down_rad", "hysteresis"},
    true,
    "one cell of a measured period map (frequency-major): the classes and half ranges of its "
    "rising and falling visits (-1: not read), hysteresis 1 where they differ",
    kNumericTolerance,
    Exact({"period_code_up", "period_code_down", "hysteresis"})};
const TableSchema kSineMaxima{"sine_maxima",
                              {"source", "visit", "direction", "value", "theta_max_rad"},
                              true,
                              "one local maximum of theta in a visit's read window",
                              kNumericTolerance,
                              Exact({"source", "visit", "direction"})};
const TableSchema kSineBalance{
    "sine_balance",
    {"model", "amplitude_a", "kind", "theta_m_rad", "stable"},
    true,
    "a compared harmonic_balance experiment's balance table (model: its index in "
    "analysis.summary.models; kind 0 our balance, 1 Eq. (20))",
    kNumericTolerance,
    Exact({"model", "kind", "stable"})};
const TableSchema kRamp{"ramp",
                        {"t_s", "current_a", "theta_rad", "direction", "settled"},
                        true,
                        "one averaging window of a ramp log: swept current, mean angle, direction",
                        kNumericTolerance,
                        Exact({"direction", "settled"})};
const TableSchema kRampFolds{
    "ramp_folds",
    {"direction", "current_a", "theta_before_rad", "theta_after_rad", "t_s"},
    true,
    "one jump of a ramp: the current before it, the branches left and "
    "reached",
    kNumericTolerance,
    Exact({"direction"})};
const TableSchema kModelEquilibria{"model_equilibria",
                                   {"model", "current_a", "theta_rad", "stable", "eig1_re_per_s",
                                    "eig1_im_per_s", "eig2_re_per_s", "eig2_im_per_s"},
                                   true,
                                   "one equilibrium of a compared model's sweep",
                                   kNumericTolerance,
                                   Exact({"model", "stable"})};
const TableSchema kModelPaths{"model_paths",
                              {"model", "direction", "current_a", "theta_rad"},
                              true,
                              "one value of a model's quasi-static path along the ramp",
                              kNumericTolerance,
                              Exact({"model", "direction"})};
const TableSchema kModelFolds{
    "model_folds",
    {"model", "direction", "current_a", "theta_before_rad", "theta_after_rad"},
    true,
    "one jump of a model's quasi-static path (its saddle-node current)",
    kNumericTolerance,
    Exact({"model", "direction"})};
const TableSchema kDecays{"decays",
                          {"level", "direction", "current_a", "theta_eq_rad", "re_per_s",
                           "im_per_s", "amplitude_rad", "rms_residual_rad", "ok"},
                          true,
                          "one free decay after a tap: the fitted eigenvalue σ ± iω",
                          kNumericTolerance,
                          Exact({"level", "direction", "ok"})};
const TableSchema kDecaySamples{"decay_samples",
                                {"level", "t_s", "theta_rad", "fit_theta_rad"},
                                false,
                                "one sample of a free decay's window with the fit",
                                kNumericTolerance,
                                Exact({"level"})};

Tolerance ToleranceOf(const std::string& table, const std::string& column) {
  static const std::vector<TableSchema> all = {kEquilibria,
                                               ApproximateRoots(""),
                                               kPotential,
                                               kExtrema,
                                               kTrajectory,
                                               kTrajectoryMaxima,
                                               kPortrait,
                                               kStrobe,
                                               kSpectrum,
                                               kPeaks,
                                               kResponses,
                                               BifurcationMaxima(""),
                                               BifurcationPoints(""),
                                               BifurcationClassChecks(""),
                                               kBalance,
                                               kSimulated,
                                               kPeriodMap,
                                               kPeriodMapReference,
                                               kAttractorMap,
                                               kBasins,
                                               kBasinEquilibria,
                                               kCaptureTimes,
                                               kGeometry,
                                               kFitTrace,
                                               kEstimates,
                                               kAgreement,
                                               kOrbits,
                                               kOrbitMultipliers,
                                               kOrbitSamples,
                                               ContinuationBranch(""),
                                               ContinuationEvents(""),
                                               kCurvePoints,
                                               kCurveStarts,
                                               kSineSteps,
                                               kSineMap,
                                               kSineMaxima,
                                               kSineBalance,
                                               kRamp,
                                               kRampFolds,
                                               kModelEquilibria,
                                               kModelPaths,
                                               kModelFolds,
                                               kDecays,
                                               kDecaySamples};
  const TableSchema* first = nullptr;
  for (const TableSchema& s : all) {
    if (s.name != table) continue;
    if (first == nullptr) first = &s;
    for (const auto& [name, t] : s.column_tolerances)
      if (name == column) return t;
  }
  return first != nullptr ? first->tolerance : kNumericTolerance;
}

}  // namespace magpend::tables
