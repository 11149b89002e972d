#include "renderers/scene/rig_scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace magpend::scene {

namespace {

const plot::Rgba kBrass = plot::FromHex(0xC9A13B);
const plot::Rgba kAluminium = plot::FromHex(0xB8BEC6);
const plot::Rgba kCopper = plot::FromHex(0xB8692E);
const plot::Rgba kBobbin = plot::FromHex(0x30343A);
const plot::Rgba kSteel = plot::FromHex(0x6E7681);
const plot::Rgba kWood = plot::FromHex(0x9C7A54);
const plot::Rgba kGuide = plot::FromHex(0x5A6270);
const plot::Rgba kNeutral = plot::FromHex(0x9AA0A6);

Vec3 Direction(double angle_rad) { return {std::sin(angle_rad), 0.0, -std::cos(angle_rad)}; }

double Lowest(const RigGeometry& g) {
  const double s = g.PartScale();
  const double coil_end = g.ell_m + g.gap_m + 0.9 * s;
  return -std::max({coil_end * std::cos(g.alpha_rad) + 0.45 * s, g.ell_m + 0.4 * s});
}

double CoilAngle(const RigGeometry& g, int k) { return k == 0 ? g.alpha_rad : -g.alpha_rad; }

void AddCoil(Scene* s, const RigGeometry& g, int k, double current_a, const RigStyle& style) {
  const double sc = g.PartScale();
  const Vec3 d = Direction(CoilAngle(g, k));
  const double face = g.ell_m + g.gap_m, length = 0.9 * sc, radius = 0.42 * sc;
  const Vec3 a = face * d, b = (face + length) * d;
  const std::string name = "coil " + std::to_string(k + 1);
  s->Add(Cylinder(a, b, 0.93 * radius), kBobbin, name + " bobbin");
  // Windings: a stack of copper turns, so the coil reads as a coil at any size.
  Mesh turns;
  const int n = 9;
  const double pitch = 0.8 * length / n;
  for (int i = 0; i < n; ++i) {
    const Vec3 c = a + (0.1 * length + pitch * (i + 0.5)) * d;
    turns.Append(Torus(c, d, radius, 0.5 * pitch, 48, 10));
  }
  Material copper;
  copper.color = kCopper;
  copper.specular = 0.55;
  copper.shininess = 40;
  s->Add(std::move(turns), copper, name + " windings");
  s->Add(Cylinder(a, a + 0.08 * length * d, 1.18 * radius), kBobbin, name + " front flange");
  s->Add(Cylinder(b - 0.08 * length * d, b, 1.18 * radius), kBobbin, name + " back flange");
  s->Add(Cylinder(a - 0.01 * sc * d, a, 0.38 * radius), kSteel, name + " core");
  // Mount: a post from the back flange down to the base.
  const double base_z = Lowest(g);
  const Vec3 foot(b.x(), 0.0, base_z);
  s->Add(Cylinder(b, foot, 0.09 * sc), kSteel, name + " mount");
  if (style.current_hints) {
    Material hint;
    hint.lit = false;
    hint.color = CurrentColor(current_a, style.current_scale_a);
    s->Add(Torus(a - 0.02 * sc * d, d, 1.32 * radius, 0.07 * sc, 64, 10), hint, name + " current");
    const double frac = std::min(std::abs(current_a) / style.current_scale_a, 1.0);
    if (frac > 0.02) {
      const double len = (0.25 + 0.45 * frac) * g.gap_m;
      const Vec3 tail = a - 0.03 * sc * d;
      // Out of the face (towards O) when the coil repels the magnet.
      const Vec3 out = -d;
      if (current_a > 0) {
        s->Add(Cylinder(tail, tail + 0.6 * len * out, 0.035 * sc), hint, name + " field");
        s->Add(Cone(tail + 0.6 * len * out, tail + len * out, 0.09 * sc), hint, name + " field");
      } else {
        s->Add(Cylinder(tail + len * out, tail + 0.4 * len * out, 0.035 * sc), hint,
               name + " field");
        s->Add(Cone(tail + 0.4 * len * out, tail, 0.09 * sc), hint, name + " field");
      }
    }
  }
}

}  // namespace

RigGeometry RigGeometry::From(const PendulumParameters& p) {
  RigGeometry g;
  g.ell_m = p.ell_m;
  g.gap_m = p.r_m;
  g.alpha_rad = p.alpha_rad;
  return g;
}

double RigGeometry::PartScale() const { return std::min(gap_m, 0.25 * ell_m); }

Vec3 MagnetCentre(const RigGeometry& g, double theta_rad) { return g.ell_m * Direction(theta_rad); }

