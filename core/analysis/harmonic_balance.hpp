// harmonic_balance.hpp: the subharmonic (f/2) harmonic balance of the approximate model, the
// paper's 12th-order amplitude polynomial, their comparison, and the f/2 amplitude of simulations.
//
// Model. The approximate model of Eq. (17) (ModelKind::kApproximate of Pendulum):
//   J θ̈ + (β+χMs) θ̇ + Cθ + γ(θ − θ³/6) = η(θ−α) i1/((θ−α)²+μ²) + η(θ+α) i2/((θ+α)²+μ²),
// i1 = Im1 sin ωt, i2 = Im2 sin(ωt − φ), ω = 2πf, with μ, η of Eq. (18) (EtaReading chooses η).
//
// Method (our balance). One-term ansatz θ = A cos(ωt/2) + B sin(ωt/2) (Eq. (19)). With r(t) the
// equation residual of the ansatz (left side minus right side), the Galerkin residuals
//   R_c(A,B) = (2/Tp) ∫ r(t) cos(ωt/2) dt,   R_s(A,B) = (2/Tp) ∫ r(t) sin(ωt/2) dt,  Tp = 4π/ω,
// are evaluated by the uniform (trapezoid) rule with `quadrature_points` nodes, spectrally
// accurate for this smooth periodic integrand; their 2x2 Jacobian is analytic (the same quadrature
// of ∂r/∂A, ∂r/∂B). R = 0 is solved by damped Newton from a grid of starts (amplitudes × phases)
// plus (0,0). (A,B) and (−A,−B) are the same orbit shifted by one drive period T = Tp/2 (R is odd
// under that map), so one of each pair is kept. θ = 0 always solves the one-term balance (Γ(0,t)
// has no ω/2 component); it is kept and flagged `trivial`.
// Stability: Floquet multipliers of the approximate ODE linearised around the *ansatz* orbit,
// i.e. the monodromy matrix of δ' = Jf(t, θ_ans(t), θ̇_ans(t)) δ over Tp (Pendulum's analytic
// Jacobian, fixed-step classical RK4 with `floquet_steps` steps). Stable when both |λ| < 1. The
// ansatz is not an exact orbit, so this is an approximation of the true orbit's stability (the
// tests check it against simulation).
//
// The paper's polynomial. Eq. (20) with the coefficients of Eq. (21) exactly as printed, in x = θm²
// (β' = (β+χMs)ω, υ = μ² − α², ψ = Jω² − C − γ); its roots are the eigenvalues of the companion
// matrix (Eigen), polished by Newton in x; the positive real x give θm = √x.
//
// Simulation. SimulatedHalfFrequencyAmplitude integrates any OdeSystem (e.g. Pendulum model 1 or
// "hb") past a transient and projects θ(t), sampled uniformly over an integer number of response
// periods, onto cos(ωt/2), sin(ωt/2) (t measured from the drive's t = 0, so (a, b) compare with
// (A, B)); components at f, 3f/2, ... integrate out exactly.
//
// Reference: Nana, Polczyński, Woafo, Awrejcewicz, arXiv:2602.17836, Eqs. (17)–(21), Fig 13.
//
//   PendulumParameters p = PaperParameters();  p.alpha_rad = pi / 10;  p.sigma_nm_per_a = sigma;
//   HarmonicBalanceResult r = SolveHarmonicBalance(p, 1.0, 1.0, 1.8, 0.0, {});
//   for (const HbBranch& b : r.branches) { b.amplitude_rad; b.stable; }  r.paper_roots_rad;
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include "core/model/parameters.hpp"
#include "core/model/pendulum.hpp"
#include "core/solve/integrator.hpp"
#include "core/solve/ode.hpp"

