// phase_scene.hpp: orbits of a forced pendulum lifted onto the drive phase and drawn on a torus.
//
// The extended phase space of a periodically driven oscillator is (θ, θ̇, ωt mod 2π); closing the
// phase makes it a solid torus. A sample at phase φ sits at
//     P = (R + u) (cos φ, sin φ, 0) + v ẑ,   u = h θ / θ_ext,   v = h θ̇ / θ̇_ext,
// with R = 1 and h = 0.55, so each meridian section is a (θ, θ̇) plane: θ outward, θ̇ up. A
// period-n orbit closes after n turns; a chaotic one fills a band. The stroboscopic section
// φ = 0 is a translucent plane that the orbits pierce at their strobe points (spheres); thin grey
// rings mark the sections at φ = π/2, π, 3π/2 and an arrow the direction of ωt. Coexisting
// attractors (Fig 9) are told apart by colour.
//
//   scene::PhaseAnchors at;
//   scene::Scene s = scene::BuildPhaseScene(orbits, {}, &at);
#pragma once

#include <array>
#include <string>
#include <vector>

#include "renderers/scene/mesh.hpp"

namespace magpend::scene {

struct PhaseOrbit {
  std::vector<double> phase_rad;              // ωt mod 2π of each sample
  std::vector<double> theta_rad;              // θ of each sample
  std::vector<double> velocity_rad_per_s;     // θ̇ of each sample
  std::vector<std::array<double, 2>> strobe;  // (θ, θ̇) at phase 0
  plot::Rgba color = plot::colors::kBlack;
};

struct PhaseSceneOptions {
  double theta_extent_rad = 0.0;           // θ at the section's edge; <= 0: from the data
  double velocity_extent_rad_per_s = 0.0;  // θ̇ at the section's edge; <= 0: from the data
  double tube_radius = 0.006;              // orbit tube radius, in units of R
  bool section = true;                     // the translucent φ = 0 plane and strobe spheres
};

// Points for 2-D labels.
struct PhaseAnchors {
  Vec3 theta_axis_end;     // tip of the θ arrow on the section
  Vec3 velocity_axis_end;  // tip of the θ̇ arrow on the section
  Vec3 phase_arrow_tip;    // tip of the ωt arrow
  double theta_extent_rad = 0.0;
  double velocity_extent_rad_per_s = 0.0;
};

inline constexpr double kPhaseSectionHalf = 0.55;  // h: half-size of a section, units of R

Vec3 PhasePoint(double phase_rad, double theta_rad, double velocity_rad_per_s,
                double theta_extent_rad, double velocity_extent_rad_per_s);

Scene BuildPhaseScene(const std::vector<PhaseOrbit>& orbits, const PhaseSceneOptions& options,
                      PhaseAnchors* anchors = nullptr);

}  // namespace magpend::scene
