// equilibria.hpp: equilibria of the pendulum under constant currents, their stability, and the
// paper's approximate roots.
//
// Method. The equilibria are the zeros of F(θ) = Γ(θ) − Cθ − γ sin θ (Eq. (10)) on [θmin, θmax].
// First the critical points of F (zeros of the analytic F') are bracketed on a fine grid and
// refined by bisection; between two consecutive critical points F is monotone, so each such piece
// holds at most one root, found by Newton's method safeguarded by bisection. Two roots closer than
// the grid spacing are therefore still separated (their critical point lies between them), and a
// double root (a saddle-node, F = F' = 0) is reported once, flagged degenerate. Stability follows
// from the eigenvalues of the linearisation at θ̇ = 0 (Eqs. (14)–(15), computed with Eigen).
//
// ApproximateRoots() evaluates Eqs. (11)–(13) as printed (model 1 only), so Fig 2 can set them
// beside the exact roots and report how far apart they are.
//
//   EquilibriaResult r = FindEquilibria(pendulum, Currents{1.0, 1.0}, EquilibriaOptions{});
//   for (const Equilibrium& e : r.equilibria) { e.theta_rad; e.stable; e.eigenvalues; }
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include "core/model/pendulum.hpp"

namespace magpend {

struct EquilibriaOptions {
  double theta_min_rad = -3.141592653589793;  // search interval start, rad
  double theta_max_rad = 3.141592653589793;   // search interval end, rad, > theta_min_rad
  int grid_points = 20001;  // bracketing grid, >= 3 (spacing ≪ √ε ≈ 0.057 rad)
  double degenerate_torque_nm =
      1e-12;                 // |F| at a critical point below which it is a double root, > 0
  int max_iterations = 200;  // Newton/bisection iterations per root, >= 10
  bool IsValid(std::string* why) const;
};

struct Equilibrium {
  double theta_rad = 0.0;    // position
  double residual_nm = 0.0;  // F(θ) at the returned θ
  std::array<std::complex<double>, 2>
      eigenvalues;          // of the linearisation, 1/s, ordered by real part
  bool stable = false;      // both real parts < 0
  bool degenerate = false;  // double root (F' = 0 there)
  std::string type;   // "stable node", "stable focus", "saddle", "unstable node", "unstable focus",
                      // "non-hyperbolic"
  std::string label;  // the paper's letter (a, b, o, c, d) when the count fits its case, else ""
};

struct EquilibriaResult {
  bool ok = true;
  std::string message;                  // why not ok
  std::vector<Equilibrium> equilibria;  // ordered by θ
  [[nodiscard]] int StableCount() const;
};

EquilibriaResult FindEquilibria(const Pendulum& pendulum, Currents currents,
                                const EquilibriaOptions& options);

// The paper's letters for equilibria sorted by θ: five roots are a, b, o, c, d; three roots are
// b, o, c (I1, I2 ≤ 0), a, b, c (I1 ≤ 0 < I2) or b, c, d (I2 ≤ 0 < I1), as in section 3.1.
// Returns an empty vector when the count does not fit the case.
std::vector<std::string> PaperLabels(std::size_t count, Currents currents);

// Eq. (13) evaluated with the coefficients of Eq. (12): θa, θb, θo, θc, θd (NaN where the
// formula has no real value), and which of them the paper's case analysis says exist.
struct ApproximateRoots {
  static constexpr std::array<const char*, 5> kLabels = {"a", "b", "o", "c", "d"};
  std::array<double, 5> theta_rad;  // in kLabels order
  std::array<bool, 5> expected;     // the paper's case (i)–(iv) includes this root
};
ApproximateRoots ComputeApproximateRoots(const PendulumParameters& params, Currents currents);

// Eigenvalues of [[0, 1], [k, −d]] sorted by real part, then imaginary part.
std::array<std::complex<double>, 2> SortedEigenvalues(const Eigen::Matrix2d& m);

}  // namespace magpend
