// camera.hpp: a perspective camera orbiting a target, and the projection of scene points to pixels.
//
// The camera sits at `distance_m` from `target`, at `azimuth_deg` about the vertical z axis
// (0: looking along +y, so x runs to the right) and `elevation_deg` above the horizontal. Its
// view and projection matrices (OpenGL conventions, column vectors) are what render.cpp loads, so
// `Project` says exactly where a point lands in the image: tests check rendered pixels there and
// figures put labels there.
//
//   scene::Camera cam = scene::FitCamera(scene, {.azimuth_deg = -25, .elevation_deg = 12}, 4.0/3);
//   Eigen::Vector3d px = scene::Project(cam, {0, 0, -1.2}, 800, 600);  // x, y from top-left, depth
#pragma once

#include <Eigen/Core>

#include "renderers/scene/mesh.hpp"

namespace magpend::scene {

struct Camera {
  Vec3 target = Vec3::Zero();   // the point looked at, m
  double azimuth_deg = -25.0;   // about +z; 0 looks along +y
  double elevation_deg = 12.0;  // above the horizontal, (−89, 89)
  double distance_m = 0.0;      // from the target; <= 0: FitCamera chooses
  double fov_deg = 28.0;        // vertical field of view, (1, 120)
  double zoom = 1.0;            // FitCamera: > 1 frames tighter

  [[nodiscard]] Vec3 Eye() const;
  // World → eye (OpenGL's modelview).
  [[nodiscard]] Eigen::Matrix4d View() const;
  // Eye → clip for a width/height `aspect`, with near/far planes around the target.
  [[nodiscard]] Eigen::Matrix4d Projection(double aspect) const;
  bool IsValid(std::string* why) const;
};

// The camera with its target at the centre of the scene's bounds (when `fit_target`) and, unless
// distance_m > 0, the nearest distance that keeps every vertex in view for the aspect (with a
// 6 % margin at zoom 1; zoom > 1 comes closer).
Camera FitCamera(const Scene& scene, Camera camera, double aspect, bool fit_target = true);

// Where `point` lands in a width × height image: x and y in pixels from the top-left corner, z
// the window depth in [0, 1] (NaN when behind the camera).
Vec3 Project(const Camera& camera, const Vec3& point, int width_px, int height_px);

}  // namespace magpend::scene
