// mesh.hpp: triangle meshes of simple solids, the vocabulary the 3-D scenes are built from.
//
// Boxes, cylinders, cones, spheres, tori and tubes along a path, each with outward unit normals
// for smooth lighting, and a Scene that lists them with a background colour. Pure geometry: no
// OpenGL here (render.hpp draws a Scene), so scenes are built and checked without a context.
// Lengths are in metres; z is up.
//
//   scene::Scene s;
//   s.Add(scene::Cylinder({0, 0, 0}, {0, 0, -1}, 0.01), plot::FromHex(0xB0B0B0), "arm");
//   s.Add(scene::Sphere({0, 0, -1}, 0.03), plot::FromHex(0xC0392B), "magnet");
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products of Vec3

#include "renderers/plot/color.hpp"

namespace magpend::scene {

using Vec3 = Eigen::Vector3d;

struct Mesh {
  std::vector<Vec3> positions{};         // vertices, m
  std::vector<Vec3> normals{};           // unit outward normal per vertex
  std::vector<std::uint32_t> indices{};  // triangles, counter-clockwise seen from outside
  std::vector<plot::Rgba> colors{};      // per-vertex colours (empty: the material's colour)

  // Appends another mesh's triangles (same material).
  void Append(const Mesh& other);
  [[nodiscard]] bool empty() const { return indices.empty(); }
};

// How a mesh is shaded.
struct Material {
  plot::Rgba color = plot::colors::kGrey;  // diffuse colour; alpha < 1 is drawn translucent, last
  double specular = 0.25;                  // specular strength, [0, 1]
  double shininess = 24.0;                 // specular exponent, [1, 128]
  bool lit = true;                         // false: flat colour (hints, glows)
};

struct SceneObject {
  Mesh mesh;
  Material material;
  std::string name;  // what it is ("magnet", "coil 1"…): for tests and captions
};

struct Scene {
  std::vector<SceneObject> objects;
  plot::Rgba background = plot::colors::kWhite;

  void Add(Mesh mesh, const Material& material, std::string name);
  void Add(Mesh mesh, const plot::Rgba& color, std::string name);
  // The smallest axis-aligned box holding every vertex: {min, max}. Empty scene: zeros.
  [[nodiscard]] std::pair<Vec3, Vec3> Bounds() const;
};

// An axis-aligned box from its centre and edge lengths.
Mesh Box(const Vec3& centre, const Vec3& size);
// A cylinder of `radius` from a to b, with flat caps when `caps`.
Mesh Cylinder(const Vec3& a, const Vec3& b, double radius, bool caps = true, int segments = 48);
// A cone from a disc of `radius` at `base` to `apex`, with its base cap.
Mesh Cone(const Vec3& base, const Vec3& apex, double radius, int segments = 40);
Mesh Sphere(const Vec3& centre, double radius, int rings = 24, int segments = 48);
// A torus around `axis` (unit or not) through `centre`.
Mesh Torus(const Vec3& centre, const Vec3& axis, double major_radius, double minor_radius,
           int segments = 64, int sides = 12);
// A tube of `radius` along the polyline `path` (open ends); a NaN point breaks it. Per-vertex
// colours follow `colors` when it has one entry per path point.
Mesh Tube(const std::vector<Vec3>& path, double radius, const std::vector<plot::Rgba>& colors = {},
          int sides = 10);
// A flat quad a, b, c, d (counter-clockwise seen from the side its normal faces), two-sided.
Mesh Quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Two unit vectors perpendicular to `axis` and to each other (a right-handed frame with it).
std::pair<Vec3, Vec3> PerpendicularFrame(const Vec3& axis);

}  // namespace magpend::scene
