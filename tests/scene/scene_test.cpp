// renderers/scene: meshes face outwards, the camera projects where the rasteriser draws, the rig
// lands where its geometry says, renders are deterministic, and failures are clear errors.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "renderers/scene/animation.hpp"
#include "renderers/scene/camera.hpp"
#include "renderers/scene/mesh.hpp"
#include "renderers/scene/phase_scene.hpp"
#include "renderers/scene/render.hpp"
#include "renderers/scene/rig_scene.hpp"

namespace magpend::scene {
namespace {

// Every triangle's winding normal points away from `inside`, and vertex normals are unit.
void ExpectOutward(const Mesh& m, const Vec3& inside, const std::string& what) {
  ASSERT_EQ(m.positions.size(), m.normals.size()) << what;
  ASSERT_EQ(m.indices.size() % 3, 0u) << what;
  for (const Vec3& n : m.normals) ASSERT_NEAR(n.norm(), 1.0, 1e-9) << what;
  int degenerate = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Vec3& a = m.positions[m.indices[t]];
    const Vec3& b = m.positions[m.indices[t + 1]];
    const Vec3& c = m.positions[m.indices[t + 2]];
    const Vec3 n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) {
      ++degenerate;  // sphere poles
      continue;
    }
    ASSERT_GT(n.dot((a + b + c) / 3.0 - inside), 0.0) << what << " triangle " << t / 3;
  }
  EXPECT_LT(degenerate, static_cast<int>(m.indices.size() / 3 / 4)) << what;
}

TEST(Mesh, SolidsAreWoundCounterClockwiseSeenFromOutside) {
  ExpectOutward(Box({1, 2, 3}, {0.5, 1, 2}), {1, 2, 3}, "box");
  ExpectOutward(Sphere({0, 0, 1}, 0.3), {0, 0, 1}, "sphere");
  // A cylinder's side faces away from its axis: check against the nearest axis point.
  const Mesh cyl = Cylinder({0, 0, 0}, {1, 1, 0}, 0.1, false);
  for (std::size_t t = 0; t < cyl.indices.size(); t += 3) {
    const Vec3& a = cyl.positions[cyl.indices[t]];
    const Vec3& b = cyl.positions[cyl.indices[t + 1]];
    const Vec3& c = cyl.positions[cyl.indices[t + 2]];
    const Vec3 g = (a + b + c) / 3.0, w = Vec3(1, 1, 0).normalized();
    ASSERT_GT((b - a).cross(c - a).dot(g - g.dot(w) * w), 0.0);
  }
}

TEST(Mesh, PerpendicularFrameIsOrthonormalAndRightHanded) {
  for (const Vec3& axis : {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0.3, -2, 0.5)}) {
    const auto [u, v] = PerpendicularFrame(axis);
    EXPECT_NEAR(u.norm(), 1.0, 1e-12);
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_NEAR(u.dot(v), 0.0, 1e-12);
    EXPECT_NEAR(u.cross(v).dot(axis.normalized()), 1.0, 1e-12);
  }
}

TEST(Camera, TheTargetProjectsToTheImageCentreAndFittingKeepsEverythingInView) {
  const Scene s = BuildRigScene(RigGeometry{}, {.theta_rad = 1.2});
  for (double az : {-25.0, 0.0, 60.0}) {
    const Camera cam = FitCamera(s, {.azimuth_deg = az, .elevation_deg = 20}, 1.5);
    const Vec3 c = Project(cam, cam.target, 300, 200);
    EXPECT_NEAR(c.x(), 150.0, 1e-9);
    EXPECT_NEAR(c.y(), 100.0, 1e-9);
    for (const SceneObject& o : s.objects) {
      for (const Vec3& p : o.mesh.positions) {
        const Vec3 q = Project(cam, p, 300, 200);
        ASSERT_GE(q.x(), 0.0);
        ASSERT_LE(q.x(), 300.0);
        ASSERT_GE(q.y(), 0.0);
        ASSERT_LE(q.y(), 200.0);
        ASSERT_GT(q.z(), 0.0);
        ASSERT_LT(q.z(), 1.0);
      }
    }
  }
}

bool IsMagnetRed(std::uint32_t argb) {
  const int r = (argb >> 16) & 0xFF, g = (argb >> 8) & 0xFF, b = argb & 0xFF;
  return r > 100 && r > 2 * g && r > 2 * b;
}

