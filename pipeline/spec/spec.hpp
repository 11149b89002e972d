// spec.hpp: experiment specs: one YAML file per figure, read strictly into typed structs.
//
// A spec names an experiment (id, title, the paper's figure and caption), a model (1, 2, hb), its
// parameters (a preset plus overrides, with expressions such as `pi/6`), a drive, a solver for the
// analyses that integrate, one analysis (kind + options) and the tables it writes. Reading is
// strict in the manner of pbrt-v4's ParameterDictionary::ReportUnused: every key read is recorded,
// and an unknown or misspelt key, a wrong type, an out-of-range value or a duplicated key is a
// Diagnostic with file:line:col, the key path and a did-you-mean where one fits. All diagnostics of
// a file are collected, then thrown together as SpecError: nothing runs until the whole spec is
// valid.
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

#include "analysis/basins.hpp"
#include "analysis/bifurcation.hpp"
#include "analysis/equilibria.hpp"
#include "analysis/harmonic_balance.hpp"
#include "analysis/period_map.hpp"
#include "analysis/potential.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/strobe.hpp"
#include "io/encoder_log.hpp"
#include "model/drive.hpp"
#include "model/fit_parameters.hpp"
#include "model/parameters.hpp"
#include "model/pendulum.hpp"
#include "solve/integrator.hpp"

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

// Equilibria and their stability at the drive's constant currents.
struct EquilibriaAnalysis {
  EquilibriaOptions options;
};

// Equilibria, eigenvalues and the paper's approximate roots along a sweep of one current (Figs 2,
// 3).
struct EquilibriumSweepAnalysis {
  std::string parameter = "current_2_a";  // "current_1_a" or "current_2_a"
  double from_a = -2.5;                   // first value, A
  double to_a = 2.5;                      // last value, A
  int count = 501;                        // number of values, >= 2
  EquilibriaOptions options;
};

// U(θ) and its extrema at the drive's constant currents (Fig 4).
struct PotentialAnalysis {
  PotentialOptions options;
};

// One trajectory from an initial state: samples and the local maxima of θ.
struct TrajectoryAnalysis {
  std::array<double, 2> initial_state = {0.0, 0.0};  // (θ0 rad, θ̇0 rad/s)
  double duration_s = 10.0;                          // integration time, > 0
  double sample_rate_hz = 200.0;                     // output samples per second, > 0
};

// Sinusoidal drive: the response from several initial states at once, transient removed:
// portraits with stroboscopic points, period codes, spectra and Lyapunov exponents; coexisting
// attractors told apart (Figs 9–12, 14–15).
struct ForcedResponseAnalysis {
  std::vector<std::array<double, 2>> initial_states = {{0.57, 5.0}};  // (θ0 rad, θ̇0 rad/s) each
  StrobeOptions strobe;        // transient, window, tolerances; samples_per_period >= 16 here
  bool lyapunov = true;        // largest exponent per initial state
  int lyapunov_periods = 128;  // accumulation periods, >= 1
  SpectrumOptions spectrum;    // of θ over the sampled window
  std::vector<std::string> expected_peaks;  // claim 10: the peaks the paper names ("f/2", …)
  int expected_chaotic_attractors = 0;      // claim 9: coexisting chaotic attractors (0: no claim)
};

// Bifurcation diagram over the drive frequency or the current amplitude (Im1 = Im2), with the
// continued branches and Lyapunov exponents (Fig 8, and the Im reading of Figs 14–15).
struct BifurcationAnalysis {
  std::string parameter = "frequency_hz";  // "frequency_hz" or "amplitude_a"
  BifurcationOptions options;
};

// Fig 13: θm against Im1 = Im2 by our harmonic balance and the paper's EQUAT16, beside the f/2
// amplitude of simulations of the approximate model and model 1.
struct HarmonicBalanceAnalysis {
  double from_a = 0.1;           // first Im, A
  double to_a = 2.0;             // last Im, A, > from_a
  int count = 40;                // values, >= 2
  HbSweepOptions sweep;          // balance options, simulated models, initial state, simulation
  double claim_above_a = -1.0;   // claim 11: agreement expected for Im above this (< 0: no claim)
  double claim_tolerance = 0.1;  // relative amplitude difference counted as agreement
};

