// kind.hpp: what an analysis kind is: its descriptor, what it hands to the runner, and the
// contract every kind is checked against at compile time.
//
// An analysis kind is one struct (its options, as the spec gives them) with a descriptor beside
// it, in the manner of pbrt-v4's `Shape::Create` by name: the spec name, the drive it needs, how
// it reads its keys, how the quick profile cuts it, how it runs, the tables it writes, what a run
// will cost (estimated before it starts), the figure kinds that draw it, the claims it computes
// and how the report presents it.
// Every list of kinds (the spec reader's choices, the profile, the runner's dispatch, the tables a
// spec may ask for, the figures it may draw) is derived from the descriptors through
// pipeline/kinds/registry.hpp; a kind that lacks a member fails the `AnalysisKind` concept there,
// and tests/spec/kinds_test.cpp walks every kind.
//
//   struct MyAnalysis {
//     static constexpr KindInfo kInfo{"my_kind", DriveNeed::kSine, ...};
//     static MyAnalysis Read(spec_detail::MapReader& m, const ExperimentSpec& s);
//     void Quick();
//     AnalysisOutput Run(const RunContext& c) const;
//     static std::vector<TableSchema> Tables(const MyAnalysis& a);
//     Cost Estimate(const ExperimentSpec& s) const;
//     using Summary = MySummary;  // core/analysis/summaries/<family>.hpp
//   };
#pragma once

#include <concepts>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/csv.hpp"
#include "core/io/json_fields.hpp"
#include "core/io/table_schema.hpp"
#include "reports/kind_roles.hpp"

namespace magpend {

class Pendulum;
struct PendulumParameters;
struct ExperimentSpec;
namespace spec_detail {
class MapReader;
}

// The drive an analysis kind runs under.
enum class DriveNeed {
  kAny,       // constant or sine
  kConstant,  // constant currents (drive.kind: constant)
  kSine,      // a sinusoidal drive (drive.kind: sine)
  kFromLogs,  // the drive is in the logs it reads: a drive section is optional, of any kind
};

// The static part of a descriptor.
struct KindInfo {
  const char* name;                            // the spec's analysis.kind
  DriveNeed drive;                             // checked before the kind reads its keys
  std::initializer_list<const char*> figures;  // figure kinds, the first is the default
  std::initializer_list<int> claims;           // claims it can compute (docs/model.md §5)
  const char* summary;                         // one line for --help and docs/specs.md
  const char* sample;  // the smallest valid spec of the kind (model, drive, analysis): tests, docs
  report::Role role;   // how the report presents its results (reports/kind_roles.hpp)
};

// What a run will cost, estimated from the options alone before anything runs, so that a spec
// asking for 10^10 cells is refused with the estimate instead of running out of memory or time
// (pipeline/spec/limits.hpp holds the limits). The numbers are estimates to an order of
// magnitude: fixed-step integrators count their steps exactly (worst case, without early exits);
// adaptive SUNDIALS runs count about one step per millisecond of simulated time (the pendulum's
// coil passages last ~5 ms) plus one per output sample.
struct Cost {
  double steps = 0.0;   // integration steps (or model evaluations: grids, Newton starts)
  double bytes = 0.0;   // memory of the results at their peak (tables, samples, images)
  double pixels = 0.0;  // pixels of the largest image drawn (the spec reader adds the figures)
  std::string what;     // how the steps come about, e.g. "1e+06 cells × 6e+04 RK4 steps"

  // Adaptive steps for `seconds` of simulated time with `samples` dense outputs.
  static double AdaptiveSteps(double seconds, double samples) { return seconds * 1e3 + samples; }
  // Bytes of `rows` table rows of `columns` doubles (the values, the row's vector, its text).
  static double TableBytes(double rows, double columns) { return rows * (48.0 + 28.0 * columns); }
  // A count for `what`: 3 significant digits ("1e+10", "6e+04", "364").
  static std::string Num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
  }
};

// What one analysis run hands to the runner, which turns it into result.json ("analysis.summary",
// "claims", and any top-level entries) and data/<table>.csv.
struct AnalysisOutput {
  bool ok = true;
  bool bad_input = false;  // not ok because of an input (a log file, a missing experiment)
  std::string message;
  nlohmann::json summary = nlohmann::json::object();
  nlohmann::json claims = nlohmann::json::array();
  std::vector<Table> tables;
  // Other files of the experiment's folder (logs, fit.json): path relative to it → content,
  // written atomically and listed in result.json "files".
  std::vector<std::pair<std::string, std::string>> files;
  // Entries of result.json beside "analysis" (e.g. "solver" for a trajectory).
  nlohmann::json top_level = nlohmann::json::object();

  // A failed run with its reason.
  static AnalysisOutput Failed(std::string why) {
    AnalysisOutput o;
    o.ok = false;
    o.message = std::move(why);
    return o;
  }
  // A run that could not start because an input is bad or missing (exit status 2, not 1).
  static AnalysisOutput BadInput(std::string why) {
    AnalysisOutput o = Failed(std::move(why));
    o.bad_input = true;
    return o;
  }
};

// What a kind runs with: the model with σ resolved and the spec's drive, the resolved parameters,
// the spec (drive, solver, id, tables asked for) and the output root (other experiments' folders).
struct RunContext {
  const Pendulum& pendulum;
  const PendulumParameters& parameters;
  const ExperimentSpec& spec;
  const std::filesystem::path& out_root;
};

// The contract of an analysis kind (see the example above).
template <class K>
concept AnalysisKind = requires(K& k, const K& ck, spec_detail::MapReader& m,
                                const ExperimentSpec& s, const RunContext& c) {
  { K::kInfo } -> std::convertible_to<const KindInfo&>;
  { K::Read(m, s) } -> std::same_as<K>;
  { k.Quick() } -> std::same_as<void>;
  { ck.Run(c) } -> std::same_as<AnalysisOutput>;
  { K::Tables(ck) } -> std::same_as<std::vector<TableSchema>>;
  { ck.Estimate(s) } -> std::same_as<Cost>;
  // The typed summary its Run writes (core/analysis/summaries/): checked by the runner, in
  // result.schema.json, read back by the figures and the report.
  {
    K::Summary::Fields()
    } -> std::convertible_to<const std::vector<JsonField<typename K::Summary>>&>;
};

}  // namespace magpend
