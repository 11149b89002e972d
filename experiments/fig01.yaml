# yaml-language-server: $schema=../schemas/spec.schema.json
id: fig01
title: "The pendulum and its two coils (rendered from the parameters)"
paper_figure: "1"
caption: "Schematic of the pendulum driven by two coils."
compose:
  panels: [fig01a, fig01b]
  columns: 2
render: {width_mm: 170, height_mm: 95}
