#include "core/analysis/tables.hpp"

#include "core/analysis/equilibria.hpp"

namespace magpend::tables {

const TableSchema kEquilibria{"equilibria",
                              {"index", "theta_rad", "stable", "degenerate", "eig1_re_per_s",
                               "eig1_im_per_s", "eig2_re_per_s", "eig2_im_per_s"},
                              true,
                              "one equilibrium: θ, stability, degeneracy, Jacobian eigenvalues"};

TableSchema SweptEquilibria(const std::string& swept_column) {
  return kEquilibria.WithLeadingColumn(swept_column);
}

TableSchema ApproximateRoots(const std::string& swept_column) {
  TableSchema s{"approximate_roots",
                {swept_column},
                true,
                "one sweep value: EQUAT13's roots, the expected ones, their deviation"};
  for (const char* l : magpend::ApproximateRoots::kLabels)
    s.columns.push_back(std::string("theta_") + l + "_rad");
  for (const char* l : magpend::ApproximateRoots::kLabels)
    s.columns.push_back(std::string("expected_") + l);
  for (const char* l : magpend::ApproximateRoots::kLabels)
    s.columns.push_back(std::string("deviation_") + l + "_rad");
  return s;
}

const TableSchema kPotential{"potential", {"theta_rad", "potential_j"}, true, "U(θ) on a grid"};
const TableSchema kExtrema{
    "extrema", {"theta_rad", "potential_j", "minimum"}, true, "one extremum of U"};
const TableSchema kTrajectory{
    "trajectory",
    {"t_s", "theta_rad", "velocity_rad_per_s", "i1_a", "i2_a", "energy_j"},
    true,
    "one output sample of the trajectory"};
const TableSchema kTrajectoryMaxima{"maxima", {"t_s", "theta_rad"}, true, "one local maximum of θ"};
const TableSchema kPortrait{"portrait",
                            {"ic", "t_s", "theta_rad", "velocity_rad_per_s"},
                            true,
                            "one sample of the sampled window, per initial state"};
const TableSchema kStrobe{"strobe",
                          {"ic", "k", "t_s", "theta_rad", "velocity_rad_per_s"},
                          true,
                          "one stroboscopic point (t = kT), per initial state"};
const TableSchema kSpectrum{"spectrum",
                            {"ic", "frequency_hz", "amplitude_rad"},
                            true,
                            "one bin of the amplitude spectrum of θ, per initial state"};
const TableSchema kPeaks{"peaks",
                         {"ic", "frequency_hz", "amplitude_rad", "numerator", "denominator"},
                         true,
                         "one spectral peak as a fraction of f, per initial state"};
const TableSchema kResponses{"responses",
                             {"ic", "theta0_rad", "velocity0_rad_per_s", "period_code",
                              "amplitude_rad", "lyapunov_per_s", "attractor"},
                             true,
                             "one response: initial state, period code, amplitude, λ, attractor"};

TableSchema BifurcationMaxima(const std::string& parameter_column) {
  return {"maxima",
          {"branch", parameter_column, "theta_max_rad"},
          true,
          "one local maximum of θ at one parameter value of one branch"};
}

TableSchema BifurcationPoints(const std::string& parameter_column) {
  return {"points",
          {"branch", parameter_column, "period_code", "amplitude_rad", "lyapunov_per_s", "ok"},
          true,
          "one parameter value of one branch"};
}

const TableSchema kBalance{"balance",
                           {"amplitude_a", "kind", "theta_m_rad", "stable"},
                           true,
                           "kind 0: a branch of our balance (stable 0/1); 1: a root of EQUAT16"};
const TableSchema kSimulated{
    "simulated",
    {"amplitude_a", "model", "theta_m_rad", "escaped"},
    true,
    "model 0 approximate, 1 model 1, 2 model 2: simulated f/2 amplitude (NaN when escaped)"};
const TableSchema kPeriodMap{"map",
                             {"frequency_hz", "amplitude_a", "period_code", "amplitude_rad",
                              "closure_rad", "periods_integrated", "exit_period"},
                             true,
                             "one cell of the period map"};
const TableSchema kPeriodMapReference{"reference",
                                      {"frequency_hz", "amplitude_a", "map_code", "reference_code"},
                                      true,
                                      "one cell checked by SUNDIALS"};
const TableSchema kBasins{"basins",
                          {"theta_index", "velocity_index", "label"},
                          true,
                          "one cell: the label of the stable equilibrium it settles to (-1 none)"};
const TableSchema kBasinEquilibria{
    "equilibria",
    {"theta_rad", "stable", "label", "potential_j", "basin_fraction"},
    true,
    "one equilibrium, its basin label and fraction"};
const TableSchema kCaptureTimes{"capture_times",
                                {"theta_index", "velocity_index", "capture_time_s"},
                                false,
                                "one cell: the time it was captured"};
const TableSchema kGeometry{"geometry",
                            {"point", "x_m", "y_m", "z_m"},
                            true,
                            "0 pivot, 1 magnet, 2 coil 1 face, 3 coil 2 face"};
const TableSchema kFitTrace{"fit_trace",
                            {"log", "t_s", "theta_data_rad", "theta_model_rad"},
                            true,
                            "one sample of a fitted log: data and the fitted model"};
const TableSchema kEstimates{
    "estimates",
    {"index", "start", "value", "ci95_lo", "ci95_hi", "linear_lo", "linear_hi", "truth"},
    true,
    "one fitted value (free parameters, then the logs' offsets): start, "
    "estimate, 95 % interval (profile), linearised interval, truth"};
const TableSchema kAgreement{
    "agreement",
    {"model_index", "ic", "code_experiment", "code_model", "dominant_hz_experiment",
     "dominant_hz_model", "amplitude_experiment_rad", "amplitude_model_rad",
     "portrait_distance_rad"},
    true,
    "one model and initial state against the experiment"};

}  // namespace magpend::tables
