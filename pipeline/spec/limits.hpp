// limits.hpp: how much one spec may ask for, and the refusal of a spec whose estimated cost is
// above it, so that a mistyped count (a basin grid of 10^10 cells, a sweep of 10^9 values) is an
// input error with its estimate instead of a run that fills the memory or never ends.
//
// Three limits, each the default below unless the environment sets it (MAGPEND_MAX_STEPS,
// MAGPEND_MAX_MEMORY_MB, MAGPEND_MAX_PIXELS) and a spec's own `limits:` section sets it again
// (`limits: {max_steps: 1e12}`: the spec knows it is big). The estimate is the analysis kind's
// (Cost, pipeline/kinds/kind.hpp) plus the figure's pixels.
//
//   CostLimits l = LimitsFromEnvironment(&problems);
//   std::string why = CheckCost(EstimateSpecCost(spec), l);   // "" when within the limits
#pragma once

#include <string>
#include <vector>

#include "pipeline/kinds/kind.hpp"

namespace magpend {

struct RenderSpec;

struct CostLimits {
  // Twice the largest shipped spec's worst case (Fig 5's basins: 1e6 cells × 6e4 RK4 steps, most
  // cells ending early) and about an hour of one core at the ensemble's rate.
  double max_steps = 2e11;
  double max_memory_mb = 4096;  // the results' estimated peak memory
  double max_pixels = 5e7;      // the largest image (a 500 × 500 mm page at 360 dpi)
};

// The defaults with the environment's MAGPEND_MAX_STEPS, MAGPEND_MAX_MEMORY_MB and
// MAGPEND_MAX_PIXELS applied. A variable that is set but not a positive number (an expression is
// fine) is left at its default and described in *problems.
CostLimits LimitsFromEnvironment(std::vector<std::string>* problems);

// The pixels and memory of drawing a figure: the PNG page at its dpi, the 3-D panels at their
// supersampling, the frames of an animation.
Cost RenderCost(const RenderSpec& r);

// "" when `cost` is within `limits`, else the refusal: the estimate, the limit it passes and how
// to raise it. `part` says which limit: "steps", "memory" or "pixels" (in *part).
std::string CheckCost(const Cost& cost, const CostLimits& limits, std::string* part);

// "about 6.1e+10 integration steps (…), 150 MB of memory" for a message.
std::string DescribeCost(const Cost& cost);

}  // namespace magpend
