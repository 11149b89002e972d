# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig08_exp
title: "Stepped-sine sweeps of f up and down: the experiment beside models 1 and 2 through the same protocol"
paper_figure: "8"
caption: "Bifurcation diagrams and corresponding Lyapunov exponents as a function of the frequency f obtained for a) and c) in phase and b) and d) out-of-phase coil currents respectively. The black curve is obtained with the following initial condition: theta(0) = 0.57 rad, theta-dot(0) = 5.0 rad/s. The blue curve is obtained for increasing f, where the final state at each iteration is used as the initial state for the next iteration."
note: "The virtual rig's stepped-sine runs (fig08a_exp in phase, fig08b_exp out of phase) read as measurements, with models 1 (black) and 2 (blue) simulated through the same protocol: rising f (left) and falling f (right)."
compose:
  panels: [fig08a_exp:maxima_up, fig08a_exp:maxima_down, fig08b_exp:maxima_up, fig08b_exp:maxima_down]
  columns: 2
render: {width_mm: 160, height_mm: 115}
