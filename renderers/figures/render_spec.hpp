// render_spec.hpp: how an experiment's figure is drawn (the spec's `render` section): figure
// kinds as panels, formats, page size, axis limits and labels, colours, and the camera of the 3-D
// kinds. Plain data; the spec reader (pipeline/spec) fills it, renderers/figures reads it.
//
//   RenderSpec r;  r.figures = {"maxima", "lyapunov"};  r.width_mm = 160;
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace magpend {

// How the 3-D figure kinds are drawn (rig_view, snapshot, filmstrip, multi_exposure,
// attractor_3d: renderers/scene, off-screen by OSMesa).
struct SceneView {
  // Camera about the vertical (0 looks along the shaft, +y) and above the horizontal, degrees;
  // NaN: the figure kind's (rig −25°, 12°; attractor −30°, 35°).
  double azimuth_deg = std::numeric_limits<double>::quiet_NaN();    // [-360, 360]
  double elevation_deg = std::numeric_limits<double>::quiet_NaN();  // [-85, 85]
  double fov_deg = 28.0;  // vertical field of view, (1, 120)
  double zoom = 1.0;      // > 1 frames tighter, (0.05, 50]
  // What the rig's camera frames: "rig" (all of it), "coils" (both coils and the magnet's reach),
  // "coil_1" or "coil_2" (that coil and the magnet near it).
  std::string focus = "rig";
  std::vector<double> times_s;  // snapshot / filmstrip instants, s (empty: evenly spaced)
  int frames = 6;               // filmstrip frames when times_s is empty, [1, 24]
  int exposures = 12;           // multi-exposure poses over one drive period, [2, 64]
  int response = 0;             // which initial state of a forced response, >= 0
  int periods = 8;              // attractor_3d: last drive periods drawn per orbit, [1, 2000]
  int supersample = 3;          // antialiasing factor, [1, 4]
  bool current_hints = true;    // coil current rings and arrows
  bool animation = false;       // also write <id>.webp: one drive period (or the run), looping
  int animation_frames = 48;    // frames of the animation, [4, 240]
};

// How the experiment's figure is drawn (renderers/figures). Every field has a default, so a spec
// without `render` still gets its analysis kind's default figure.
struct RenderSpec {
  bool enabled = true;               // false: write data only
  std::vector<std::string> figures;  // figure kinds, drawn side by side as panels (a), (b)…
  std::vector<std::string> formats = {"png", "svg", "pdf"};  // any of png, svg, pdf
  double width_mm = 80.0;                                    // page width, mm, [20, 500]
  double height_mm = 60.0;                                   // page height, mm, [20, 500]
  double dpi = 300.0;                                        // PNG resolution, [50, 1200]
  double x_min = std::numeric_limits<double>::quiet_NaN();   // axis limits in the plotted
  double x_max = std::numeric_limits<double>::quiet_NaN();   // units; NaN = automatic
  double y_min = std::numeric_limits<double>::quiet_NaN();
  double y_max = std::numeric_limits<double>::quiet_NaN();
  std::string x_label;  // Pango markup; "" = the figure kind's label
  std::string y_label;
  std::string title;                // above the plot; "" = none
  std::vector<std::string> colors;  // "#rrggbb" per series, overriding the kind's defaults in order
  SceneView scene;                  // the 3-D figure kinds
};

namespace figures {

// The 3-D figure kinds (drawn by renderers/scene): rig_view, signal_flow, snapshot, filmstrip,
// multi_exposure, attractor_3d. Plain data, so that the spec reader needs no renderer.
inline bool IsSceneFigure(std::string_view kind) {
  for (std::string_view k :
       {"rig_view", "signal_flow", "snapshot", "filmstrip", "multi_exposure", "attractor_3d"})
    if (kind == k) return true;
  return false;
}

}  // namespace figures
}  // namespace magpend
