#include "renderers/scene/phase_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace magpend::scene {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A round extent just above the largest |value| (1, 1.5, 2, 3, 5 × 10^k).
double NiceExtent(double v) {
  if (!(v > 0.0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 1.5, 2.0, 3.0, 5.0, 10.0})
    if (m * p >= v * 1.02) return m * p;
  return 10.0 * p;
}

plot::Rgba Darker(const plot::Rgba& c, double f) { return {c.r * f, c.g * f, c.b * f, c.a}; }

}  // namespace

Vec3 PhasePoint(double phase_rad, double theta_rad, double velocity_rad_per_s,
                double theta_extent_rad, double velocity_extent_rad_per_s) {
  const double u = kPhaseSectionHalf * theta_rad / theta_extent_rad;
  const double v = kPhaseSectionHalf * velocity_rad_per_s / velocity_extent_rad_per_s;
  return {(1.0 + u) * std::cos(phase_rad), (1.0 + u) * std::sin(phase_rad), v};
}

Scene BuildPhaseScene(const std::vector<PhaseOrbit>& orbits, const PhaseSceneOptions& options,
                      PhaseAnchors* anchors) {
  double th = options.theta_extent_rad, vel = options.velocity_extent_rad_per_s;
  if (th <= 0.0 || vel <= 0.0) {
    double mt = 0.0, mv = 0.0;
    for (const PhaseOrbit& o : orbits) {
      for (double x : o.theta_rad)
        if (std::isfinite(x)) mt = std::max(mt, std::abs(x));
      for (double x : o.velocity_rad_per_s)
        if (std::isfinite(x)) mv = std::max(mv, std::abs(x));
    }
    if (th <= 0.0) th = NiceExtent(mt);
    if (vel <= 0.0) vel = NiceExtent(mv);
  }
  Scene s;
  s.background = plot::colors::kWhite;
  const double h = kPhaseSectionHalf, tube = options.tube_radius;

  // The cage: the centre circle and meridian rings every π/4.
  Material cage;
  cage.color = plot::FromHex(0xC8CDD3);
  cage.specular = 0.1;
  s.Add(Torus(Vec3::Zero(), Vec3::UnitZ(), 1.0, 0.5 * tube, 128, 6), cage, "centre circle");
  for (int k = 1; k < 4; ++k) {  // φ = 0 has the section plane
    const double phi = kTwoPi * k / 4;
    std::vector<Vec3> ring;
    for (int i = 0; i <= 96; ++i) {
      const double a = kTwoPi * i / 96;
      ring.push_back(PhasePoint(phi, th * std::cos(a), vel * std::sin(a), th, vel));
    }
    s.Add(Tube(ring, 0.5 * tube, {}, 6), cage, "section ring");
  }
  // Orbits.
  for (std::size_t k = 0; k < orbits.size(); ++k) {
    const PhaseOrbit& o = orbits[k];
    std::vector<Vec3> path;
    path.reserve(o.phase_rad.size());
    for (std::size_t i = 0; i < o.phase_rad.size(); ++i)
      path.push_back(PhasePoint(o.phase_rad[i], o.theta_rad[i], o.velocity_rad_per_s[i], th, vel));
    Material m;
    m.color = o.color;
    m.specular = 0.35;
    s.Add(Tube(path, tube, {}, 8), m, "orbit " + std::to_string(k));
  }
  Material axis;
  axis.color = plot::FromHex(0x3C4048);
  if (options.section) {
    for (std::size_t k = 0; k < orbits.size(); ++k) {
      Material m;
      m.color = Darker(orbits[k].color, 0.8);
      m.specular = 0.5;
      Mesh dots;
      for (const auto& p : orbits[k].strobe)
        if (std::isfinite(p[0]) && std::isfinite(p[1]))
          dots.Append(Sphere(PhasePoint(0.0, p[0], p[1], th, vel), 3.0 * tube, 10, 16));
      s.Add(std::move(dots), m, "strobe " + std::to_string(k));
    }
    Material plane;
    plane.color = plot::Rgba{0.55, 0.62, 0.75, 0.22};
    plane.specular = 0.0;
    const double e = 1.08 * h;
    s.Add(Quad({1 - e, 0, -e}, {1 + e, 0, -e}, {1 + e, 0, e}, {1 - e, 0, e}), plane,
          "section plane");
  }
  // Axes of the φ = 0 section (θ outward, θ̇ up) and the direction of ωt.
  const double e = 1.15 * h;
  const Vec3 c(1, 0, 0);
  s.Add(Cylinder(c - Vec3(e, 0, 0), c + Vec3(e, 0, 0), 0.6 * tube, true, 12), axis, "theta axis");
  s.Add(Cone(c + Vec3(e, 0, 0), c + Vec3(e + 0.08, 0, 0), 2.2 * tube), axis, "theta axis");
  s.Add(Cylinder(c - Vec3(0, 0, e), c + Vec3(0, 0, e), 0.6 * tube, true, 12), axis,
        "velocity axis");
  s.Add(Cone(c + Vec3(0, 0, e), c + Vec3(0, 0, e + 0.08), 2.2 * tube), axis, "velocity axis");
  std::vector<Vec3> arc;
  const double ar = 1.0 + 1.3 * h;
  for (int i = 0; i <= 40; ++i) {
    const double phi = 0.25 + 0.9 * i / 40.0;
    arc.push_back({ar * std::cos(phi), ar * std::sin(phi), 0.0});
  }
  s.Add(Tube(arc, 0.8 * tube, {}, 8), axis, "phase arrow");
  const Vec3 tip(ar * std::cos(1.25), ar * std::sin(1.25), 0.0);
  s.Add(Cone(arc.back(), tip, 2.5 * tube), axis, "phase arrow");
  if (anchors != nullptr) {
    anchors->theta_axis_end = c + Vec3(e + 0.1, 0, 0);
    anchors->velocity_axis_end = c + Vec3(0, 0, e + 0.1);
    anchors->phase_arrow_tip = tip;
    anchors->theta_extent_rad = th;
    anchors->velocity_extent_rad_per_s = vel;
  }
  return s;
}

}  // namespace magpend::scene
