#include "renderers/scene/mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace magpend::scene {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::uint32_t Index(const Mesh& m) { return static_cast<std::uint32_t>(m.positions.size()); }

void Triangle(Mesh* m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m->indices.insert(m->indices.end(), {a, b, c});
}

// A disc of `radius` at `centre` facing `normal`.
void Disc(Mesh* m, const Vec3& centre, const Vec3& normal, double radius, int segments) {
  const auto [u, v] = PerpendicularFrame(normal);
  const Vec3 n = normal.normalized();
  const std::uint32_t c = Index(*m);
  m->positions.push_back(centre);
  m->normals.push_back(n);
  for (int k = 0; k < segments; ++k) {
    const double a = kTwoPi * k / segments;
    m->positions.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
    m->normals.push_back(n);
  }
  for (int k = 0; k < segments; ++k) {
    const std::uint32_t p = c + 1 + static_cast<std::uint32_t>(k);
    const std::uint32_t q = c + 1 + static_cast<std::uint32_t>((k + 1) % segments);
    Triangle(m, c, p, q);
  }
}

// Two triangles per cell of a (rows + 1) × (cols + 1) vertex grid stored row by row from `base`,
// wound counter-clockwise when rows run along the first and columns along the second surface
// direction of a right-handed (first, second, outward) frame.
void GridTriangles(Mesh* m, std::uint32_t base, int rows, int cols) {
  const auto row = static_cast<std::uint32_t>(cols + 1);
  for (int i = 0; i < rows; ++i) {
    for (int k = 0; k < cols; ++k) {
      const std::uint32_t p =
          base + static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(k);
      Triangle(m, p, p + row, p + 1);
      Triangle(m, p + 1, p + row, p + row + 1);
    }
  }
}

}  // namespace

void Mesh::Append(const Mesh& other) {
  const std::uint32_t base = Index(*this);
  const bool had_colors = !colors.empty() || !other.colors.empty();
  if (had_colors) {
    colors.resize(positions.size(), plot::colors::kGrey);
  }
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  if (had_colors) {
    if (other.colors.empty()) {
      colors.resize(positions.size(), plot::colors::kGrey);
    } else {
      colors.insert(colors.end(), other.colors.begin(), other.colors.end());
    }
  }
  for (std::uint32_t i : other.indices) indices.push_back(base + i);
}

void Scene::Add(Mesh mesh, const Material& material, std::string name) {
  objects.push_back(SceneObject{std::move(mesh), material, std::move(name)});
}

void Scene::Add(Mesh mesh, const plot::Rgba& color, std::string name) {
  Material m;
  m.color = color;
  Add(std::move(mesh), m, std::move(name));
}

std::pair<Vec3, Vec3> Scene::Bounds() const {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const SceneObject& o : objects) {
    for (const Vec3& p : o.mesh.positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (!std::isfinite(lo.x())) return {Vec3::Zero(), Vec3::Zero()};
  return {lo, hi};
}

std::pair<Vec3, Vec3> PerpendicularFrame(const Vec3& axis) {
  const Vec3 w = axis.normalized();
  const Vec3 helper = std::abs(w.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  const Vec3 u = helper.cross(w).normalized();
  return {u, w.cross(u)};
}

Mesh Box(const Vec3& centre, const Vec3& size) {
  Mesh m;
  const Vec3 h = size / 2.0;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      Vec3 n = Vec3::Zero();
      n[axis] = sign;
      const Vec3 u = Vec3::Unit((axis + 1) % 3) * h[(axis + 1) % 3];
      const Vec3 v = Vec3::Unit((axis + 2) % 3) * h[(axis + 2) % 3];
      const Vec3 c = centre + n.cwiseProduct(h);
      const std::uint32_t b = Index(m);
      for (const Vec3& p : std::array<Vec3, 4>{c - u - v, c + u - v, c + u + v, c - u + v}) {
        m.positions.push_back(p);
        m.normals.push_back(n);
      }
      // (u, v, n) is right-handed, so (−u−v, u−v, u+v) is counter-clockwise seen from +n.
      if (sign > 0) {
        Triangle(&m, b, b + 1, b + 2), Triangle(&m, b, b + 2, b + 3);
      } else {
        Triangle(&m, b, b + 2, b + 1), Triangle(&m, b, b + 3, b + 2);
      }
    }
  }
  return m;
}

Mesh Cylinder(const Vec3& a, const Vec3& b, double radius, bool caps, int segments) {
  Mesh m;
  const Vec3 axis = b - a;
  const auto [u, v] = PerpendicularFrame(axis);
  for (int k = 0; k <= segments; ++k) {
    const double t = kTwoPi * k / segments;
    const Vec3 n = std::cos(t) * u + std::sin(t) * v;
    for (const Vec3& end : std::array<Vec3, 2>{a, b}) {
      m.positions.push_back(end + radius * n);
      m.normals.push_back(n);
    }
  }
  for (int k = 0; k < segments; ++k) {
    const auto i = static_cast<std::uint32_t>(2 * k);
    Triangle(&m, i, i + 2, i + 1);
    Triangle(&m, i + 1, i + 2, i + 3);
  }
  if (caps) {
    Disc(&m, a, -axis, radius, segments);
    Disc(&m, b, axis, radius, segments);
  }
  return m;
}

