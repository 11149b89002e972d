// spec.hpp: experiment specs: one YAML file per figure, read strictly into typed structs.
//
// A spec names an experiment (id, title, the paper's figure and caption), a model (1, 2, hb), its
// parameters (a preset plus overrides, with expressions such as `pi/6`), a drive, a solver for the
// analyses that integrate, one analysis (kind + options) and the tables it writes. Reading is
// strict in the manner of pbrt-v4's ParameterDictionary::ReportUnused: every key read is recorded,
// and an unknown or misspelt key, a wrong type, an out-of-range value or a duplicated key is a
// Diagnostic with file:line:col, the key path and a did-you-mean where one fits. All diagnostics of
// a file are collected, then thrown together as SpecError: nothing runs until the whole spec is
// valid. Hostile files are refused the same way: bytes that are not UTF-8, several YAML
// documents, nesting or aliases beyond the limits below, null or empty sections, and analyses
// whose estimated cost is above the limits (limits.hpp).
//
//   ExperimentSpec s = LoadSpec("experiments/fig02a.yaml");   // throws SpecError
//   std::visit([](const auto& a) { ... }, s.analysis);
#pragma once

#include <array>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/model/drive.hpp"
#include "core/model/parameters.hpp"
#include "core/model/pendulum.hpp"
#include "core/solve/integrator.hpp"
#include "pipeline/kinds/registry.hpp"
#include "pipeline/spec/limits.hpp"
#include "renderers/figures/render_spec.hpp"

namespace magpend {

struct Diagnostic {
  std::string file;
  int line = 0;          // 1-based; 0 when unknown
  int column = 0;        // 1-based; 0 when unknown
  std::string key_path;  // e.g. "analysis.count"
  std::string message;
  // "file:line:col: key_path: message"
  [[nodiscard]] std::string ToString() const;
};

class SpecError : public std::runtime_error {
 public:
  explicit SpecError(std::vector<Diagnostic> diagnostics);
  [[nodiscard]] const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

struct DriveSpec {
  enum class Kind { kConstant, kSine };
  Kind kind = Kind::kConstant;
  Currents constant;           // kConstant: coil currents, A
  double amplitude_1_a = 0.0;  // kSine: Im1, A
  double amplitude_2_a = 0.0;  // kSine: Im2, A
  double frequency_hz = 1.0;   // kSine: f, Hz
  double phase_rad = 0.0;      // kSine: φ, rad
  [[nodiscard]] std::shared_ptr<const Drive> Make() const;
};

// A figure assembled from other experiments' outputs (the paper's multi-panel figures). It reads
// `<out>/<panel>/result.json` and data, never re-running physics; panels must have run first.
struct CompositeSpec {
  std::vector<std::string> panels;  // "id" (its first figure kind) or "id:kind", drawn row-major
  int columns = 2;                  // panels per row, >= 1
  // Claim 5's second half from two in-phase period maps: [smaller α id, larger α id] (optional).
  std::vector<std::string> no_oscillation_grows_with_alpha;
  // Figs 17–21: numbers of agreement between an experiment (a rig experiment, or any forced
  // response) and models, and claim 12 (optional).
  std::string agreement_experiment;
  std::vector<std::string> agreement_models;
};

struct ExperimentSpec {
  std::filesystem::path source_file;
  std::string source_text;  // the YAML as read, for provenance
  std::string id;           // [a-z0-9_-]+, the output folder name
  std::string title;
  std::string paper_figure;  // e.g. "2a"; empty when not a paper figure
  std::string caption;       // the paper's caption, reproduced in the result
  std::string note;          // the reading taken where the paper is unclear
  ModelKind model = ModelKind::kCharges;
  PendulumParameters parameters;  // σ NaN when sigma_from_fit
  bool sigma_from_fit = true;     // σ is identified by the σ-fit stage
  // Fit experiments whose fit.json values replace the preset's, in order, before the spec's own
  // keys (which win); a fit that gives σ replaces the σ stage.
  std::vector<std::string> parameters_from_fit;
  std::vector<std::string> parameter_keys_set;  // ParameterFields keys the spec sets itself
  DriveSpec drive;
  IntegratorOptions solver;  // for analyses that integrate
  AnalysisSpec analysis;
  std::vector<std::string> tables;  // which of the kind's tables to write (registry.hpp)
  RenderSpec render;
  std::optional<CompositeSpec> composite;  // set: a composite figure, no model/drive/analysis
  std::string profile = "full";            // the run profile applied (spec/profile.hpp)
  CostLimits limits;  // the environment's, then the spec's `limits:` (spec/limits.hpp)
};

// A spec file may have at most this many bytes (the largest shipped spec has about 2000).
inline constexpr std::size_t kMaxSpecBytes = 1 << 20;
// YAML nesting deeper than this, or more nodes than kMaxSpecNodes (aliases counted each time they
// are used), is refused before anything reads the tree.
inline constexpr int kMaxSpecDepth = 32;
inline constexpr std::size_t kMaxSpecNodes = 200000;

// What running the spec will cost: its analysis kind's estimate and its figure's (limits.hpp).
Cost EstimateSpecCost(const ExperimentSpec& spec);

// The experiments whose outputs a spec reads: composite panels, a fit's rig experiments and its
// parameters' fits, a continuation's `over` diagram (ids, in order, without repeats). What make
// dependencies are built from.
std::vector<std::string> SpecDependencies(const ExperimentSpec& spec);
// The files a spec reads besides itself and other experiments' outputs: its log files.
std::vector<std::filesystem::path> SpecInputFiles(const ExperimentSpec& spec);
// The specs reordered so that each comes after the ones it depends on among them (otherwise in
// the given order). A cycle leaves *cycle naming its ids and returns the specs unchanged.
std::vector<ExperimentSpec> OrderByDependencies(std::vector<ExperimentSpec> specs,
                                                std::string* cycle);

// Reads and validates one spec file. Throws SpecError (all diagnostics) or FileError. Only a
// regular file of at most kMaxSpecBytes is read, and its path must be UTF-8 (it is written into
// result.json).
ExperimentSpec LoadSpec(const std::filesystem::path& file);
// Same from text; `file` is only used in diagnostics. The text must be one YAML document of valid
// UTF-8 within the limits above; the estimated cost of the run must be within the limits of the
// environment and the spec's `limits:` section (limits.hpp).
ExperimentSpec ParseSpec(const std::string& text, const std::string& file);

// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace magpend
