// Amplitude spectra: normalisation, peak finding and naming as fractions of the drive frequency.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/analysis/spectrum.hpp"

namespace magpend {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> Sample(double f, int periods, int per_period,
                           double (*signal)(double, double)) {
  std::vector<double> x;
  const double dt = 1.0 / (f * per_period);
  for (int k = 0; k < periods * per_period; ++k) x.push_back(signal(k * dt, f));
  return x;
}

TEST(Spectrum, OnBinComponentsReadTheirAmplitudesAndAreNamedAsFractionsOfF) {
  const double f = 1.8;
  const auto x = Sample(f, 120, 64, [](double t, double f) {
    return 0.3 + 1.2 * std::sin(2 * kPi * f / 2 * t) + 0.4 * std::cos(2 * kPi * 1.5 * f * t);
  });
  for (const char* window : {"hann", "rectangular"}) {
    SpectrumOptions o;
    o.window = window;
    const SpectrumResult s = AmplitudeSpectrum(x, 1.0 / (f * 64), f, o);
    ASSERT_TRUE(s.ok) << s.message;
    EXPECT_NEAR(s.resolution_hz, f / 120, 1e-12);
    ASSERT_EQ(s.peaks.size(), 3u) << window;
    EXPECT_EQ(s.peaks[0].label, "0");
    EXPECT_EQ(s.peaks[1].label, "f/2");
    EXPECT_EQ(s.peaks[2].label, "3f/2");
    EXPECT_NEAR(s.peaks[0].amplitude_rad, 0.3, 1e-9);
    EXPECT_NEAR(s.peaks[1].amplitude_rad, 1.2, 1e-9);
    EXPECT_NEAR(s.peaks[2].amplitude_rad, 0.4, 1e-9);
    EXPECT_NEAR(s.peaks[1].frequency_hz, 0.9, 1e-9);
  }
}

TEST(Spectrum, ThirdsOfTheDriveFrequencyAreNamed) {
  const double f = 2.0;
  const auto x = Sample(f, 120, 64, [](double t, double f) {
    return std::sin(2 * kPi * f / 3 * t) + 0.5 * std::sin(2 * kPi * f * t) +
           0.25 * std::sin(2 * kPi * 5 * f / 3 * t);
  });
  const SpectrumResult s = AmplitudeSpectrum(x, 1.0 / (f * 64), f, SpectrumOptions{});
  ASSERT_EQ(s.peaks.size(), 3u);
  EXPECT_EQ(s.peaks[0].label, "f/3");
  EXPECT_EQ(s.peaks[1].label, "f");
  EXPECT_EQ(s.peaks[2].label, "5f/3");
  EXPECT_NEAR(s.peaks[2].frequency_hz, 10.0 / 3, 1e-9);
}

TEST(Spectrum, AnOffBinFrequencyIsRefinedWithinATenthOfABin) {
  const double f = 1.0, true_hz = 0.37;  // 0.37 × 120 = 44.4 bins: between bins
  std::vector<double> x;
  const double dt = 1.0 / 64;
  for (int k = 0; k < 120 * 64; ++k) x.push_back(std::sin(2 * kPi * true_hz * k * dt));
  const SpectrumResult s = AmplitudeSpectrum(x, dt, f, SpectrumOptions{});
  ASSERT_FALSE(s.peaks.empty());
  const SpectralPeak& p = *std::max_element(s.peaks.begin(), s.peaks.end(), [](auto& a, auto& b) {
    return a.amplitude_rad < b.amplitude_rad;
  });
  EXPECT_NEAR(p.frequency_hz, true_hz, 0.1 * s.resolution_hz);
  EXPECT_EQ(p.label, "") << "0.37 f is no p/q with q <= 6 within half a bin";
}

TEST(Spectrum, InvalidInputIsReportedNotComputed) {
  SpectrumOptions o;
  o.window = "kaiser";
  EXPECT_FALSE(AmplitudeSpectrum(std::vector<double>(100, 1.0), 0.01, 1.0, o).ok);
  EXPECT_FALSE(AmplitudeSpectrum(std::vector<double>(4, 1.0), 0.01, 1.0, SpectrumOptions{}).ok);
}

}  // namespace
}  // namespace magpend
