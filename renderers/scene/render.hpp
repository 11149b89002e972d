// render.hpp: draws a Scene off-screen with OSMesa (Mesa's software OpenGL; no display, no GPU).
//
// `OffscreenContext` owns one OSMesa context and its RGBA colour buffer (24-bit depth), made
// current on the calling thread for its lifetime. `RenderScene` draws with fixed-function OpenGL:
// smooth shading, a key and a fill light in eye space, two-sided lighting, opaque objects first,
// then translucent ones with depth writes off, and antialiases by supersampling (drawn at
// `supersample`× the size and box-filtered down). The result is a plot::RasterImage, so a
// scene becomes a panel of a 2-D figure and goes out through the same writers (PNG, SVG, PDF).
// Same scene in, same pixels out (the software rasteriser is deterministic).
//
//   scene::RenderSettings rs{.width_px = 800, .height_px = 600};
//   plot::RasterImage img = scene::RenderScene(scene, camera, rs);
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "renderers/plot/renderer.hpp"
#include "renderers/scene/camera.hpp"
#include "renderers/scene/mesh.hpp"

namespace magpend::scene {

// Thrown when a context cannot be created or a GL call fails; the message names the call.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OffscreenContext {
 public:
  // Creates and makes current a width × height RGBA context. Throws SceneError (non-positive
  // size, larger than the implementation's maximum, or OSMesa refusing the context).
  OffscreenContext(int width_px, int height_px);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  // The colour buffer, RGBA bytes, row 0 at the top (after glFinish).
  [[nodiscard]] const std::vector<std::uint8_t>& Pixels();
  // "Mesa 22.3.6 (llvmpipe …)": GL_VERSION and GL_RENDERER, for provenance.
  [[nodiscard]] std::string Describe() const;

 private:
  void* context_ = nullptr;  // OSMesaContext
  int width_, height_;
  std::vector<std::uint8_t> buffer_;
};

struct RenderSettings {
  int width_px = 800;   // output width, [16, 8192]
  int height_px = 600;  // output height, [16, 8192]
  int supersample = 3;  // drawn at this multiple and averaged down, [1, 4]
  bool IsValid(std::string* why) const;
};

// Throws SceneError (invalid settings, context failure, GL error).
plot::RasterImage RenderScene(const Scene& scene, const Camera& camera,
                              const RenderSettings& settings);

// The GL version and renderer of a context created here, e.g. for result.json provenance.
std::string RendererDescription();

}  // namespace magpend::scene
