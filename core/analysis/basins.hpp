// basins.hpp: basins of attraction of the stable equilibria under constant currents (Fig 5).
//
// Each cell (θ0, θ̇0) of a grid is integrated on the ensemble kernel and labelled with the stable
// equilibrium it settles on. The method is the Dormand–Prince 5(4) pair with a step per lane
// (RunLanesAdaptive, rtol = atol = 1e-7 by default) or fixed-step RK4 (RunLanes, 1 ms by default).
// The adaptive pair is the default: on 300 × 300 grids of Figs 5a (model 1) and 5b (model 2) its
// labels differed from those of the same pair at rtol 1e-10 (itself 256 of 256 with SUNDIALS) at
// 0 and 3 cells, RK4's at 62 and 12, in 0.64 and 0.57 of RK4's time. The exit is exact, not a
// heuristic: with constant currents the energy E = J θ̇²/2 + U(θ) never increases (dE/dt = −θ̇ F(θ̇) ≤
// 0, F odd and increasing), so a state inside a well of U — between two consecutive maxima of U,
// the unstable equilibria — whose energy is below the lower of the well's two barriers can never
// leave it, and settles on the well's stable equilibrium. Each lane is tested every
// check_interval_s of simulated time (dopri5) or every check_steps RK4 steps; states that start
// captured are labelled without integration. Labels: 0..S−1 the stable equilibria in increasing θ,
// kBasinNone (−1) not captured within max_time_s, kBasinDiverged (−2).
//
// Symmetry (exact): with I1 = I2 the equation is invariant under (θ, θ̇) → (−θ, −θ̇) (odd torques,
// odd friction), so on a grid symmetric about the origin only half the cells are integrated and the
// other half are their mirror images, with stable equilibrium l ↔ S − 1 − l.
//
// Checks on a seeded sample: the same cells with the exit off (integrated for max_time_s, then
// labelled by the same criterion), and through SUNDIALS for reference_time_s (an independent
// integrator); each reported as the share of equal labels.
//
//   BasinResult b = ComputeBasins(pendulum, BasinOptions{});   // pendulum with a ConstantDrive
//   b.labels[vi * b.thetas_rad.size() + ti];  b.fractions;
//   BasinOf(b, i).fraction   // equilibrium i's share of the grid
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/analysis/equilibria.hpp"
#include "core/ensemble/kernel.hpp"
#include "core/model/pendulum.hpp"
#include "core/solve/integrator.hpp"

namespace magpend {

inline constexpr int kBasinNone = -1;      // not captured within the time limit
inline constexpr int kBasinDiverged = -2;  // θ non-finite or beyond 1e3 rad

struct BasinOptions {
  double theta_min_rad = -3.141592653589793;  // grid of θ0, rad
  double theta_max_rad = 3.141592653589793;
  int theta_count = 1000;                 // >= 2
  double velocity_min_rad_per_s = -10.0;  // grid of θ̇0, rad/s
  double velocity_max_rad_per_s = 10.0;
  int velocity_count = 1000;  // >= 2
  StepMethod method = StepMethod::kDopri5;
  StepControl control;             // kDopri5: tolerances and the longest step
  double check_interval_s = 0.1;   // kDopri5: simulated time between capture tests, s, > 0
  double step_s = 1e-3;            // kRk4: the step, s, > 0
  int check_steps = 25;            // kRk4: steps between capture tests, >= 1
  double max_time_s = 60.0;        // time limit per cell, s, > 0
  bool energy_exit = true;         // false: every cell runs to max_time_s
  bool use_symmetry = true;        // I1 = I2 on a symmetric grid: mirror half the cells
  bool scalar = false;             // the scalar baseline instead of the vector kernel
  int exit_check_sample = 200;     // cells rerun with the exit off (0: none)
  int reference_sample = 64;       // cells run through SUNDIALS (0: none)
  double reference_time_s = 60.0;  // their duration, s
  IntegratorOptions reference_solver;
  std::uint64_t seed = 1;
  int threads = 0;               // 0: hardware concurrency
  std::string progress_label;    // "" : no progress bar
  EquilibriaOptions equilibria;  // where the wells are searched
  BasinOptions();
  bool IsValid(std::string* why) const;
  // Simulated time between capture tests, s (either method).
  [[nodiscard]] double CheckInterval() const;
};

struct BasinResult {
  std::vector<double> thetas_rad, velocities_rad_per_s;  // grid (cell centres)
  std::vector<int> labels;                               // vi * thetas + ti
  std::vector<float> capture_time_s;                     // per cell (0: captured at once)
  EquilibriaResult equilibria;                           // all equilibria, by θ
  std::vector<std::size_t> stable;                       // label → index into equilibria
  std::vector<double> fractions;                         // per label
  double none_fraction = 0.0, diverged_fraction = 0.0;
  double instant_fraction = 0.0;  // cells labelled without integration
  bool mirrored = false;          // half the grid came from the mirror symmetry
  double mean_capture_time_s = 0.0;
  double seconds = 0.0;
  int threads = 1;
  std::string target;
  int lanes = 1;
  double accepted_steps = 0, rejected_steps = 0;  // over the grid's integrated cells (kDopri5)
  int exit_check_compared = 0, exit_check_agree = 0;
  int reference_compared = 0, reference_agree = 0;
  double reference_seconds = 0.0;
};

// The currents are those of the pendulum's drive, which must be constant. Throws
// std::invalid_argument when the options are invalid or the drive is not constant.
BasinResult ComputeBasins(const Pendulum& pendulum, const BasinOptions& options);

// The basin of equilibrium i (an index into b.equilibria.equilibria): its label and the label's
// share of the cells; label −1 and a NaN share for an equilibrium without one (unstable).
struct EquilibriumBasin {
  int label = -1;
  double fraction = 0.0;  // NaN without a basin
};
EquilibriumBasin BasinOf(const BasinResult& b, std::size_t i);

}  // namespace magpend
