// profile.hpp: profile-likelihood intervals of a solved trajectory fit (internal to fits/; the
// method is in trajectory_fit.hpp): one free value held at trial points on each side, everything
// else re-solved, the bound where 2·cost has risen by the threshold, which is scaled by the
// residuals' long-run variance along the profile's direction.
#pragma once

#include <string>
#include <vector>

#include <ceres/ceres.h>
#include <Eigen/Core>

#include "fits/shooting.hpp"

namespace magpend::shooting {

struct ProfileProblem {
  const Shared* sh = nullptr;
  std::vector<const LogData*> logs;   // their weights (Huber × glitch mask)
  Freedom freedom;                    // what the fit freed
  const Shooting* optimum = nullptr;  // the solved blocks
  ceres::Solver::Options options;     // for the re-solves
  double cost = 0.0;                  // 2·cost at the optimum
  // The rise of 2·cost at a bound is kChiSquare × k, with k the long-run variance of the weighted
  // residuals along the direction the profiled value moves them (Newey–West, Bartlett window of
  // `window` samples), from the first trial point of each side; at least min_variance (the
  // linearised intervals' s² × AR(1) factor).
  double chi_square = 3.841458820694124;
  int window = 100;
  double min_variance = 0.0;
  std::vector<std::vector<double>> residuals;  // weighted, at the optimum, per log
  std::vector<std::size_t> free_indices;       // the free values, as indices into Shooting::blocks
  Eigen::MatrixXd covariance;                  // of the free values in block units (may be NaN)
  std::vector<double> lower, upper;            // bounds of the free values, block units
};

struct ProfileInterval {
  double lo = 0.0, hi = 0.0;  // block units
  bool open_lo = false, open_hi = false;
  bool ok = true;  // false: the re-solves failed (why)
  std::string why;
  int solves = 0;
  double lowest_cost = 0.0;                     // the lowest 2·cost a re-solve reached
  double variance_lo = 0.0, variance_hi = 0.0;  // k of each side
};

// The interval of free value `entry` (a position in free_indices).
ProfileInterval Profile(const ProfileProblem& p, std::size_t entry);

}  // namespace magpend::shooting
