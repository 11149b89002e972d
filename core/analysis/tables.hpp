// tables.hpp: every data table the analyses write, declared once (name, columns in order with
// their units, whether it is written by default, what a row is, and how far two runs' values of
// each column may differ and still count as the same result).
//
// The analysis kinds (pipeline/kinds) build their tables from these schemas and declare which
// they write; the figures (renderers/figures), composites and the report read them back through
// the same schemas, by column name. A table whose columns depend on the run (the swept current of
// an equilibrium sweep, the swept parameter of a bifurcation diagram) has a function instead.
//
//   Table t = tables::kPeriodMap.Make();
//   t.AddRow({f, im, code, amplitude, closure, periods, exit});
#pragma once

#include <string>

#include "core/io/table_schema.hpp"

namespace magpend::tables {

// Equilibria at constant currents; a sweep puts the swept current ("i1_a" / "i2_a") first.
extern const TableSchema kEquilibria;
TableSchema SweptEquilibria(const std::string& swept_column);
// The paper's approximate roots (Eq. (13)) along a sweep: θ, whether the paper's case expects the
// root, and its deviation from Newton–Raphson, per root label.
TableSchema ApproximateRoots(const std::string& swept_column);
extern const TableSchema kPotential;
extern const TableSchema kExtrema;
extern const TableSchema kTrajectory;
extern const TableSchema kTrajectoryMaxima;
// Forced responses (simulated runs and logs alike): one block of rows per initial state `ic`.
extern const TableSchema kPortrait;
extern const TableSchema kStrobe;
extern const TableSchema kSpectrum;
extern const TableSchema kPeaks;
extern const TableSchema kResponses;
// Bifurcation diagrams over `parameter_column` ("frequency_hz" or "amplitude_a"); branch 0 fixed,
// 1 continued up, 2 continued down.
TableSchema BifurcationMaxima(const std::string& parameter_column);
TableSchema BifurcationPoints(const std::string& parameter_column);
// The values whose class and λ₁ disagree, checked by Newton shooting (check_by_shooting).
TableSchema BifurcationClassChecks(const std::string& parameter_column);
extern const TableSchema kBalance;
extern const TableSchema kSimulated;
extern const TableSchema kPeriodMap;
extern const TableSchema kPeriodMapReference;
// The attractor map beside a period map (settle_cap_periods): each cell's class after the long
// transient, whether it settled only then, and the periods integrated.
extern const TableSchema kAttractorMap;
extern const TableSchema kBasins;
extern const TableSchema kBasinEquilibria;
extern const TableSchema kCaptureTimes;
extern const TableSchema kGeometry;
extern const TableSchema kFitTrace;
extern const TableSchema kEstimates;
// Periodic orbits by shooting: one row per orbit, its multipliers, one period of each orbit.
extern const TableSchema kOrbits;
extern const TableSchema kOrbitMultipliers;
extern const TableSchema kOrbitSamples;
// A continued branch over `parameter_column` ("frequency_hz", "amplitude_a", "phase_rad",
// "alpha_rad"): its points and its bifurcation points (kind 0 fold, 1 branch point, 2 period
// doubling, 3 Neimark–Sacker).
TableSchema ContinuationBranch(const std::string& parameter_column);
TableSchema ContinuationEvents(const std::string& parameter_column);
// Curves of folds and period doublings over (f, Im1 = Im2) (kind 0 fold, 2 period doubling, as
// the branch events), and where each was started (a seed branch's event; curve −1: it lay on a
// curve already followed).
extern const TableSchema kCurvePoints;
extern const TableSchema kCurveStarts;
// A composite's agreement of models with an experiment (Figs 17–21).
extern const TableSchema kAgreement;
// Quasi-static measurements (Figs 2, 3's experiment): a current ramp read in windows (direction +1
// rising, −1 falling), its jumps (folds), the models' equilibria and quasi-static paths beside
// it (model = index into the spec's models), and the free decays after taps with their fits.
extern const TableSchema kSineSteps;
extern const TableSchema kSineMap;
extern const TableSchema kSineMaxima;
extern const TableSchema kSineBalance;
extern const TableSchema kRamp;
extern const TableSchema kRampFolds;
extern const TableSchema kModelEquilibria;
extern const TableSchema kModelPaths;
extern const TableSchema kModelFolds;
extern const TableSchema kDecays;
extern const TableSchema kDecaySamples;

// The tolerance of `column` in the table named `table` (data/<table>.csv), from the schemas of
// that name (`magpend compare`); kNumericTolerance for a table no schema declares.
Tolerance ToleranceOf(const std::string& table, const std::string& column);

}  // namespace magpend::tables
