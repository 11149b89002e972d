// registry.hpp: the registered analysis kinds, and every list of kinds derived from them.
//
// `AnalysisSpec` is the variant of all kinds; adding a kind is its own header and source (the
// struct with its descriptor: kind.hpp) plus one line in the variant below. The spec reader's
// choices, the drive checks, the quick profile, the runner's dispatch, the tables a spec may ask
// for and the figures it may draw all come from here; the `AnalysisKind` concept is checked for
// every alternative, and tests/spec/kinds_test.cpp walks them all.
//
//   for (const std::string& k : AnalysisKindNames()) ...;
//   std::vector<TableSchema> t = std::visit([](const auto& a) { return a.Tables(a); }, spec);
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "pipeline/kinds/constant.hpp"
#include "pipeline/kinds/curves.hpp"
#include "pipeline/kinds/experiment.hpp"
#include "pipeline/kinds/forced.hpp"
#include "pipeline/kinds/orbits.hpp"
#include "pipeline/kinds/quasi_static.hpp"
#include "pipeline/kinds/stepped_sine.hpp"
#include "pipeline/kinds/sweeps.hpp"
#include "pipeline/kinds/trajectory.hpp"

namespace magpend {

// One line per kind; the order is the order of `magpend --help` and of docs/specs.md.
using AnalysisSpec = std::variant<EquilibriaAnalysis,         //
                                  EquilibriumSweepAnalysis,   //
                                  PotentialAnalysis,          //
                                  TrajectoryAnalysis,         //
                                  ForcedResponseAnalysis,     //
                                  BifurcationAnalysis,        //
                                  HarmonicBalanceAnalysis,    //
                                  PeriodicOrbitAnalysis,      //
                                  ContinuationAnalysis,       //
                                  BifurcationCurvesAnalysis,  //
                                  PeriodMapAnalysis,          //
                                  BasinsAnalysis,             //
                                  RigAnalysis,                //
                                  FitAnalysis,                //
                                  LogsAnalysis,               //
                                  EquilibriumRampAnalysis,    //
                                  SmallOscillationsAnalysis,  //
                                  SteppedSineAnalysis,        //
                                  SteppedSineMapAnalysis,     //
                                  RigViewAnalysis>;

// The protocol source (rig or logs, and compared experiments) of a kind that runs a protocol
// (a member `ProtocolSource source`); nullptr for the others.
const ProtocolSource* ProtocolSourceOf(const AnalysisSpec& a);

// The experiment a kind draws beneath its figure and compares with (a member `std::string over`:
// continuation over a bifurcation diagram, bifurcation_curves over a period map); empty if none.
std::string DrawnOver(const AnalysisSpec& a);
// The tables of the `over` experiment that the figure draws beneath it, any of which will do
// (continuation: a bifurcation diagram's maxima or a harmonic balance; bifurcation_curves: a
// period map); empty for a kind without `over`.
std::vector<std::string> DrawnOverTables(const AnalysisSpec& a);

// The descriptor of the kind held.
const KindInfo& Info(const AnalysisSpec& a);

// Why `summary` does not fit the summary declared by a's kind ("" when it does).
std::string SummaryMismatch(const AnalysisSpec& a, const nlohmann::json& summary);
// Each kind's name with the JSON Schema of its summary, in the order of the variant.
std::vector<std::pair<std::string, nlohmann::json>> SummarySchemas();
// Its spec name, e.g. "period_map".
const char* AnalysisKindName(const AnalysisSpec& a);
// The descriptor of the kind named `name`; nullptr when none is.
const KindInfo* FindKind(const std::string& name);
// Every kind's name, in registration order.
std::vector<std::string> AnalysisKindNames();
// The tables the kind held can write (schemas), in order.
std::vector<TableSchema> AnalysisTables(const AnalysisSpec& a);
// How the report presents each kind (reports/kind_roles.hpp), from the descriptors.
std::vector<report::KindRole> ReportRoles();
// The figure kinds the named analysis kind can draw; the first is its default. Empty: no figure.
std::vector<std::string> FigureKinds(const std::string& analysis_kind);

// Reads analysis kind `name` (a registered one) from its map. Defined in registry.cpp.
AnalysisSpec ReadKind(const std::string& name, spec_detail::MapReader& m, const ExperimentSpec& s);
// The quick profile's cut of the kind held.
void ApplyQuick(AnalysisSpec* a);
// Runs the kind held.
AnalysisOutput RunKind(const AnalysisSpec& a, const RunContext& c);
// Whether the kind held spreads its tiles over the ranks of an MPI job (a kind says so with
// `static constexpr bool kTiled = true;`): `make report MPI=N` runs those under mpirun.
bool SpreadsTiles(const AnalysisSpec& a);
// The kind held's estimate of its cost (kind.hpp).
Cost EstimateKind(const AnalysisSpec& a, const ExperimentSpec& s);

}  // namespace magpend
