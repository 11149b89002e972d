// animation.hpp: frames → an animated WebP (libwebp's WebPAnimEncoder), for the HTML report.
//
// Animated WebP plays in every current browser, keeps full colour (GIF's 256-colour palette
// bands the shading of a 3-D scene) and is encoded by a Debian-packaged library (libwebp-dev);
// lossy at `quality`, looping forever. Same frames in, same bytes out.
//
//   std::string webp = scene::EncodeAnimatedWebp(frames, {.frame_ms = 40});
//   io::WriteFileAtomically(dir / "fig10_anim.webp", webp);
#pragma once

#include <string>
#include <vector>

#include "renderers/plot/renderer.hpp"

namespace magpend::scene {

struct AnimationOptions {
  int frame_ms = 40;    // display time of each frame, ms, [10, 10000]
  double quality = 80;  // lossy quality, [0, 100]
};

// All frames must share one size. Throws SceneError (no frames, size mismatch, encoder failure).
std::string EncodeAnimatedWebp(const std::vector<plot::RasterImage>& frames,
                               const AnimationOptions& options = {});

}  // namespace magpend::scene
