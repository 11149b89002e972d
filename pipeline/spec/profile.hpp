// profile.hpp: run profiles: the same specs at another resolution.
//
// "full" runs every spec as written. "quick" is for CI and for trying a change: every sweep,
// grid, window and fit is cut to a size that keeps the whole report to a few minutes on two cores
// while every analysis, figure and claim still runs (the numbers are coarser, and a quick claim
// verdict can differ from the full one). The profile is written to result.json ("profile") and
// printed on every figure drawn from a non-full run.
//
//   std::string why;
//   if (!ApplyProfile("quick", &spec, &why)) ...;   // spec.profile == "quick"
#pragma once

#include <string>
#include <vector>

#include "pipeline/spec/spec.hpp"

namespace magpend {

// "full", "quick".
const std::vector<std::string>& ProfileNames();

// The quick profile's strobe window: a shorter transient, the fewest samples that still tell
// period 10 from chaos (sample_periods must exceed max_period).
void QuickStrobe(StrobeOptions* s);

// Rewrites the spec's resolutions for the profile and sets spec->profile. False with *why for an
// unknown profile name.
bool ApplyProfile(const std::string& profile, ExperimentSpec* spec, std::string* why);

}  // namespace magpend
