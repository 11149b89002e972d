#include "core/analysis/spectrum.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <mutex>
#include <numbers>

namespace magpend {

bool SpectrumOptions::IsValid(std::string* why) const {
  std::string w;
  if (window != "hann" && window != "rectangular")
    w = "window '" + window + "' is not hann or rectangular";
  else if (!(peak_threshold > 0 && peak_threshold < 1))
    w = "peak_threshold must be in (0, 1)";
  else if (max_peaks < 1)
    w = "max_peaks must be >= 1";
  else if (max_denominator < 1 || max_denominator > 12)
    w = "max_denominator must be in 1..12";
  if (w.empty()) return true;
  if (why) *why = w;
  return false;
}

namespace {

// FFTW's planner is not thread-safe; execution of distinct plans is. Sweeps call this from threads.
std::mutex& PlannerMutex() {
  static std::mutex m;
  return m;
}

struct PlanFree {
  void operator()(fftw_plan p) const {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    fftw_destroy_plan(p);
  }
};

}  // namespace

SpectrumResult AmplitudeSpectrum(const std::vector<double>& x, double dt, double drive_hz,
                                 const SpectrumOptions& opt) {
  SpectrumResult r;
  std::string why;
  if (!opt.IsValid(&why) || x.size() < 8 || !(dt > 0)) {
    r.ok = false;
    r.message = !why.empty() ? "invalid spectrum options: " + why
                             : "a spectrum needs at least 8 samples and a positive step";
    return r;
  }
  const int n = static_cast<int>(x.size());
  r.samples = n;
  r.window = opt.window;
  r.resolution_hz = 1.0 / (n * dt);
  std::vector<double> in(n);
  double gain = 0.0;
  for (int k = 0; k < n; ++k) {
    // Periodic Hann (denominator n, not n − 1): exact coherent gain n/2 and no leakage between bins
    // of an integer number of periods.
    const double w =
        opt.window == "hann" ? 0.5 - 0.5 * std::cos(2 * std::numbers::pi * k / n) : 1.0;
    in[k] = x[k] * w;
    gain += w;
  }
  std::vector<std::complex<double>> out(n / 2 + 1);
  {
    std::unique_ptr<fftw_plan_s, PlanFree> plan;
    {
      std::lock_guard<std::mutex> lock(PlannerMutex());
      plan.reset(fftw_plan_dft_r2c_1d(n, in.data(), reinterpret_cast<fftw_complex*>(out.data()),
                                      FFTW_ESTIMATE));
    }
    if (!plan) {
      r.ok = false;
      r.message = "fftw_plan_dft_r2c_1d failed";
      return r;
    }
    fftw_execute(plan.get());
  }
  r.frequency_hz.resize(out.size());
  r.amplitude.resize(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    r.frequency_hz[k] = k * r.resolution_hz;
    // One-sided: twice the bin magnitude, except at 0 and Nyquist.
    const bool edge = k == 0 || (n % 2 == 0 && static_cast<int>(k) == n / 2);
    r.amplitude[k] = (edge ? 1.0 : 2.0) * std::abs(out[k]) / gain;
  }
  const double top = *std::max_element(r.amplitude.begin(), r.amplitude.end());
  std::vector<SpectralPeak> peaks;
  for (std::size_t k = 0; k < r.amplitude.size(); ++k) {
    const double a = r.amplitude[k];
    const double left = k > 0 ? r.amplitude[k - 1] : -1.0;
    const double right = k + 1 < r.amplitude.size() ? r.amplitude[k + 1] : -1.0;
    if (!(a >= left && a > right) || a < opt.peak_threshold * top || a <= 0) continue;
    SpectralPeak p;
    double offset = 0.0;
    // Neighbours at round-off level mean an on-bin component: nothing to refine.
    if (k > 0 && k + 1 < r.amplitude.size() && std::min(left, right) > 1e-9 * a) {
      const double l = std::log(left), c = std::log(a), rr = std::log(right);
      const double d = l - 2 * c + rr;
      if (d < 0) offset = std::clamp(0.5 * (l - rr) / d, -0.5, 0.5);
    }
    p.frequency_hz = (k + offset) * r.resolution_hz;
    p.amplitude_rad = a;
    if (drive_hz > 0) {
      for (int q = 1; q <= opt.max_denominator && p.label.empty(); ++q) {
        const int num = static_cast<int>(std::lround(p.frequency_hz * q / drive_hz));
        if (std::abs(num * drive_hz / q - p.frequency_hz) <= 0.5 * r.resolution_hz) {
          p.numerator = num;
          p.denominator = q;
          if (num == 0)
            p.label = "0";
          else if (q == 1)
            p.label = num == 1 ? "f" : std::to_string(num) + "f";
          else
            p.label = (num == 1 ? std::string() : std::to_string(num)) + "f/" + std::to_string(q);
        }
      }
    }
    peaks.push_back(p);
  }
  std::sort(peaks.begin(), peaks.end(),
            [](const auto& a, const auto& b) { return a.amplitude_rad > b.amplitude_rad; });
  if (static_cast<int>(peaks.size()) > opt.max_peaks) peaks.resize(opt.max_peaks);
  std::sort(peaks.begin(), peaks.end(),
            [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
  r.peaks = std::move(peaks);
  return r;
}

}  // namespace magpend