namespace magpend {

struct HarmonicBalanceOptions {
  int quadrature_points = 256;            // trapezoid nodes per response period Tp, >= 16
  int start_amplitudes = 24;              // amplitude levels of the Newton start grid, >= 1
  int start_phases = 8;                   // phases of the start grid, evenly in [0, π), >= 1
  double max_amplitude_rad = 2.5;         // largest start amplitude, rad, > 0
  double max_branch_amplitude_rad = 4.0;  // converged solutions above this are dropped, rad, > 0
  double max_newton_step_rad = 0.5;       // Newton steps are shortened to this length, rad, > 0
  double newton_tolerance_nm = 1e-12;     // converged when |(R_c, R_s)| <= this, N m, > 0
  int max_iterations = 60;                // Newton iterations per start, >= 1
  double distinct_tolerance_rad = 1e-6;  // two solutions closer than this (up to sign) are one, > 0
  double trivial_amplitude_rad = 1e-8;   // θm below this is the trivial branch θ = 0, rad, >= 0
  int floquet_steps = 2048;              // RK4 steps over Tp for the Floquet multipliers, >= 16
  double agreement_tolerance = 0.05;  // relative |θm − θm,paper|/max of the two for agreement, > 0
  bool IsValid(std::string* why) const;
};

struct HbBranch {
  double a_rad = 0.0;  // A of Eq. (19), rad (sign chosen so that the phase is in (−π/2, π/2])
  double b_rad = 0.0;  // B of Eq. (19), rad
  double amplitude_rad = 0.0;  // θm = √(A²+B²), rad
  double phase_rad = 0.0;      // atan2(B, A), rad
  double residual_nm = 0.0;    // |(R_c, R_s)| at (A, B), N m
  int iterations = 0;          // Newton iterations of the first start that found it
  bool trivial = false;        // θm < trivial_amplitude_rad (θ = 0)
  bool stable = false;         // both Floquet multipliers inside the unit circle
  std::array<std::complex<double>, 2> floquet_multipliers;  // ordered by modulus, largest first
};

// One of our non-trivial branches paired with the nearest root of the paper's polynomial.
struct HbPairing {
  double ours_rad = 0.0;        // our θm, rad
  double paper_rad = 0.0;       // nearest positive root of Eq. (20), rad
  double difference_rad = 0.0;  // ours − paper, rad
  double relative = 0.0;        // |difference| / max(ours, paper)
};

struct HarmonicBalanceResult {
  bool ok = false;
  std::string message;             // why not ok; otherwise a one-line summary
  double frequency_hz = 0.0;       // drive frequency f, Hz
  double amplitude_1_a = 0.0;      // Im1, A
  double amplitude_2_a = 0.0;      // Im2, A
  double phase_rad = 0.0;          // φ, rad
  double mu_rad = 0.0;             // μ of Eq. (18), rad
  double eta = 0.0;                // η of Eq. (18) (per parameters' eta_reading), N m rad/A
  std::vector<HbBranch> branches;  // every distinct solution, ordered by θm (trivial first)
  std::vector<double> paper_coefficients;  // A0, A2, …, A12 of Eq. (21) (7 values)
  std::vector<double> paper_roots_rad;     // positive real roots θm of Eq. (20), ascending, rad
  std::vector<HbPairing> pairings;         // each non-trivial branch with its nearest paper root
  std::vector<double> unpaired_paper_roots_rad;  // paper roots nearest to none of our branches
  double max_disagreement_relative = 0.0;  // max pairing relative (0 when there are no pairings)
  bool agrees = false;  // same count of non-trivial branches and paper roots, all within tolerance
  std::string comparison;  // the comparison in words, with the numbers
};

// Harmonic balance at one drive point. p must have σ set (the approximate model needs it); its
// alpha_rad and eta_reading are used. Never throws; a failure is ok = false with a message.
HarmonicBalanceResult SolveHarmonicBalance(const PendulumParameters& p, double amplitude_1_a,
                                           double amplitude_2_a, double frequency_hz,
                                           double phase_rad, const HarmonicBalanceOptions& options);

// The Galerkin residuals (R_c, R_s) of the ansatz (A, B) for a pendulum (any model; its drive must
// be the sinusoid at frequency_hz), N m, by the uniform rule with `points` nodes.
std::array<double, 2> GalerkinResidual(const Pendulum& pendulum, double frequency_hz, double a_rad,
                                       double b_rad, int points);

// Floquet multipliers of the pendulum linearised around the ansatz orbit (A, B) over Tp = 2/f,
// ordered by modulus, largest first.
std::array<std::complex<double>, 2> AnsatzFloquetMultipliers(const Pendulum& pendulum,
                                                             double frequency_hz, double a_rad,
                                                             double b_rad, int steps);

// A0, A2, …, A12 of Eq. (21) exactly as printed (7 values); p needs σ for η.
std::vector<double> PaperPolynomialCoefficients(const PendulumParameters& p, double amplitude_1_a,
                                                double amplitude_2_a, double frequency_hz,
                                                double phase_rad);
// Positive real roots θm of Σ A_{2k} θm^{2k} = 0 (coefficients A0, A2, …), ascending, rad.
std::vector<double> PaperPolynomialRoots(const std::vector<double>& coefficients);

struct SubharmonicAmplitudeOptions {
  double transient_drive_periods = 200.0;  // discarded time before sampling, in T = 1/f, >= 0
  int sample_response_periods = 20;        // sampled response periods Tp = 2/f, >= 1
  int samples_per_response_period = 256;   // uniform samples per Tp, >= 8
  int component = 0;                       // which state component is θ, 0 <= c < Dimension()
  double escape_angle_rad = 50.0;          // |θ| beyond this ends the run as escaped, rad, > 0
  IntegratorOptions solver;                // the SUNDIALS integrator used
  bool IsValid(std::string* why) const;
};

struct SubharmonicAmplitude {
  bool ok = false;
  std::string message;          // the integrator's message, or the escape, when not ok
  bool escaped = false;         // |θ| passed escape_angle_rad (the approximate model's θ³ lets
                                // orbits run off to infinity); then ok = false and no amplitude
  double amplitude_rad = 0.0;   // √(a²+b²), the f/2 amplitude, rad
  double a_rad = 0.0;           // (2/Ts) ∫ θ cos(ωt/2) dt over the sample, rad
  double b_rad = 0.0;           // (2/Ts) ∫ θ sin(ωt/2) dt over the sample, rad
  double mean_rad = 0.0;        // mean of θ over the sample, rad
  double half_range_rad = 0.0;  // (max θ − min θ)/2 over the samples, rad
};

// The f/2 component of component `options.component` of system's trajectory from y0 (t0 = 0).
SubharmonicAmplitude SimulatedHalfFrequencyAmplitude(const OdeSystem& system, double frequency_hz,
                                                     const std::vector<double>& y0,
                                                     const SubharmonicAmplitudeOptions& options);

struct HbSweepOptions {
  HarmonicBalanceOptions balance;  // per-point harmonic balance
  std::vector<ModelKind> simulated_models = {ModelKind::kApproximate};  // may be empty
  std::vector<double> initial_state = {0.57, 5.0};  // (θ0 rad, θ̇0 rad/s) of each simulation
  SubharmonicAmplitudeOptions simulation;           // transient, sampling, integrator
  bool IsValid(std::string* why) const;
};

struct HbSweepPoint {
  double current_amplitude_a = 0.0;             // Im1 = Im2, A
  HarmonicBalanceResult balance;                // our branches and the paper's roots
  std::vector<SubharmonicAmplitude> simulated;  // one per HbSweepOptions::simulated_models
};

struct HbSweepResult {
  bool ok = false;      // every balance solved (a failed or escaped simulation stays in its point)
  std::string message;  // the first balance failure, when not ok
  std::vector<HbSweepPoint> points;
};

// Fig 13: Im1 = Im2 = Im over current_amplitudes_a at fixed f, φ and p.alpha_rad.
HbSweepResult SweepHarmonicBalance(const PendulumParameters& p, double frequency_hz,
                                   double phase_rad,
                                   const std::vector<double>& current_amplitudes_a,
                                   const HbSweepOptions& options);

}  // namespace magpend
