// kind_roles.hpp: how the report presents the results of each analysis kind.
//
// The report reads result.json files, which name their analysis kind; what it does with a kind
// (which column of a figure section the result fills, which agreement table it carries, whether
// it belongs to the bifurcation-structure section) is a property of that kind, declared here and
// filled in by each kind's descriptor (pipeline/kinds, `KindInfo::role`). The caller hands the
// table to the report (`ReportOptions::roles`, from `ReportRoles()` of pipeline/kinds/registry),
// so reports/ never asks for a kind by its name and the layers still point down: reports/
// declares, pipeline/ implements.
//
//   const Role r = RoleOf(options.roles, result["analysis"]["kind"]);
//   if (r.source == Source::kProtocol) ...;
#pragma once

#include <string>
#include <vector>

namespace magpend::report {

// Where a kind's numbers come from, which decides its column and its label.
enum class Source {
  kModel,     // a model's computation ("model 1", "model 2, fitted parameters")
  kRig,       // a run of the virtual rig, read as a measurement
  kLogs,      // a user's logs
  kProtocol,  // a protocol on the rig or on logs: the result's summary.source says which
  kFit,       // a fit of a model to logs
  kDrawing,   // a drawing of the rig, no computation
};

// The table that shows the result's agreement with the experiment.
enum class AgreementTable {
  kGeneric,      // one row per compared quantity
  kRamp,         // fold currents and angles of a current ramp
  kTaps,         // frequencies and damping of taps and free decays
  kSteppedSine,  // maxima, classes and hysteresis of a stepped sine (unit from its parameter)
};

// The part a kind plays in the section "Beyond the paper: the bifurcation structure".
enum class Structure {
  kNone,
  kContinuation,  // a branch continued over a diagram (its summary's `over`)
  kCurves,        // curves of folds and period doublings over a period map
  kOrbit,         // periodic orbits (those found by close returns: the unstable orbits)
  kAttractorMap,  // a period map: listed there when its summary has an attractor map
  kClassChecks,   // a bifurcation diagram: listed there when its classes were shot
};

// The role of one kind; the default is a model's computation with nothing special.
struct Role {
  Source source = Source::kModel;
  AgreementTable agreement = AgreementTable::kGeneric;
  Structure structure = Structure::kNone;
};

struct KindRole {
  std::string kind;  // the spec's analysis.kind
  Role role;
};

// The role of `kind` in `roles`; the default Role for a kind not listed (or "").
Role RoleOf(const std::vector<KindRole>& roles, const std::string& kind);

}  // namespace magpend::report
