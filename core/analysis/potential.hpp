// potential.hpp: the potential U(θ) of constant currents (Eq. (16) for model 1) and its shape.
//
// U is sampled on a grid for the figure; its extrema are not read off the grid but taken from
// FindEquilibria (the zeros of −dU/dθ), so minima and maxima are exact. The shape is summarised as
// the number of wells (minima), their depths below the neighbouring barriers, and a symmetry
// measure max|U(θ) − U(−θ)| / (max U − min U) over the grid (0 for a symmetric potential).
//
//   PotentialResult r = ComputePotential(pendulum, Currents{-1, -1}, PotentialOptions{});
//   r.wells == 2;  r.asymmetry < 1e-12;
#pragma once

#include <string>
#include <vector>

#include "core/analysis/equilibria.hpp"

namespace magpend {

struct PotentialOptions {
  double theta_min_rad = -3.141592653589793;  // plotted interval start, rad
  double theta_max_rad = 3.141592653589793;   // plotted interval end, rad (symmetric for asymmetry)
  int points = 4001;                          // samples of U, >= 3
  EquilibriaOptions equilibria;               // how the extrema are found
  bool IsValid(std::string* why) const;
};

struct PotentialExtremum {
  double theta_rad = 0.0;
  double potential_j = 0.0;
  bool minimum = false;  // a stable equilibrium
  std::string label;     // paper letter when known
};

struct PotentialResult {
  bool ok = true;
  std::string message;
  std::vector<double> theta_rad;           // grid
  std::vector<double> potential_j;         // U on the grid
  std::vector<PotentialExtremum> extrema;  // ordered by θ
  int wells = 0;                           // number of minima
  double asymmetry = 0.0;                  // max|U(θ) − U(−θ)| / (max U − min U)
  std::string shape;                       // "monostable", "bistable", "tristable", "N-stable"
  EquilibriaResult equilibria;             // the zeros of −dU/dθ behind `extrema`
};

PotentialResult ComputePotential(const Pendulum& pendulum, Currents currents,
                                 const PotentialOptions& options);

}  // namespace magpend