RigAnchors Anchors(const RigGeometry& g, double theta_rad) {
  RigAnchors a;
  const double sc = g.PartScale();
  a.pivot = Vec3::Zero();
  a.magnet = MagnetCentre(g, theta_rad);
  for (int k = 0; k < 2; ++k) {
    const Vec3 d = Direction(CoilAngle(g, k));
    a.coil_face[k] = (g.ell_m + g.gap_m) * d;
    a.coil_back[k] = (g.ell_m + g.gap_m + 0.9 * sc) * d;
    a.alpha_arc_mid[k] = 0.35 * g.ell_m * Direction(CoilAngle(g, k) / 2.0);
  }
  a.base_front = {0.0, -1.6 * sc, Lowest(g)};
  return a;
}

plot::Rgba CurrentColor(double current_a, double scale_a) {
  const double f = std::clamp(std::abs(current_a) / scale_a, 0.0, 1.0);
  const plot::Rgba hue = current_a >= 0 ? plot::FromHex(0xE8590C) : plot::FromHex(0x1C6DD0);
  return {kNeutral.r + f * (hue.r - kNeutral.r), kNeutral.g + f * (hue.g - kNeutral.g),
          kNeutral.b + f * (hue.b - kNeutral.b), 1.0};
}

Scene BuildRigFrame(const RigGeometry& g, const RigPose& pose, const RigStyle& style) {
  Scene s;
  s.background = style.background;
  const double sc = g.PartScale();
  const double base_z = Lowest(g);
  const double half_x = (g.ell_m + g.gap_m + sc) * std::sin(g.alpha_rad) + 2.0 * sc;
  const double post_y = 1.1 * sc;
  // Base plate.
  Material wood;
  wood.color = kWood;
  wood.specular = 0.08;
  s.Add(Box({0.0, post_y / 2.0, base_z - 0.12 * sc}, {2 * half_x, post_y + 3.2 * sc, 0.24 * sc}),
        wood, "base");
  // Post and bearing block behind the pendulum.
  s.Add(Box({0.0, post_y, (base_z + 0.5 * sc) / 2.0}, {0.45 * sc, 0.45 * sc, -base_z + 0.5 * sc}),
        kSteel, "post");
  s.Add(Box({0.0, post_y - 0.32 * sc, 0.0}, {0.7 * sc, 0.2 * sc, 0.7 * sc}), kSteel, "bearing");
  Material brass;
  brass.color = kBrass;
  brass.specular = 0.6;
  brass.shininess = 48;
  s.Add(Cylinder({0.0, -0.3 * sc, 0.0}, {0.0, post_y - 0.2 * sc, 0.0}, 0.08 * sc), brass, "shaft");
  for (int k = 0; k < 2; ++k)
    AddCoil(&s, g, k, k == 0 ? pose.current_1_a : pose.current_2_a, style);
  if (style.guides) {
    Material guide;
    guide.lit = false;
    guide.color = kGuide;
    const double w = 0.018 * sc;
    // The downward vertical and both coil axes from O, and the α arcs between them.
    s.Add(Cylinder({0, -0.2 * sc, 0}, {0, -0.2 * sc, -(g.ell_m + g.gap_m)}, w, false, 12), guide,
          "vertical");
    for (int k = 0; k < 2; ++k) {
      const double ang = CoilAngle(g, k);
      s.Add(Cylinder({0, -0.2 * sc, 0},
                     (g.ell_m + g.gap_m) * Direction(ang) + Vec3(0, -0.2 * sc, 0), w, false, 12),
            guide, "axis " + std::to_string(k + 1));
      std::vector<Vec3> arc;
      for (int i = 0; i <= 40; ++i)
        arc.push_back(0.3 * g.ell_m * Direction(ang * i / 40.0) + Vec3(0, -0.2 * sc, 0));
      s.Add(Tube(arc, 1.5 * w, {}, 8), guide, "alpha arc " + std::to_string(k + 1));
    }
  }
  return s;
}

void AddPendulum(Scene* s, const RigGeometry& g, double theta_rad, double opacity) {
  const double sc = g.PartScale();
  const Vec3 d = Direction(theta_rad);
  const Vec3 m = g.ell_m * d;
  const double magnet_len = 0.5 * sc;
  Material alu;
  alu.color = kAluminium;
  alu.color.a = opacity;
  alu.specular = 0.5;
  alu.shininess = 40;
  s->Add(Cylinder({0, -0.12 * sc, 0}, m - 0.5 * magnet_len * d, 0.065 * sc), alu, "arm");
  Material brass;
  brass.color = kBrass;
  brass.color.a = opacity;
  brass.specular = 0.6;
  s->Add(Cylinder({0, -0.3 * sc, 0}, {0, 0.1 * sc, 0}, 0.2 * sc), brass, "hub");
  Material magnet;
  magnet.color = kMagnetColor;
  magnet.color.a = opacity;
  magnet.specular = 0.35;
  s->Add(Cylinder(m - 0.5 * magnet_len * d, m + 0.5 * magnet_len * d, 0.3 * sc), magnet, "magnet");
}

Scene BuildRigScene(const RigGeometry& g, const RigPose& pose, const RigStyle& style) {
  Scene s = BuildRigFrame(g, pose, style);
  AddPendulum(&s, g, pose.theta_rad);
  return s;
}

}  // namespace magpend::scene
