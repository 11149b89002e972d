#include "renderers/scene/render.hpp"

#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace magpend::scene {

namespace {

std::string Hex(unsigned v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", v);
  return buf;
}

void CheckGl(const char* what) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw SceneError(std::string("OpenGL error ") + Hex(e) + " after " + what);
}

std::uint8_t Byte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

void SetLights() {
  // In eye space (modelview = identity): a key light from upper left front, a weaker fill from
  // the right, and a soft ambient so shadowed sides keep their colour.
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const GLfloat key_pos[] = {-0.45f, 0.65f, 0.6f, 0.0f};
  const GLfloat key_diffuse[] = {0.78f, 0.78f, 0.76f, 1.0f};
  const GLfloat key_specular[] = {0.9f, 0.9f, 0.9f, 1.0f};
  const GLfloat fill_pos[] = {0.7f, 0.1f, 0.5f, 0.0f};
  const GLfloat fill_diffuse[] = {0.32f, 0.33f, 0.36f, 1.0f};
  const GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};
  const GLfloat ambient[] = {0.30f, 0.30f, 0.31f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, key_pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key_diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, key_specular);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_pos);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_diffuse);
  glLightfv(GL_LIGHT1, GL_SPECULAR, none);
  glLightfv(GL_LIGHT1, GL_AMBIENT, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
}

void DrawObject(const SceneObject& o) {
  const Mesh& m = o.mesh;
  if (m.empty()) return;
  const Material& mat = o.material;
  if (mat.lit) {
    glEnable(GL_LIGHTING);
    const auto s = static_cast<GLfloat>(mat.specular);
    const GLfloat spec[] = {s, s, s, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, static_cast<GLfloat>(mat.shininess));
  } else {
    glDisable(GL_LIGHTING);
  }
  glColor4d(mat.color.r, mat.color.g, mat.color.b, mat.color.a);
  std::vector<GLfloat> colors;
  if (m.colors.size() == m.positions.size()) {
    colors.reserve(4 * m.colors.size());
    for (const plot::Rgba& c : m.colors) {
      colors.insert(colors.end(),
                    {static_cast<GLfloat>(c.r), static_cast<GLfloat>(c.g),
                     static_cast<GLfloat>(c.b), static_cast<GLfloat>(c.a * mat.color.a)});
    }
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, colors.data());
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_DOUBLE, sizeof(Vec3), m.positions.data());
  glNormalPointer(GL_DOUBLE, sizeof(Vec3), m.normals.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT,
                 m.indices.data());
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  CheckGl(("drawing '" + o.name + "'").c_str());
}

}  // namespace

OffscreenContext::OffscreenContext(int width_px, int height_px)
    : width_(width_px), height_(height_px) {
  if (width_px <= 0 || height_px <= 0) {
    throw SceneError("OSMesa context: size must be positive, got " + std::to_string(width_px) +
                     " x " + std::to_string(height_px) + " px");
  }
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (ctx == nullptr) {
    throw SceneError(
        "OSMesaCreateContextExt(OSMESA_RGBA, depth 24) returned no context: Mesa's off-screen "
        "renderer is unavailable (install libosmesa6; check that MESA_* / GALLIUM_DRIVER "
        "environment variables name a software driver)");
  }
  context_ = ctx;
  GLint max_w = 0, max_h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  if ((max_w > 0 && width_px > max_w) || (max_h > 0 && height_px > max_h)) {
    OSMesaDestroyContext(ctx);
    throw SceneError("OSMesa context: " + std::to_string(width_px) + " x " +
                     std::to_string(height_px) + " px exceeds this renderer's maximum " +
                     std::to_string(max_w) + " x " + std::to_string(max_h) + " px");
  }
  buffer_.assign(static_cast<std::size_t>(width_px) * height_px * 4, 0);
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width_px, height_px)) {
    OSMesaDestroyContext(ctx);
    throw SceneError("OSMesaMakeCurrent failed for a " + std::to_string(width_px) + " x " +
                     std::to_string(height_px) + " px RGBA buffer");
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 at the top, like every image in magpend
}

OffscreenContext::~OffscreenContext() {
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

const std::vector<std::uint8_t>& OffscreenContext::Pixels() {
  glFinish();
  return buffer_;
}

std::string OffscreenContext::Describe() const {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(version != nullptr ? version : "?") + " (" +
         (renderer != nullptr ? renderer : "?") + ")";
}

bool RenderSettings::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (width_px < 16 || width_px > 8192)
    return fail("width_px must be in [16, 8192], got " + std::to_string(width_px));
  if (height_px < 16 || height_px > 8192)
    return fail("height_px must be in [16, 8192], got " + std::to_string(height_px));
  if (supersample < 1 || supersample > 4)
    return fail("supersample must be in [1, 4], got " + std::to_string(supersample));
  return true;
}

plot::RasterImage RenderScene(const Scene& scene, const Camera& camera,
                              const RenderSettings& settings) {
  std::string why;
  if (!settings.IsValid(&why)) throw SceneError("scene render settings: " + why);
  if (!camera.IsValid(&why)) throw SceneError("camera: " + why);
  const int s = settings.supersample;
  const int w = settings.width_px * s, h = settings.height_px * s;
  OffscreenContext ctx(w, h);

  glViewport(0, 0, w, h);
  const plot::Rgba& bg = scene.background;
  glClearColor(static_cast<GLfloat>(bg.r), static_cast<GLfloat>(bg.g), static_cast<GLfloat>(bg.b),
               1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  SetLights();

  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d proj = camera.Projection(static_cast<double>(w) / h);
  glLoadMatrixd(proj.data());  // Eigen is column-major, as OpenGL expects
  glMatrixMode(GL_MODELVIEW);
  const Eigen::Matrix4d view = camera.View();
  glLoadMatrixd(view.data());
  CheckGl("setting up the view");

  for (const SceneObject& o : scene.objects)
    if (o.material.color.a >= 1.0) DrawObject(o);
  glDepthMask(GL_FALSE);
  for (const SceneObject& o : scene.objects)
    if (o.material.color.a < 1.0) DrawObject(o);
  glDepthMask(GL_TRUE);

  // Box filter s × s → 1, into straight-alpha ARGB32 (opaque: the background is cleared opaque).
  const std::vector<std::uint8_t>& px = ctx.Pixels();
  plot::RasterImage img;
  img.width = settings.width_px;
  img.height = settings.height_px;
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
  const double norm = 1.0 / (255.0 * s * s);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      double acc[3] = {0, 0, 0};
      for (int dy = 0; dy < s; ++dy) {
        const std::uint8_t* row =
            px.data() +
            (static_cast<std::size_t>(y * s + dy) * w + static_cast<std::size_t>(x * s)) * 4;
        for (int dx = 0; dx < s; ++dx)
          for (int c = 0; c < 3; ++c) acc[c] += row[4 * dx + c];
      }
      img.pixels[static_cast<std::size_t>(y) * img.width + x] =
          0xFF000000u | (std::uint32_t{Byte(acc[0] * norm)} << 16) |
          (std::uint32_t{Byte(acc[1] * norm)} << 8) | std::uint32_t{Byte(acc[2] * norm)};
    }
  }
  return img;
}

std::string RendererDescription() {
  OffscreenContext ctx(16, 16);
  return ctx.Describe();
}

}  // namespace magpend::scene
