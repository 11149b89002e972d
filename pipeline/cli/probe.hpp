// probe.hpp: answer one parameter point from the command line (`magpend probe`).
//
// Constant currents: the equilibria with stability and eigenvalues, ordered by θ. The JSON keys
// ("equilibria", "theta_rad", "stable", "eigenvalues" as [[re, im], [re, im]]) are stable: later
// drives extend the object, never rename them.
//
// AC drive (request.ac set; i1 = Im1 sin ωt, i2 = Im2 sin(ωt − φ)): one trajectory from the
// initial state through transient_periods + sample_periods drive periods T = 1/f (Stroboscope():
// the period class of docs/model.md §3.3, the strobe points, the amplitude from the θ̇ = 0 events
// and samples_per_period dense θ samples per period), the amplitude spectrum of those samples
// (AmplitudeSpectrum(), peaks named as fractions of f), and the largest Lyapunov exponent over
// lyapunov_periods more periods from where the window ends (renormalised every T). JSON keys:
// "period" (0 none, 1..10, 11 longer or chaotic), "period_name", "strobe" ([[θ, θ̇], …]),
// "amplitude_rad", "lyapunov_per_s", "lyapunov_convergence_per_s", "spectrum_peaks_hz",
// "spectrum_peaks" ([{frequency_hz, amplitude_rad, label}]), "model", "alpha_rad", "drive",
// "initial_state", "sigma_nm_per_a", "sigma_source", "settings"; with ac_settings.orbit, "orbit":
// the periodic orbit (period 1–10, Newton shooting from the window's close returns,
// core/analysis/periodic_orbit) nearest the last strobe point, {"found", "period", "stable",
// "multipliers" ([[re, im], …]), "residual", "strobe", "distance"}.
//
//   ProbeRequest q;  q.model = ModelKind::kCharges;  q.currents = {1, 1};
//   nlohmann::json j = Probe(q);   // throws std::invalid_argument for bad input
//   q.ac = AcDrive{.amplitude_1_a = 1, .amplitude_2_a = 1, .frequency_hz = 1.8};
//   j = Probe(q);                  // throws std::runtime_error when an integration fails
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/model/drive.hpp"
#include "core/model/pendulum.hpp"
#include "core/solve/integrator.hpp"

namespace magpend {

struct AcDrive {
  double amplitude_1_a = 0.0;                      // Im1, A, finite
  double amplitude_2_a = 0.0;                      // Im2, A, finite
  double frequency_hz = 0.0;                       // f, Hz, finite, > 0
  double phase_rad = 0.0;                          // φ of coil 2, rad, finite
  std::array<double, 2> initial_state{0.57, 5.0};  // (θ rad, θ̇ rad/s) at t = 0, finite
};

struct AcSettings {
  int transient_periods = 300;  // drive periods discarded before the window, >= 0
  int sample_periods = 64;      // strobe points in the window, > 10 (the largest period named)
  int samples_per_period = 64;  // dense θ samples per period for the spectrum, >= 2
  double tolerance_rad = 1e-3;  // two strobe points are one when closer than this, rad, > 0
  int lyapunov_periods = 128;   // accumulation of the Lyapunov exponent, periods, >= 1
  double rtol = 1e-8;           // relative tolerance (absolute: rtol·1e-2), (0, 1e-2]
  Method method = Method::kArkodeErk;
  bool orbit = false;  // also find the periodic orbit nearest the window's last strobe point
};

struct ProbeRequest {
  ModelKind model = ModelKind::kCharges;
  std::optional<double> alpha_rad;          // default: the preset's π/6
  Currents currents;                        // constant coil currents, A (when ac is unset)
  std::optional<AcDrive> ac;                // set: an AC drive (currents is ignored)
  AcSettings ac_settings;                   // used when ac is set
  std::optional<double> sigma_nm_per_a;     // default: identified by the σ fit
  std::map<std::string, double> overrides;  // any ParameterFields() key → value
};

// The paper preset with command-line overrides (ParameterFields() keys; a did-you-mean for a
// misspelt one), α and σ; σ unset is identified by the σ fit. *sigma_source (when not null) is
// "fit", "given" or "unused". Throws std::invalid_argument for bad input.
PendulumParameters ResolveCliParameters(ModelKind model,
                                        const std::map<std::string, double>& overrides,
                                        std::optional<double> alpha_rad,
                                        std::optional<double> sigma_nm_per_a,
                                        std::string* sigma_source);

// Throws std::invalid_argument for bad input, std::runtime_error when a computation fails (the
// message is the solver's).
nlohmann::json Probe(const ProbeRequest& request);

// A plain-text summary of Probe's JSON for people (either kind of drive).
std::string FormatProbe(const nlohmann::json& probe);

}  // namespace magpend