// Figs 6–7: the period class over (Im1 = Im2, f) on the ensemble integrator, with its
// sensitivity and reference checks; claims 5 (first half), 6 and 7. The drive's phase is used, its
// amplitudes and frequency are replaced by the grid.
struct PeriodMapAnalysis {
  PeriodMapOptions options;
  double small_amplitude_a = 0.5;   // claims 5, 6: "small current amplitudes" are (0, this]
  double sensitive_above_hz = 4.0;  // claim 7: "above 4 Hz"
};

// Fig 5: basins of attraction of the stable equilibria at the drive's constant currents.
struct BasinsAnalysis {
  BasinOptions options;
};

// How encoder logs are analysed as a measurement (rig and logs analyses): θ from the counts, θ̇
// by Savitzky–Golay, and over the window [transient_s, end]: strobe points interpolated at
// t = kT, the period class, the attractors and the spectrum of θ (sine drives), or the record at
// 200 Hz (no drive).
struct LogResponseOptions {
  double transient_s = 0.0;       // start of the analysed window, s
  int samples_per_period = 128;   // portrait and spectrum samples (sine runs)
  double tolerance_rad = 0.03;    // strobe points closer than this are one
  int velocity_half_window = 12;  // Savitzky–Golay window of θ̇, samples each side
  SpectrumOptions spectrum;
};

// The virtual rig (NOTES §6): one run per initial state, each written as a magpend CSV log (and an
// LVM copy) beside the rig's truth, and analysed from the logs alone like a measurement (the
// experiment panel of Figs 17–21). The spec's parameters (model 1, σ resolved) are the rig's
// mechanics and magnet; the drive is its sine command, or a constant zero for free decays and
// ramps.
struct RigAnalysis {
  std::vector<std::array<double, 2>> initial_states = {{0.0, 0.0}};  // (θ0 rad, θ̇0 rad/s) each
  double duration_s = 30.0;                                          // each run, s
  bool ramp = false;                           // a current ramp instead of the drive
  std::array<double, 2> ramp_from_a = {0, 0};  // coil commands at t = 0, A
  std::array<double, 2> ramp_to_a = {0, 0};    // coil commands at the end, A
  std::uint64_t seed = 1;                      // run k uses seed + k
  bool write_lvm = true;                       // an LVM copy of every log
  double bearing_friction_scale = 1.15;        // the rig's Stribeck levels over the table's
  LogResponseOptions response;
};

// A log named by a spec: a rig experiment's runs, or a file (CSV, or LVM with a channel map).
struct LogSource {
  std::string experiment;      // a rig experiment's id ...
  std::vector<int> runs;       // ... and which of its runs (empty: all)
  std::filesystem::path file;  // or a log file (relative to the spec's folder)
  LvmChannels lvm;             // for a .lvm file
};

// A measurement: the user's logs (or a rig experiment's) analysed exactly as the rig's are, one
// response per log; the initial state of each is read from its first samples. The drive of the
// spec (sine, or constant zero) says how.
struct LogsAnalysis {
  std::vector<LogSource> logs;
  LogResponseOptions response;
};

// Fits model 1 or 2 (the spec's model; its parameters are the start values) to logs. Writes
// fit.json, which other specs name as `parameters: {from_fit: <id>}`.
struct FitAnalysis {
  std::vector<LogSource> logs;
  TrajectoryFitOptions options;
};

// The rig at one pose (Figs 1, 16): θ and the drive's constant currents; writes the geometry
// (pivot, magnet, coil faces), the magnet–coil distances and each coil's torque at that pose.
struct RigViewAnalysis {
  double theta_rad = 0.35;  // pendulum angle drawn, rad
};

using AnalysisSpec = std::variant<EquilibriaAnalysis, EquilibriumSweepAnalysis, PotentialAnalysis,
                                  TrajectoryAnalysis, ForcedResponseAnalysis, BifurcationAnalysis,
                                  HarmonicBalanceAnalysis, PeriodMapAnalysis, BasinsAnalysis,
                                  RigAnalysis, FitAnalysis, LogsAnalysis, RigViewAnalysis>;

// "equilibria", "equilibrium_sweep", "potential", "trajectory".
const char* AnalysisKindName(const AnalysisSpec& a);
// The tables an analysis kind can write, in order; the first ones are written by default.
std::vector<std::string> AnalysisTables(const AnalysisSpec& a);

