// responses.hpp: forced responses as tables, and coexisting attractors told apart; encoder logs
// analysed as a measurement with the same tables.
//
// A forced response (a simulated run from one initial state, or one log) is written as rows of
// the portrait, strobe, spectrum, peaks and responses tables (core/analysis/tables.hpp), one block
// per initial state `ic`. Responses are grouped into attractors: periodic responses of one code
// whose strobe points coincide (each point of one within 10 tolerances of a point of the other),
// and code-11 responses whose strobe clouds have means within a quarter of their spread and
// spreads within 25 %.
//
// Logs: θ from the counts, θ̇ by Savitzky–Golay, and over the window [transient_s, end]: strobe
// points interpolated at t = kT, the period class, the attractors, the spectrum of θ and the
// largest Lyapunov exponent from the states alone (sine drives), or the record at 200 Hz (no
// drive).
//
//   ResponseTables t;
//   t.AddSpectrum(0, spectrum);  int attractor = t.AddAttractor(strobe, options);
//   LogResponses r = AnalyseLogResponses(logs, {}, options, 1.8, "logs");
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/spectrum.hpp"
#include "core/analysis/strobe.hpp"
#include "core/io/csv.hpp"
#include "core/io/encoder_log.hpp"

namespace magpend {

// How encoder logs are analysed as a measurement (rig and logs analyses).
struct LogResponseOptions {
  double transient_s = 0.0;       // start of the analysed window, s
  int samples_per_period = 128;   // portrait and spectrum samples (sine runs)
  double tolerance_rad = 0.03;    // strobe points closer than this are one
  int velocity_half_window = 12;  // Savitzky–Golay window of θ̇, samples each side
  SpectrumOptions spectrum;
  // The largest Lyapunov exponent from the window's states (sine runs; lyapunov_data.hpp): the
  // states (θ, velocity_scale_s·θ̇) at lyapunov_phases phases of each period, separations followed
  // for lyapunov_horizon_periods, resolved to 3 encoder counts.
  bool lyapunov = true;
  int lyapunov_phases = 16;
  double lyapunov_horizon_periods = 4.0;
};

// A strobe cloud's descriptor, for telling attractors apart.
struct StrobeCloud {
  int code;
  double mean_theta, mean_v, sd_theta, sd_v;
  std::vector<std::array<double, 2>> points;
};

// The tables of a forced response (one schema for simulated runs and logs alike) and the grouping
// of responses into attractors.
struct ResponseTables {
  ResponseTables();
  Table portrait, strobe, spectrum, peaks, responses;
  std::vector<StrobeCloud> clouds;
  std::vector<int> attractor;

  // The spectrum's bins and peaks for initial state ic; returns the peaks as JSON.
  nlohmann::json AddSpectrum(double ic, const SpectrumResult& sp);
  // The attractor of a response: that of an earlier one it matches (when `group`), else a new one.
  int AddAttractor(const StrobeResult& st, const StrobeOptions& so, bool group = true);
  // Number of distinct attractors so far.
  [[nodiscard]] int Distinct() const;
  // The five tables, in their order.
  [[nodiscard]] std::vector<Table> Take();
};

// 'A', 'B', … for attractor id (capped at 'Z').
std::string AttractorLetter(int id);

struct LogResponses {
  bool ok = true;
  bool bad_input = false;  // not ok because of the logs themselves (another drive, too short)
  std::string message;
  nlohmann::json summary = nlohmann::json::object();
  std::vector<Table> tables;
  // Per log, for the claims: the spectral peaks, the period code, λ from the data (NaN where not
  // estimated) and the attractor.
  std::vector<std::vector<SpectralPeak>> peaks;
  std::vector<int> codes, attractors;
  std::vector<double> lambdas;
  int distinct = 0;
};

// Logs analysed as a measurement: one response per log, with the tables of a forced response.
// initial_states[k] labels log k (else its first sample); frequency_hz > 0 for a sine drive, 0 for
// free decays and ramps. `source` says where the logs come from.
LogResponses AnalyseLogResponses(const std::vector<EncoderLog>& logs,
                                 const std::vector<std::array<double, 2>>& initial_states,
                                 const LogResponseOptions& o, double frequency_hz,
                                 const std::string& source);

}  // namespace magpend
