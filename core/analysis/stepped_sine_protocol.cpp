// stepped_sine_protocol.cpp: the stepped-sine protocol (visits, their times and drive) from its
// setup, and the setup's and reading options' checks. Apart from the computation so that the spec
// side links it without the solvers.
#include "core/analysis/stepped_sine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace magpend {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace

bool SteppedSineSetup::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(std::isfinite(from) && std::isfinite(to)) || from == to)
    return fail("from and to must be finite and differ");
  if (count < 2) return fail("count must be >= 2");
  if (!(settle_s >= 0) || !std::isfinite(settle_s)) return fail("settle_s must be >= 0");
  if (sample_periods < 4 || sample_periods % 2 != 0)
    return fail(
        "sample_periods must be even and >= 4 (the f/2 amplitude needs whole response "
        "periods)");
  if (sweep_frequency ? (std::min(from, to) <= 0) : !(frequency_hz > 0))
    return fail("frequencies must be > 0");
  if (!rows_a.empty() && !sweep_frequency) return fail("rows_a needs a frequency sweep");
  for (double a : rows_a)
    if (!(a >= 0) || !std::isfinite(a)) return fail("row amplitudes must be finite and >= 0");
  return true;
}

SteppedSineDrive SteppedSineProtocol::Drive() const {
  std::vector<SteppedSineDrive::Step> steps;
  for (const SineVisit& v : visits)
    steps.push_back({v.start_s, v.frequency_hz, v.amplitude_1_a, v.amplitude_2_a});
  return {steps, setup.phase_rad};
}

SteppedSineProtocol MakeSteppedSineProtocol(const SteppedSineSetup& s) {
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument("stepped sine: " + why);
  SteppedSineProtocol p;
  p.setup = s;
  std::vector<std::size_t> order;
  for (int k = 0; k < s.count; ++k) order.push_back(static_cast<std::size_t>(k));
  if (s.down)
    for (int k = s.count - 2; k >= 0; --k) order.push_back(static_cast<std::size_t>(k));
  double t = 0.0, phase = 0.0;  // the drive phase at t
  const std::size_t rows = std::max<std::size_t>(1, s.rows_a.size());
  for (std::size_t n = 0; n < rows * order.size(); ++n) {
    SineVisit v;
    v.row = n / order.size();
    v.level = order[n % order.size()];
    v.direction = n % order.size() < static_cast<std::size_t>(s.count) ? 1 : -1;
    v.value = s.from + (s.to - s.from) * static_cast<double>(v.level) / (s.count - 1);
    v.frequency_hz = s.sweep_frequency ? v.value : s.frequency_hz;
    v.amplitude_1_a = s.sweep_frequency ? s.amplitude_1_a : v.value;
    v.amplitude_2_a = s.sweep_frequency ? s.amplitude_2_a : v.value;
    if (!s.rows_a.empty()) v.amplitude_1_a = v.amplitude_2_a = s.rows_a[v.row];
    v.start_s = t;
    const double w = kTwoPi * v.frequency_hz;
    // The first phase zero at or after the settling.
    const double settled_phase = phase + w * s.settle_s;
    const double zero = std::ceil(settled_phase / kTwoPi - 1e-12) * kTwoPi;
    v.read_s = t + (zero - phase) / w;
    v.end_s = v.read_s + s.sample_periods / v.frequency_hz;
    phase = zero + kTwoPi * s.sample_periods;
    t = v.end_s;
    p.visits.push_back(v);
  }
  return p;
}

bool SineReadOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(tolerance_rad > 0)) return fail("tolerance_rad must be > 0");
  if (!(velocity_scale_s >= 0)) return fail("velocity_scale_s must be >= 0");
  if (!(still_threshold_rad >= 0)) return fail("still_threshold_rad must be >= 0");
  if (max_period < 1 || max_period > 10) return fail("max_period must be in 1..10");
  if (!(prominence_rad > 0)) return fail("prominence_rad must be > 0");
  if (half_window < 1 || order < 1 || order >= 2 * half_window + 1)
    return fail(
        "the Savitzky-Golay window needs half_window >= 1 and 1 <= order < 2 half_window + 1");
  return true;
}

}  // namespace magpend