// How the 3-D figure kinds are drawn (rig_view, snapshot, filmstrip, multi_exposure,
// attractor_3d: renderers/scene, off-screen by OSMesa).
struct SceneView {
  // Camera about the vertical (0 looks along the shaft, +y) and above the horizontal, degrees;
  // NaN: the figure kind's (rig −25°, 12°; attractor −30°, 35°).
  double azimuth_deg = std::numeric_limits<double>::quiet_NaN();    // [-360, 360]
  double elevation_deg = std::numeric_limits<double>::quiet_NaN();  // [-85, 85]
  double fov_deg = 28.0;  // vertical field of view, (1, 120)
  double zoom = 1.0;      // > 1 frames tighter, (0.05, 50]
  // What the rig's camera frames: "rig" (all of it), "coils" (both coils and the magnet's reach),
  // "coil_1" or "coil_2" (that coil and the magnet near it).
  std::string focus = "rig";
  std::vector<double> times_s;  // snapshot / filmstrip instants, s (empty: evenly spaced)
  int frames = 6;               // filmstrip frames when times_s is empty, [1, 24]
  int exposures = 12;           // multi-exposure poses over one drive period, [2, 64]
  int response = 0;             // which initial state of a forced response, >= 0
  int periods = 8;              // attractor_3d: last drive periods drawn per orbit, [1, 2000]
  int supersample = 3;          // antialiasing factor, [1, 4]
  bool current_hints = true;    // coil current rings and arrows
  bool animation = false;       // also write <id>.webp: one drive period (or the run), looping
  int animation_frames = 48;    // frames of the animation, [4, 240]
};

// How the experiment's figure is drawn (renderers/figures). Every field has a default, so a spec
// without `render` still gets its analysis kind's default figure.
struct RenderSpec {
  bool enabled = true;               // false: write data only
  std::vector<std::string> figures;  // figure kinds, drawn side by side as panels (a), (b)…
  std::vector<std::string> formats = {"png", "svg", "pdf"};  // any of png, svg, pdf
  double width_mm = 80.0;                                    // page width, mm, [20, 500]
  double height_mm = 60.0;                                   // page height, mm, [20, 500]
  double dpi = 300.0;                                        // PNG resolution, [50, 1200]
  double x_min = std::numeric_limits<double>::quiet_NaN();   // axis limits in the plotted
  double x_max = std::numeric_limits<double>::quiet_NaN();   // units; NaN = automatic
  double y_min = std::numeric_limits<double>::quiet_NaN();
  double y_max = std::numeric_limits<double>::quiet_NaN();
  std::string x_label;  // Pango markup; "" = the figure kind's label
  std::string y_label;
  std::string title;                // above the plot; "" = none
  std::vector<std::string> colors;  // "#rrggbb" per series, overriding the kind's defaults in order
  SceneView scene;                  // the 3-D figure kinds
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

// The figure kinds an analysis kind can draw; the first is its default. Empty: no figure.
std::vector<std::string> FigureKinds(const std::string& analysis_kind);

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
  std::vector<std::string> tables;  // which of AnalysisTables() to write
  RenderSpec render;
  std::optional<CompositeSpec> composite;  // set: a composite figure, no model/drive/analysis
  std::string profile = "full";            // the run profile applied (spec/profile.hpp)
};

// The experiments whose outputs a spec reads: composite panels, a fit's rig experiments and its
// parameters' fits (ids, in order, without repeats). What make dependencies are built from.
std::vector<std::string> SpecDependencies(const ExperimentSpec& spec);
// The files a spec reads besides itself and other experiments' outputs: its log files.
std::vector<std::filesystem::path> SpecInputFiles(const ExperimentSpec& spec);
// The specs reordered so that each comes after the ones it depends on among them (otherwise in
// the given order). A cycle leaves *cycle naming its ids and returns the specs unchanged.
std::vector<ExperimentSpec> OrderByDependencies(std::vector<ExperimentSpec> specs,
                                                std::string* cycle);

// Reads and validates one spec file. Throws SpecError (all diagnostics) or FileError.
ExperimentSpec LoadSpec(const std::filesystem::path& file);
// Same from text; `file` is only used in diagnostics.
ExperimentSpec ParseSpec(const std::string& text, const std::string& file);

// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace magpend
