#include "reports/paper_text.hpp"

namespace magpend::report {

std::span<const PaperFigure> PaperFigures() {
  static constexpr PaperFigure kFigures[] = {
      {1, "schematic of the pendulum and the two coils",
       "not applicable: a drawing of the rig, no model output", "not applicable: a drawing"},
      {2, "equilibrium positions against I_{2}: approximate roots and Newton–Raphson"},
      {3, "real parts of the Jacobian's eigenvalues against I_{2}"},
      {4, "the potential U(θ) for four current pairs", nullptr,
       "not applicable: the potential is not measured; its minima are Fig 2's equilibria, measured "
       "there"},
      {5, "basins of attraction of the stable equilibria", nullptr,
       "not applicable: a basin map needs thousands of prescribed initial states (θ0, θ̇0), which a "
       "rig cannot set"},
      {6, "two-parameter period map over (I_{m}, f), α = π/10"},
      {7, "two-parameter period map over (I_{m}, f), α = π/6"},
      {8, "bifurcation diagrams and largest Lyapunov exponents against f"},
      {9, "four coexisting attractors at f = 1.35 Hz"},
      {10, "phase portrait and spectrum, f = 1.8 Hz, in phase"},
      {11, "phase portrait and spectrum, f = 2 Hz, out of phase"},
      {12, "phase portrait and spectrum, f = 2 Hz, I_{m} = 0.4 A"},
      {13, "θ_{m} against I_{m}: harmonic balance and simulation",
       "not applicable to the balance: Eq. (20) is the approximate model's, built from model 1 "
       "(model 2 runs through the experiment's stepped amplitudes)",
       nullptr},
      {14, "response diagrams, α = π/10", nullptr,
       "text reading; the caption reading's experiment is the stepped-amplitude sweep of Fig 13, "
       "fig13a_exp, drawn as maxima in fig14_caption_exp"},
      {15, "response diagrams, α = π/8", nullptr,
       "text reading; the caption reading's experiment is the stepped-amplitude sweep of Fig 13, "
       "fig13b_exp, drawn as maxima in fig14_caption_exp"},
      {16, "the rig and its signal-flow diagram", "not applicable: a drawing",
       "not applicable: a drawing"},
      {17, "phase portraits: model 1 / experiment / model 2, I_{m} = 1.5 A, f = 3.5 Hz"},
      {18, "phase portraits: model 1 / experiment / model 2, I_{m} = 0.5 A, f = 3 Hz"},
      {19, "phase portraits: model 1 / experiment / model 2, I_{m} = 1.5 A, f = 4 Hz"},
      {20, "phase portraits: model 1 / experiment / model 2, out of phase, f = 3.5 Hz"},
      {21, "phase portraits: model 1 / experiment / model 2, out of phase, f = 4.5 Hz"},
  };
  return kFigures;
}

std::span<const Reading> Readings() {
  static constexpr Reading kReadings[] = {
      {"σ of model 1 is never given.",
       "σ is identified by a least-squares fit of model 1's torque to model 2's (unit current, ε "
       "from r and ℓ); fits to the rig's logs give it again.",
       "parameters"},
      {"ℓ = 1.2 m is implausible for J and γ (0.12 m fits both).",
       "The table's value is kept: with r = 0.1 m it gives ε = 3.2e-3 (ℓ = 0.12 m with the same r "
       "would give 0.19). The rig views are drawn with ℓ = 1.2 m.",
       "parameters"},
      {"Period n, \"no oscillation\", transients and tolerances are not defined.",
       "Period n is the number of distinct stroboscopic points (θ, θ̇) at t = kT after a "
       "transient, within a stated tolerance; every spec states its transient, window and "
       "tolerances.",
       "fig-6"},
      {"Figs 14–15: the captions say bifurcation diagrams against Im, the text a portrait and a "
       "spectrum at f = 1.8 Hz, Im = 0.2 A.",
       "Both readings are computed (fig14_caption*, fig14_text, fig15_text).", "fig-14"},
      {"Fig 11: caption α = π/10, text π/8; Fig 3: caption I1 = ±1.5 A, text ±1 A; Fig 8: "
       "caption θ(0) = 0.57, text −0.57.",
       "The caption's version is the figure; fig11_text is the text's.", "fig-11"},
      {"The text calls the f/2-dominated response near 1.8 Hz period-3.",
       "The period class is computed (Fig 10 reports what the strobe finds).", "fig-10"},
      {"There is no experimental data in the paper.",
       "A virtual rig, richer than both models, writes logs in the rig's formats; Figs 17–21 use "
       "them.",
       "fig-17"},
  };
  return kReadings;
}

}  // namespace magpend::report