int RedPixels(const plot::RasterImage& img) {
  int n = 0;
  for (std::uint32_t p : img.pixels) n += IsMagnetRed(p) ? 1 : 0;
  return n;
}

TEST(RigScene, TheMagnetIsDrawnWhereItsGeometryProjects) {
  const RigGeometry g;
  const RenderSettings rs{.width_px = 320, .height_px = 240, .supersample = 2};
  // Frame the bottom of the rig closely, so the magnet covers many pixels.
  Camera cam{.target = {0, 0, -1.1}, .azimuth_deg = -20, .elevation_deg = 10, .distance_m = 2.4};
  for (double theta : {-0.4, 0.0, 0.45}) {
    const plot::RasterImage img = RenderScene(BuildRigScene(g, {.theta_rad = theta}), cam, rs);
    const Vec3 q = Project(cam, MagnetCentre(g, theta), rs.width_px, rs.height_px);
    ASSERT_TRUE(q.allFinite());
    const int x = static_cast<int>(q.x()), y = static_cast<int>(q.y());
    ASSERT_GE(x, 0);
    ASSERT_LT(x, rs.width_px);
    EXPECT_TRUE(IsMagnetRed(img.At(x, y)))
        << "theta " << theta << ": pixel " << std::hex << img.At(x, y);
    // Nothing else in the scene is that red: far from the magnet, no red pixel.
    const Vec3 far = Project(cam, MagnetCentre(g, -theta - 0.9), rs.width_px, rs.height_px);
    EXPECT_FALSE(IsMagnetRed(img.At(static_cast<int>(far.x()), static_cast<int>(far.y()))));
  }
}

TEST(RigScene, ChangingThetaChangesTheImageAndTheSameSceneGivesTheSamePixels) {
  const RigGeometry g;
  const Scene a = BuildRigScene(g, {.theta_rad = 0.1});
  const Camera cam = FitCamera(a, {}, 4.0 / 3.0);
  const RenderSettings rs{.width_px = 200, .height_px = 150, .supersample = 2};
  const plot::RasterImage one = RenderScene(a, cam, rs);
  const plot::RasterImage again = RenderScene(a, cam, rs);
  EXPECT_EQ(one.pixels, again.pixels);
  const plot::RasterImage moved = RenderScene(BuildRigScene(g, {.theta_rad = 0.6}), cam, rs);
  int differ = 0;
  for (std::size_t i = 0; i < one.pixels.size(); ++i) differ += one.pixels[i] != moved.pixels[i];
  EXPECT_GT(differ, 100);
  EXPECT_GT(RedPixels(one), 4);
  // The corner is the background.
  EXPECT_EQ(one.At(0, 0) & 0xFFFFFF, plot::ToArgb32(RigStyle{}.background) & 0xFFFFFF);
}

TEST(RigScene, CurrentHintsShowTheSignOfEachCoilCurrent) {
  const plot::Rgba pos = CurrentColor(2.5, 2.5), neg = CurrentColor(-2.5, 2.5),
                   zero = CurrentColor(0.0, 2.5);
  EXPECT_GT(pos.r, pos.b + 0.4);
  EXPECT_GT(neg.b, neg.r + 0.4);
  EXPECT_NEAR(zero.r, zero.b, 0.1);
  const Scene s = BuildRigScene(RigGeometry{}, {.current_1_a = 1.0, .current_2_a = -1.0});
  int rings = 0;
  for (const SceneObject& o : s.objects) {
    if (o.name == "coil 1 current") {
      EXPECT_GT(o.material.color.r, o.material.color.b);
      ++rings;
    }
    if (o.name == "coil 2 current") {
      EXPECT_GT(o.material.color.b, o.material.color.r);
      ++rings;
    }
  }
  EXPECT_EQ(rings, 2);
  // Anchors: coil faces at ℓ + r on ±α.
  const RigGeometry g;
  const RigAnchors an = Anchors(g, 0.0);
  EXPECT_NEAR(an.coil_face[0].norm(), g.ell_m + g.gap_m, 1e-12);
  EXPECT_NEAR(std::atan2(an.coil_face[0].x(), -an.coil_face[0].z()), g.alpha_rad, 1e-12);
  EXPECT_NEAR(std::atan2(an.coil_face[1].x(), -an.coil_face[1].z()), -g.alpha_rad, 1e-12);
}

