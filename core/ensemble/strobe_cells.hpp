// strobe_cells.hpp: stroboscopic samples of many trajectories under one sinusoidal drive, on the
// batched kernel (kernel.hpp), with a sound early exit.
//
// Every cell shares the drive frequency f and phase φ and has its own amplitudes (Im1, Im2) and
// initial state. Each runs transient_periods + sample_periods drive periods of
// StepsPerPeriod(f) RK4 steps (steps aligned to the period, so the strobe at t = kT is a step
// point), and the strobe points of the last sample_periods periods are returned with the amplitude
// (max θ − min θ)/2 over the window's step points.
//
// Early exit. After every period the last (exit_repeats + 1)·n strobe points are compared for
// n = 1..max_period; when each equals the point n periods before it to within exit_tolerance_rad
// (in the metric of StrobeOptions: √(Δθ² + (velocity_scale_s·Δθ̇)²)), the trajectory has settled
// on a periodic orbit of the discrete map to rounding level, so it is stopped and the rest of the
// window is the cycle repeated (and the amplitude the cycle's range, combined with any window
// periods already run). The effect of the exit on classes is measured by the period map's
// sensitivity check, not assumed.
//
//   StrobeCellsOptions o;  auto r = RunStrobeCells(k, 2.0, 0.0, cells, o);
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/ensemble/kernel.hpp"

namespace magpend {

struct StrobeCellsOptions {
  int transient_periods = 300;       // periods discarded, >= 0
  int sample_periods = 64;           // strobe samples kept, > max_period
  int steps_per_period = 64;         // RK4 steps per drive period at least, >= 8
  double max_step_s = 2e-3;          // and no step longer than this, s, > 0
  bool early_exit = true;            // stop trajectories whose strobe repeats to exit_tolerance_rad
  double exit_tolerance_rad = 1e-9;  // "repeats exactly", rad, > 0
  int exit_repeats = 8;              // cycles that must repeat before an exit, >= 2
  int max_period = 10;               // periods searched by the exit, 1..10
  double velocity_scale_s = 0.1;     // metric of the exit test (as StrobeOptions), s
  double divergence_rad = 1e3;       // |θ| beyond this (or non-finite) stops the run as diverged
  bool scalar = false;               // run the scalar baseline instead of the vector kernel
  // The integration method: RK4 with steps_per_period and max_step_s, or dopri5 with `control`
  // (rtol, atol, its own max_step_s) instead. RunStrobeCells (the period maps) and the
  // bifurcation sweeps run either; the basin maps (constant currents) run RK4 only.
  StepMethod method = StepMethod::kRk4;
  StepControl control;
  bool IsValid(std::string* why) const;
};

struct StrobeCell {
  double amplitude_1_a = 0.0, amplitude_2_a = 0.0;
  std::array<double, 2> initial_state = {0.0, 0.0};  // (θ rad, θ̇ rad/s)
};

struct StrobeCellResult {
  bool ok = false;                            // false: diverged (θ non-finite or too large)
  std::vector<std::array<double, 2>> strobe;  // the window's (θ, θ̇) at t = kT
  double amplitude_rad = 0.0;                 // half the θ range over the window
  int periods_integrated = 0;                 // drive periods actually integrated
  int exit_period = 0;                        // n of the early exit; 0 when it ran to the end
};

// RK4 steps per drive period at frequency f: max(steps_per_period, ⌈1/(f·max_step_s)⌉).
int StepsPerPeriod(double frequency_hz, const StrobeCellsOptions& options);
// Steps a cost estimate counts: of dopri5 per simulated second at `control` (about one per ms
// at rtol 1e-7, growing as rtol^(−1/5) for a fifth-order method, and at least 1/max_step_s), and
// per drive period of either method (dopri5: at least 8, its steps never exceed T/8).
double EstimatedStepsPerSecond(const StepControl& control);
double EstimatedStepsPerPeriod(double frequency_hz, const StrobeCellsOptions& options);

// Runs `cells` on the calling thread. Results are in cell order and independent of lane width.
// With method dopri5 the cells run on RunSweptLanesAdaptive (every lane the same drive); the
// steps taken are added to `counts` when given (RK4: periods integrated × steps per period).
std::vector<StrobeCellResult> RunStrobeCells(const KernelCoefficients& k, double frequency_hz,
                                             double phase_rad, const std::vector<StrobeCell>& cells,
                                             const StrobeCellsOptions& options,
                                             StepCounts* counts = nullptr);

}  // namespace magpend
