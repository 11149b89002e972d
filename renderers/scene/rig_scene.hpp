// rig_scene.hpp: the two-coil pendulum rig (docs/model.md §1, §6) as a 3-D scene built from its
// geometry.
//
// The swing plane is x–z with z up and the pivot O at the origin; the shaft runs along +y to a
// post behind the pendulum. The arm hangs at angle θ from the downward vertical with the magnet's
// centre at distance ℓ from O; coil k sits on its axis at angle +α (coil 1, point B) or −α (coil
// 2, point C) below the pivot with its face at distance ℓ + r from O, so the magnet faces a coil
// across the gap r when θ = ±α, the geometry of the magnetic-charge model. Part sizes (magnet,
// coils, windings, shaft) scale with r and ℓ so that any parameter set draws in proportion.
// Current hints: a ring at each coil face whose colour shows the sign and size of the current
// (vermillion i > 0, blue i < 0, grey 0; full colour at `current_scale_a`), and an arrow on the
// axis, out of the face when the coil repels the magnet (i > 0), into it when it attracts.
//
//   scene::RigGeometry g = scene::RigGeometry::From(params);
//   scene::Scene s = scene::BuildRigScene(g, {.theta_rad = 0.4, .current_1_a = 1.0});
//   scene::Vec3 m = scene::MagnetCentre(g, 0.4);   // where the magnet is drawn
#pragma once

#include "core/model/parameters.hpp"
#include "renderers/scene/mesh.hpp"

namespace magpend::scene {

struct RigGeometry {
  double ell_m = 1.2;                      // pivot to magnet centre ℓ, m
  double gap_m = 0.1;                      // magnet to coil face r, m
  double alpha_rad = 0.52359877559829887;  // coil axes at ±α from the downward vertical
  static RigGeometry From(const PendulumParameters& p);
  // The length parts are sized by: min(r, ℓ/4).
  [[nodiscard]] double PartScale() const;
};

struct RigPose {
  double theta_rad = 0.0;    // pendulum angle from the downward vertical
  double current_1_a = 0.0;  // coil 1 (at +α), A
  double current_2_a = 0.0;  // coil 2 (at −α), A
};

struct RigStyle {
  bool current_hints = true;     // rings and arrows showing each coil current
  double current_scale_a = 2.5;  // |i| drawn at full hint colour, A
  bool guides = false;           // the coil axes and the α arcs (the schematic of Fig 1)
  plot::Rgba background = plot::FromHex(0xF4F6F8);
};

// Named points of the drawing, for labels and tests.
struct RigAnchors {
  Vec3 pivot;             // O
  Vec3 magnet;            // magnet centre
  Vec3 coil_face[2];      // centre of coil k's face (B, C)
  Vec3 coil_back[2];      // centre of coil k's far end
  Vec3 alpha_arc_mid[2];  // middle of the α arc of coil k (guides)
  Vec3 base_front;        // front top edge of the base, middle
};

Vec3 MagnetCentre(const RigGeometry& g, double theta_rad);
RigAnchors Anchors(const RigGeometry& g, double theta_rad);

// The rig at one pose: base, post, bearing and shaft, arm, magnet, both coils with windings,
// flanges and mounts, and the hints of `style`.
Scene BuildRigScene(const RigGeometry& g, const RigPose& pose, const RigStyle& style = {});
// The rig without its arm and magnet (the fixed parts, with hints for `pose`'s currents).
Scene BuildRigFrame(const RigGeometry& g, const RigPose& pose, const RigStyle& style = {});
// Adds the arm, hub and magnet at θ; opacity < 1 draws a ghost (multi-exposures).
void AddPendulum(Scene* scene, const RigGeometry& g, double theta_rad, double opacity = 1.0);

// The hint colour of a current: grey at 0, vermillion (i > 0) or blue (i < 0) at |i| >= scale.
plot::Rgba CurrentColor(double current_a, double scale_a);

inline const plot::Rgba kMagnetColor = plot::FromHex(0xC62828);

}  // namespace magpend::scene
