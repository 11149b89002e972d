# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig08
title: "Bifurcation diagrams and Lyapunov exponents versus f, in phase (a, c) and out of phase (b, d)"
paper_figure: "8"
caption: "Bifurcation diagrams and corresponding Lyapunov exponents as a function of the frequency f obtained for a) and c) in phase and b) and d) out-of-phase coil currents respectively. The black curve is obtained with the following initial condition: theta(0) = 0.57 rad, theta-dot(0) = 5.0 rad/s. The blue curve is obtained for increasing f, where the final state at each iteration is used as the initial state for the next iteration."
compose:
  panels: [fig08a:maxima, fig08b:maxima, fig08a:lyapunov, fig08b:lyapunov]
  columns: 2
render: {width_mm: 160, height_mm: 115}
