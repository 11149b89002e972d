// read_options.hpp: readers of the option blocks that several analysis kinds share (strobe
// windows, grid axes, initial states, spectra, log sources), over the strict MapReader.
//
// Each records its keys as read, checks ranges and reports problems as diagnostics with
// file:line:col and key path (yaml_reader.hpp); none throws.
//
//   StrobeOptions o;  ReadStrobeOptions(m, &o);
//   o.initial_state = ReadState(m, "initial_state", o.initial_state);
#pragma once

#include <array>
#include <numbers>
#include <string>
#include <vector>

#include "core/analysis/claims.hpp"
#include "core/analysis/equilibria.hpp"
#include "core/analysis/responses.hpp"
#include "core/analysis/spectrum.hpp"
#include "core/analysis/strobe.hpp"
#include "core/ensemble/strobe_cells.hpp"
#include "pipeline/kinds/log_source.hpp"
#include "pipeline/spec/yaml_reader.hpp"

namespace magpend::spec_detail {

inline constexpr double kPi = std::numbers::pi;
// The largest run number a log source may name (a rig experiment has one run per initial state).
inline constexpr long kMaxRunNumber = 100000;

// [a-z0-9_-]+ (an experiment id names a folder).
bool ValidId(const std::string& id);
void ReadEquilibriaOptions(MapReader& m, EquilibriaOptions* o);
void ReadStrobeOptions(MapReader& m, StrobeOptions* o);
// The ensemble kernel's method: kernel_method (rk4, dopri5), and for dopri5 kernel_rtol,
// kernel_atol and kernel_max_step_s.
void ReadKernelMethod(MapReader& m, StepMethod* method, StepControl* control);
// How the strobe-cell engine steps (bifurcation sweeps, period maps): steps_per_period,
// max_step_s, early_exit, exit_tolerance_rad, exit_repeats and the kernel method.
void ReadStrobeCellsStepping(MapReader& m, StrobeCellsOptions* e);
// A grid axis {from, to, count}.
void ReadAxis(MapReader m, Range range, long max_count, double* from, double* to, int* count);
// A state [theta_rad, velocity_rad_per_s] under `key`, or v.
std::array<double, 2> ReadState(MapReader& m, const std::string& key, std::array<double, 2> v);
// `initial_states: [[θ0, θ̇0], ...]` (unchanged when absent).
void ReadInitialStates(MapReader& m, std::vector<std::array<double, 2>>* out);
void ReadSpectrumOptions(MapReader sp, SpectrumOptions* o);
void ReadLogResponseOptions(MapReader& m, LogResponseOptions* o);
// `claims: {small_amplitude_a, sensitive_above_hz}` of a period map, simulated or measured
// (claims 5–7); the values keep their defaults when absent.
void ReadMapClaims(MapReader& m, double* small_amplitude_a, double* sensitive_above_hz);
// `claims: {spectral_peaks: [f/2, …], coexisting_chaotic_attractors: n}` of a forced response.
void ReadResponseClaims(MapReader& m, ResponseClaimSpec* c);
// `logs: [{experiment: id, runs: [...]} | {file: path, lvm: {...}}, ...]`; file paths relative to
// the spec's folder.
// Entries naming the same log twice are refused, and so is a file that exists but is no regular
// file (a FIFO, a device, a folder) or whose path is not UTF-8.
std::vector<LogSource> ReadLogSources(MapReader& m, const ExperimentSpec& s);

}  // namespace magpend::spec_detail