Mesh Cone(const Vec3& base, const Vec3& apex, double radius, int segments) {
  Mesh m;
  const Vec3 axis = apex - base;
  const double height = axis.norm();
  const auto [u, v] = PerpendicularFrame(axis);
  const Vec3 w = axis / height;
  for (int k = 0; k <= segments; ++k) {
    const double t = kTwoPi * k / segments;
    const Vec3 radial = std::cos(t) * u + std::sin(t) * v;
    const Vec3 n = (height * radial + radius * w).normalized();
    m.positions.push_back(base + radius * radial);
    m.normals.push_back(n);
    m.positions.push_back(apex);
    m.normals.push_back(n);
  }
  for (int k = 0; k < segments; ++k) {
    const auto i = static_cast<std::uint32_t>(2 * k);
    Triangle(&m, i, i + 2, i + 1);
  }
  Disc(&m, base, -axis, radius, segments);
  return m;
}

Mesh Sphere(const Vec3& centre, double radius, int rings, int segments) {
  Mesh m;
  for (int i = 0; i <= rings; ++i) {
    const double phi = std::numbers::pi * i / rings;
    for (int k = 0; k <= segments; ++k) {
      const double t = kTwoPi * k / segments;
      const Vec3 n(std::sin(phi) * std::cos(t), std::sin(phi) * std::sin(t), std::cos(phi));
      m.positions.push_back(centre + radius * n);
      m.normals.push_back(n);
    }
  }
  GridTriangles(&m, 0, rings, segments);
  return m;
}

Mesh Torus(const Vec3& centre, const Vec3& axis, double major_radius, double minor_radius,
           int segments, int sides) {
  Mesh m;
  const auto [u, v] = PerpendicularFrame(axis);
  const Vec3 w = axis.normalized();
  for (int i = 0; i <= segments; ++i) {
    const double t = kTwoPi * i / segments;
    const Vec3 radial = std::cos(t) * u + std::sin(t) * v;
    for (int k = 0; k <= sides; ++k) {
      const double s = kTwoPi * k / sides;
      const Vec3 n = std::cos(s) * radial + std::sin(s) * w;
      m.positions.push_back(centre + major_radius * radial + minor_radius * n);
      m.normals.push_back(n);
    }
  }
  GridTriangles(&m, 0, segments, sides);
  return m;
}

Mesh Tube(const std::vector<Vec3>& path, double radius, const std::vector<plot::Rgba>& colors,
          int sides) {
  Mesh m;
  const bool colored = colors.size() == path.size();
  std::size_t start = 0;
  while (start < path.size()) {
    // One unbroken run [start, end).
    while (start < path.size() && !path[start].allFinite()) ++start;
    std::size_t end = start;
    while (end < path.size() && path[end].allFinite()) ++end;
    if (end - start >= 2) {
      // Parallel transport of the frame keeps the tube from twisting.
      Vec3 tangent = (path[start + 1] - path[start]).normalized();
      Vec3 u = PerpendicularFrame(tangent).first;
      const std::uint32_t base = Index(m);
      for (std::size_t i = start; i < end; ++i) {
        const Vec3 next = i + 1 < end ? path[i + 1] : path[i];
        const Vec3 prev = i > start ? path[i - 1] : path[i];
        const Vec3 t = (next - prev).normalized();
        if (t.allFinite()) {
          u = (u - u.dot(t) * t);
          if (u.norm() < 1e-9) u = PerpendicularFrame(t).first;
          u.normalize();
          tangent = t;
        }
        const Vec3 v = tangent.cross(u);
        for (int k = 0; k <= sides; ++k) {
          const double s = kTwoPi * k / sides;
          const Vec3 n = std::cos(s) * u + std::sin(s) * v;
          m.positions.push_back(path[i] + radius * n);
          m.normals.push_back(n);
          if (colored) m.colors.push_back(colors[i]);
        }
      }
      const auto row = static_cast<std::uint32_t>(sides + 1);
      for (std::size_t i = 0; i + 1 < end - start; ++i) {
        for (int k = 0; k < sides; ++k) {
          const std::uint32_t p =
              base + static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(k);
          Triangle(&m, p, p + 1, p + row);
          Triangle(&m, p + 1, p + row + 1, p + row);
        }
      }
    }
    start = end;
  }
  return m;
}

Mesh Quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Mesh m;
  const Vec3 n = (b - a).cross(d - a).normalized();
  for (const Vec3& p : std::array<Vec3, 4>{a, b, c, d}) {
    m.positions.push_back(p);
    m.normals.push_back(n);
  }
  Triangle(&m, 0, 1, 2), Triangle(&m, 0, 2, 3);
  return m;
}

}  // namespace magpend::scene
