// period_map.hpp: two-parameter period maps over (Im1 = Im2, f) (Figs 6–7), on the ensemble
// integrator, with their sensitivity and reference checks and claims 5–7.
//
// Every cell (f, Im) integrates the pendulum driven by i1 = Im sin(ωt), i2 = Im sin(ωt − φ) from
// one initial state (StrobeCellsOptions: transient, window, steps, early exit) and classifies the
// window's strobe points with ClassifyStrobe (docs/model.md §3.3: 0 none, 1..10, 11, −1
// failed/diverged). Tiles are one frequency and up to tile_cells amplitudes; heavy tiles (low f,
// more steps per period) are queued first; the map does not depend on the thread count or tile
// order.
//
// Checks, on a sample of cells drawn with a fixed seed:
//  * sensitivity: the share of cells that keep their class when the transient is doubled, the
//    classification tolerance is ×10, the step is halved, the initial state is shifted, and the
//    early exit is switched off (which measures the exit's effect on classes);
//  * reference: the same cells through SUNDIALS (Stroboscope, tight tolerance) from the same
//    initial state: share of equal classes; and for cells the map calls periodic, the cycle's
//    closure under SUNDIALS: from the map's last strobe point, n periods of SUNDIALS must come back
//    within the classification tolerance (a periodic orbit of the map is one of the true system).
//
//   PeriodMapResult m = ComputePeriodMap(pendulum, phase, PeriodMapOptions{});
//   m.codes[fi * m.amplitudes.size() + ai];
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/claims.hpp"
#include "core/analysis/strobe.hpp"
#include "core/analysis/summaries/shared.hpp"
#include "core/ensemble/strobe_cells.hpp"
#include "core/model/pendulum.hpp"
#include "core/solve/integrator.hpp"

namespace magpend {

struct PeriodMapOptions {
  double frequency_from_hz = 0.2;                     // first frequency, Hz, > 0
  double frequency_to_hz = 10.0;                      // last frequency, Hz, > from
  int frequency_count = 200;                          // frequencies, >= 2
  double amplitude_from_a = 0.0;                      // first Im1 = Im2, A, >= 0
  double amplitude_to_a = 5.0;                        // last, A, > from
  int amplitude_count = 200;                          // amplitudes, >= 2
  std::array<double, 2> initial_state = {0.57, 5.0};  // (θ0 rad, θ̇0 rad/s) of every cell
  StrobeCellsOptions engine;  // transient, window, steps per period, early exit
  StrobeOptions classify;     // tolerance_rad, velocity_scale_s, still_threshold_rad, max_period
  int threads = 0;            // 0: hardware concurrency
  int tile_cells = 256;       // amplitudes per tile, >= 1 (a whole row of the default grid: fewer
                              // idle lanes at the end of a tile)
  int sensitivity_sample = 200;  // cells of the sensitivity check (0: none)
  std::array<double, 2> shifted_initial_state = {0.58, 5.05};  // its "another initial state"
  int reference_sample = 24;           // cells run through SUNDIALS (0: none)
  IntegratorOptions reference_solver;  // of the reference sample (tight by default)
  std::uint64_t seed = 1;              // sample selection
  std::string progress_label;          // progress bar label ("": none)
  // The attractor map: > engine.transient_periods: every cell still unclassified after the
  // transient (class 11: more than 10 or chaotic) is run again with this many transient periods
  // (early exit on, so a cell stops once its strobe repeats), and reclassified. 0: none.
  int settle_cap_periods = 0;
  PeriodMapOptions();
  bool IsValid(std::string* why) const;
};

struct SensitivityVariant {
  std::string name;  // e.g. "transient x2"
  int compared = 0;
  int kept = 0;  // cells whose class did not change
  [[nodiscard]] double Share() const { return compared > 0 ? double(kept) / compared : 0.0; }
};

struct PeriodMapResult {
  std::vector<double> frequencies_hz;  // grid, increasing
  std::vector<double> amplitudes_a;
  // Per cell, index fi * amplitudes.size() + ai:
  std::vector<int> codes;
  std::vector<double> amplitude_rad, closure_rad;
  std::vector<int> periods_integrated, exit_period;
  double seconds = 0.0;  // wall time of the map (without the checks)
  int threads = 1;
  std::string target;  // SIMD target of the kernel
  std::string method;  // the kernel's method, "rk4" or "dopri5" (StepMethodName)
  int lanes = 1;
  std::vector<SensitivityVariant> sensitivity;
  // Reference check.
  int reference_compared = 0, reference_same_class = 0;
  int reference_closures = 0, reference_closed = 0;  // periodic cells checked / closed
  double reference_max_closure_rad = 0.0;
  std::vector<std::size_t> reference_cells;  // the cells of the reference sample
  std::vector<int> reference_codes;          // SUNDIALS's class per reference cell
  double reference_seconds = 0.0;
  // Attractor map (settle_cap_periods > 0), per cell: the class after the long transient (the
  // cell's class where it was classified already), and the periods integrated there.
  std::vector<int> settled_codes;
  std::vector<int> settled_periods;
  int settle_candidates = 0;  // cells of class 11 after the transient, run again
  int settled_late = 0;       // of those, cells that settle (another class) by the cap
  double settle_seconds = 0.0;
  [[nodiscard]] std::size_t Index(std::size_t fi, std::size_t ai) const {
    return fi * amplitudes_a.size() + ai;
  }
};

// `pendulum` supplies the model and parameters; its drive is ignored (the grid sets Im and f).
PeriodMapResult ComputePeriodMap(const Pendulum& pendulum, double phase_rad,
                                 const PeriodMapOptions& options);

// The map with its attractor classes (settled_codes) in place of the classes after the fixed
// transient, so that the claims below can be read on it; `m` itself when it has none.
PeriodMapResult AttractorMap(const PeriodMapResult& m);

// Claims of docs/model.md §5 from one map; `small_a` bounds "small current amplitudes" (Im in (0,
// small_a]). Claim 5's first half (in phase: no oscillation at small Im), claim 6 (out of phase:
// period 1 at every frequency at small Im), claim 7 (above split_hz the class changes between
// neighbouring cells more often than below it, and is less stable under the sensitivity variants).
Claim NoOscillationClaim(const PeriodMapResult& m, double small_a);
// The claims of a map driven with coil 2's lag phase_rad: claim 5's first half in phase, claim 6
// out of phase, claim 7 always.
std::vector<Claim> MapClaimsAt(const PeriodMapResult& m, double phase_rad, double small_a,
                               double split_hz);
// The share of each class among the cells, keyed by its code ("-1" .. "11"; absent: none).
nlohmann::json ClassShares(const std::vector<int>& codes);
Claim PeriodOneClaim(const PeriodMapResult& m, double small_a);
Claim SensitivityClaim(const PeriodMapResult& m, double split_hz);
// Claim 5's second half from two in-phase maps' summaries (period maps' or stepped-sine maps':
// their no_oscillation_share): the region grows with α.
Claim NoOscillationGrowsClaim(const NoOscillationView& smaller_alpha,
                              const NoOscillationView& larger_alpha);

}  // namespace magpend