TEST(PhaseScene, SectionsAreThetaOutwardAndVelocityUp) {
  const Vec3 o = PhasePoint(0.0, 0.0, 0.0, 1.0, 10.0);
  EXPECT_NEAR((o - Vec3(1, 0, 0)).norm(), 0.0, 1e-12);
  const Vec3 th = PhasePoint(std::numbers::pi / 2, 1.0, 0.0, 1.0, 10.0);
  EXPECT_NEAR((th - Vec3(0, 1 + kPhaseSectionHalf, 0)).norm(), 0.0, 1e-12);
  const Vec3 v = PhasePoint(0.0, 0.0, -10.0, 1.0, 10.0);
  EXPECT_NEAR((v - Vec3(1, 0, -kPhaseSectionHalf)).norm(), 0.0, 1e-12);
  PhaseOrbit orbit;
  for (int i = 0; i <= 64; ++i) {
    const double p = 2 * std::numbers::pi * i / 64;
    orbit.phase_rad.push_back(std::fmod(p, 2 * std::numbers::pi));
    orbit.theta_rad.push_back(0.7 * std::cos(p));
    orbit.velocity_rad_per_s.push_back(-4.0 * std::sin(p));
  }
  orbit.strobe = {{0.7, 0.0}};
  PhaseAnchors at;
  const Scene s = BuildPhaseScene({orbit}, {}, &at);
  EXPECT_DOUBLE_EQ(at.theta_extent_rad, 1.0);  // rounded up from 0.7
  EXPECT_DOUBLE_EQ(at.velocity_extent_rad_per_s, 5.0);
  bool has_orbit = false, has_strobe = false;
  for (const SceneObject& ob : s.objects) {
    has_orbit |= ob.name == "orbit 0" && !ob.mesh.empty();
    has_strobe |= ob.name == "strobe 0" && !ob.mesh.empty();
  }
  EXPECT_TRUE(has_orbit);
  EXPECT_TRUE(has_strobe);
}

TEST(Context, AContextThatCannotBeCreatedIsAClearError) {
  EXPECT_THROW(
      {
        try {
          OffscreenContext ctx(0, 10);
        } catch (const SceneError& e) {
          EXPECT_NE(std::string(e.what()).find("positive"), std::string::npos) << e.what();
          throw;
        }
      },
      SceneError);
  EXPECT_THROW(
      {
        try {
          OffscreenContext ctx(1 << 20, 16);
        } catch (const SceneError& e) {
          EXPECT_NE(std::string(e.what()).find("maximum"), std::string::npos) << e.what();
          throw;
        }
      },
      SceneError);
  EXPECT_THROW(RenderScene(Scene{}, Camera{}, {.width_px = 8}), SceneError);
  Camera bad;
  bad.fov_deg = 0.5;
  EXPECT_THROW(RenderScene(Scene{}, bad, {}), SceneError);
  EXPECT_NE(RendererDescription().find("Mesa"), std::string::npos);
}

TEST(Animation, FramesBecomeALoopingAnimatedWebp) {
  std::vector<plot::RasterImage> frames;
  for (int k = 0; k < 3; ++k) {
    plot::RasterImage f{.width = 32, .height = 24, .pixels = {}};
    f.pixels.assign(32 * 24, 0xFF000000u | (static_cast<std::uint32_t>(80 * k) << 16));
    frames.push_back(f);
  }
  const std::string webp = EncodeAnimatedWebp(frames, {.frame_ms = 50});
  ASSERT_GT(webp.size(), 30u);
  EXPECT_EQ(webp.substr(0, 4), "RIFF");
  EXPECT_EQ(webp.substr(8, 4), "WEBP");
  EXPECT_NE(webp.find("ANIM"), std::string::npos);
  std::size_t n = 0;
  for (std::size_t at = webp.find("ANMF"); at != std::string::npos; at = webp.find("ANMF", at + 4))
    ++n;
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(webp, EncodeAnimatedWebp(frames, {.frame_ms = 50}));
  frames[1].width = 16;
  EXPECT_THROW(EncodeAnimatedWebp(frames), SceneError);
  EXPECT_THROW(EncodeAnimatedWebp({}), SceneError);
}

}  // namespace
}  // namespace magpend::scene
