// ticks.hpp: axis scales (linear, log10) and automatic "nice" tick positions and labels.
//
// Linear ticks take steps from the 1-2-5 family (Heckbert, "Nice numbers for graph labels",
// Graphics Gems 1990), choosing among the candidate steps the one whose tick count is closest to
// the target, with ties going to the larger step (a light form of Talbot, Lin & Hanrahan's 2010
// simplicity/coverage/density score). Log ticks are the decades inside the range with minor ticks
// at 2..9 times each decade; labels read 10<sup>k</sup> (Pango markup).
//
//   plot::TickSet t = plot::ComputeTicks(plot::Scale::kLinear, 0.0, 1.0, /*target_count=*/6);
//   // t.major = {0, 0.2, 0.4, 0.6, 0.8, 1}, t.labels = {"0", "0.2", …}
//   double u = plot::ScaleForward(plot::Scale::kLog, 100.0);  // 2
#pragma once

#include <string>
#include <vector>

namespace magpend::plot {

enum class Scale { kLinear, kLog };

// Scale space: identity for linear, log10 for log. Non-positive values on a log scale give NaN.
double ScaleForward(Scale scale, double value);
double ScaleInverse(Scale scale, double scaled);

struct TickSet {
  std::vector<double> major{};        // data values of labelled ticks, ascending, inside the range
  std::vector<std::string> labels{};  // Pango markup, one per major tick
  std::vector<double> minor{};  // data values of unlabelled ticks, ascending, inside the range
  double step = 0.0;            // linear: major step in data units; log: decades per major tick
};

// Ticks for [lo, hi] (lo < hi; lo > 0 on a log scale). target_count: about how many major ticks
// fit the axis (>= 2). Minor ticks: linear 4 or 5 per interval (5 for steps 1·10^k and 5·10^k's
// halves), log 2..9 per decade.
TickSet ComputeTicks(Scale scale, double lo, double hi, int target_count);

// The nice linear step for a range and target count, from {1, 2, 5}·10^k.
double NiceStep(double lo, double hi, int target_count);

// A tick label for `value` on a linear axis with major step `step`: the fewest decimals the step
// needs, U+2212 minus, "0" for zero, and m×10<sup>k</sup> when |value| >= 1e5 or step < 1e-3.
std::string FormatLinearTick(double value, double step);

}  // namespace magpend::plot
