#include "renderers/scene/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

namespace magpend::scene {

namespace {
double Rad(double deg) { return deg * std::numbers::pi / 180.0; }
}  // namespace

Vec3 Camera::Eye() const {
  const double az = Rad(azimuth_deg), el = Rad(elevation_deg);
  // Azimuth 0: the camera stands on −y and looks along +y.
  const Vec3 back(-std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
  return target + distance_m * back;
}

Eigen::Matrix4d Camera::View() const {
  const Vec3 eye = Eye();
  const Vec3 f = (target - eye).normalized();
  const Vec3 s = f.cross(Vec3::UnitZ()).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Camera::Projection(double aspect) const {
  // Near and far bracket the target generously; the scenes are a few metres across.
  const double near_m = std::max(distance_m * 0.05, 1e-3);
  const double far_m = distance_m * 4.0 + 1.0;
  const double f = 1.0 / std::tan(Rad(fov_deg) / 2.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far_m + near_m) / (near_m - far_m);
  p(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  p(3, 2) = -1.0;
  return p;
}

bool Camera::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (!target.allFinite()) return fail("target must be finite");
  if (!(elevation_deg > -89.0 && elevation_deg < 89.0))
    return fail("elevation_deg must be in (-89, 89), got " + std::to_string(elevation_deg));
  if (!std::isfinite(azimuth_deg)) return fail("azimuth_deg must be finite");
  if (!(fov_deg > 1.0 && fov_deg < 120.0))
    return fail("fov_deg must be in (1, 120), got " + std::to_string(fov_deg));
  if (!(zoom > 0.05 && zoom <= 50.0))
    return fail("zoom must be in (0.05, 50], got " + std::to_string(zoom));
  if (!std::isfinite(distance_m)) return fail("distance_m must be finite");
  return true;
}

Camera FitCamera(const Scene& scene, Camera camera, double aspect, bool fit_target) {
  const auto [lo, hi] = scene.Bounds();
  if (fit_target) camera.target = (lo + hi) / 2.0;
  if (camera.distance_m <= 0.0) {
    // The nearest distance at which every vertex is inside the view: a vertex at view-space
    // (x, y) and depth z towards the camera (relative to the target) needs
    // d >= z + |x| / tan(half_h) and d >= z + |y| / tan(half_v).
    camera.distance_m = 1.0;
    const Eigen::Matrix4d view = camera.View();
    const Eigen::Matrix3d rot = view.block<3, 3>(0, 0);
    const double tv = std::tan(Rad(camera.fov_deg) / 2.0), th = tv * aspect;
    double d = 1e-3;
    for (const SceneObject& o : scene.objects) {
      for (const Vec3& p : o.mesh.positions) {
        const Vec3 q = rot * (p - camera.target);  // camera axes; +z towards the camera
        d = std::max({d, q.z() + std::abs(q.x()) / th, q.z() + std::abs(q.y()) / tv});
      }
    }
    // zoom 1 leaves a 6 % margin.
    camera.distance_m = 1.06 * d / camera.zoom;
  }
  return camera;
}

Vec3 Project(const Camera& camera, const Vec3& point, int width_px, int height_px) {
  const Eigen::Matrix4d m =
      camera.Projection(static_cast<double>(width_px) / height_px) * camera.View();
  const Eigen::Vector4d clip = m * point.homogeneous();
  if (clip.w() <= 0.0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1.0) / 2.0 * width_px, (1.0 - ndc.y()) / 2.0 * height_px,
          (ndc.z() + 1.0) / 2.0};
}

}  // namespace magpend::scene
