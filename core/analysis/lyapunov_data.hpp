// lyapunov_data.hpp: the largest Lyapunov exponent of a measured trajectory, from the data alone.
//
// A log has no variational equation, but it does record the whole state: (θ, θ̇) and, through the
// drive, the phase. So no delay embedding is needed, and the divergence of nearby stretches of
// the trajectory is followed directly (Rosenstein, Collins & De Luca, Physica D 65 (1993)):
//
//   - the samples x_j (each a state vector, already scaled so that one distance serves all its
//     components) are uniform in time, dt apart; with `phases` samples per drive period, only
//     samples of the same drive phase (j ≡ i mod phases) are neighbours: they lie on the same
//     stroboscopic section. An autonomous system (or a map, dt = 1) uses phases = 1;
//   - each reference sample j is paired with its nearest neighbour i, excluding |i − j| below the
//     temporal window (so that a stretch is not compared with itself); separations below the
//     measurement's resolution `min_distance` count as that resolution (on a periodic response
//     the nearest neighbour is the same state, and the closest of many noisy copies would fake a
//     growth out of the noise);
//   - the mean of ln‖x_{j+k} − x_{i+k}‖ over the pairs, y(k), grows as y(0) + λ k dt while the
//     separation is small and saturates at the attractor's size;
//   - λ is the least-squares slope of y over the growth region: from where y has risen by
//     `fit_from` of its whole rise max y − y(0) to where it has risen by `fit_to` of it (the first
//     step of the rise is the alignment of the separation with the most expanding direction, the
//     last is saturation). A rise of less than one e-fold means no growth: λ is then the slope over
//     the whole horizon (about zero for a periodic response; noise keeps the separation at its
//     floor).
//
// Convention: as LargestLyapunovExponent's, the exponent of the flow, s⁻¹ (per iterate for a map
// with dt = 1). Checked against the Hénon map (0.419 per iterate), the Lorenz system (0.906 s⁻¹)
// and the variational exponent of model 1's chaotic response (tests/analysis/lyapunov_data_test).
//
//   DataLyapunovResult r = LyapunovFromSamples(states, T / 16, 16, {.horizon_s = 4 * T});
#pragma once

#include <array>
#include <string>
#include <vector>

namespace magpend {

struct DataLyapunovOptions {
  double horizon_s = 3.0;     // how long each pair's separation is followed, s, > dt
  double exclusion_s = 0.0;   // neighbours at least this far apart in time, s (0: horizon_s)
  int max_references = 4000;  // reference samples (evenly strided), >= 10
  double min_distance = 0.0;  // the measurement's resolution: a separation below it counts
                              // as this much (0: none)
  double fit_from = 0.1;      // growth region: from this share of the rise of y …
  double fit_to = 0.6;        // … to this one, 0 <= fit_from < fit_to <= 1
  bool IsValid(std::string* why) const;
};

struct DataLyapunovResult {
  bool ok = false;
  std::string message;          // why not ok
  double exponent_per_s = 0.0;  // λ, s⁻¹
  double fit_from_s = 0.0;      // the fitted growth region, s after the pairing
  double fit_to_s = 0.0;
  double rise = 0.0;              // max y − y(0): e-folds of growth seen
  double initial_distance = 0.0;  // exp y(0): the typical nearest-neighbour distance
  int pairs = 0;
  std::vector<std::array<double, 2>> divergence;  // (k dt s, y(k)), k = 0 … horizon
};

// x: the samples (each of one dimension, >= 1), dt_s apart; phases >= 1 samples per drive period.
DataLyapunovResult LyapunovFromSamples(const std::vector<std::vector<double>>& x, double dt_s,
                                       int phases, const DataLyapunovOptions& options);

}  // namespace magpend
