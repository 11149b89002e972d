// spectrum.hpp: amplitude spectra of sampled responses, with peaks named as fractions of f.
//
// Method: the sampled signal (uniform step, an integer number of drive periods so that every
// harmonic and subharmonic k·f/q with q dividing the period count falls on a bin) is multiplied by
// a window, transformed with FFTW's real-to-complex DFT (Frigo & Johnson, Proc. IEEE 93, 2005), and
// normalised by the window's coherent gain so that a sinusoid of amplitude A on a bin reads A (a
// constant c reads c at 0 Hz). Peaks are local maxima above a fraction of the largest one, their
// frequency refined by a parabola through the log amplitudes of the three bins, and named p/q·f
// with the smallest q ≤ max_denominator within half a bin ("0", "f/2", "3f/2", "5f/3" …).
//
//   SpectrumResult s = AmplitudeSpectrum(theta, 1.0 / rate_hz, drive_hz, SpectrumOptions{});
//   for (const SpectralPeak& p : s.peaks) { p.frequency_hz; p.amplitude_rad; p.label; }
#pragma once

#include <string>
#include <vector>

namespace magpend {

struct SpectrumOptions {
  std::string window = "hann";   // "hann" or "rectangular"
  double peak_threshold = 0.02;  // peaks below this fraction of the largest are ignored, (0, 1)
  int max_peaks = 10;            // at most this many peaks, the largest, >= 1
  int max_denominator = 6;       // q in the p/q·f labels, 1..12
  bool IsValid(std::string* why) const;
};

struct SpectralPeak {
  double frequency_hz = 0.0;   // refined peak frequency
  double amplitude_rad = 0.0;  // normalised amplitude at the peak bin
  std::string label;           // "f/2", "3f/2", "0", or "" when no p/q fits within half a bin
  int numerator = 0, denominator = 1;  // the fraction behind label (0/1 for no fit)
};

struct SpectrumResult {
  bool ok = true;
  std::string message;
  std::vector<double> frequency_hz;  // bins 0 … N/2
  std::vector<double> amplitude;     // normalised amplitude per bin, signal units
  double resolution_hz = 0.0;        // bin width 1/(N·dt)
  int samples = 0;                   // N
  std::string window;
  std::vector<SpectralPeak> peaks;  // by frequency
};

// `samples` at spacing `dt_s`; `drive_hz` names the peaks (0: no names).
SpectrumResult AmplitudeSpectrum(const std::vector<double>& samples, double dt_s, double drive_hz,
                                 const SpectrumOptions& options);

}  // namespace magpend
