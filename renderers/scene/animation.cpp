#include "renderers/scene/animation.hpp"

#include <webp/encode.h>
#include <webp/mux.h>

#include <memory>
#include <string>

#include "renderers/scene/render.hpp"

namespace magpend::scene {

std::string EncodeAnimatedWebp(const std::vector<plot::RasterImage>& frames,
                               const AnimationOptions& options) {
  if (frames.empty()) throw SceneError("animated WebP: no frames");
  if (options.frame_ms < 10 || options.frame_ms > 10000)
    throw SceneError("animated WebP: frame_ms must be in [10, 10000], got " +
                     std::to_string(options.frame_ms));
  const int w = frames.front().width, h = frames.front().height;
  WebPAnimEncoderOptions eo;
  if (!WebPAnimEncoderOptionsInit(&eo)) throw SceneError("WebPAnimEncoderOptionsInit failed");
  eo.anim_params.loop_count = 0;  // forever
  eo.anim_params.bgcolor = 0xFFFFFFFF;
  std::unique_ptr<WebPAnimEncoder, void (*)(WebPAnimEncoder*)> enc(WebPAnimEncoderNew(w, h, &eo),
                                                                   WebPAnimEncoderDelete);
  if (!enc)
    throw SceneError("WebPAnimEncoderNew failed for " + std::to_string(w) + " x " +
                     std::to_string(h) + " px");
  WebPConfig config;
  if (!WebPConfigInit(&config)) throw SceneError("WebPConfigInit failed");
  config.quality = static_cast<float>(options.quality);
  config.method = 4;
  int timestamp_ms = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const plot::RasterImage& f = frames[k];
    if (f.width != w || f.height != h)
      throw SceneError("animated WebP: frame " + std::to_string(k) + " is " +
                       std::to_string(f.width) + " x " + std::to_string(f.height) +
                       " px, the first is " + std::to_string(w) + " x " + std::to_string(h));
    WebPPicture pic;
    if (!WebPPictureInit(&pic)) throw SceneError("WebPPictureInit failed");
    pic.use_argb = 1;
    pic.width = w;
    pic.height = h;
    if (!WebPPictureAlloc(&pic)) throw SceneError("WebPPictureAlloc failed");
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        pic.argb[static_cast<std::size_t>(y) * pic.argb_stride + x] = f.At(x, y);
    const int ok = WebPAnimEncoderAdd(enc.get(), &pic, timestamp_ms, &config);
    WebPPictureFree(&pic);
    if (!ok)
      throw SceneError("WebPAnimEncoderAdd failed at frame " + std::to_string(k) + ": " +
                       WebPAnimEncoderGetError(enc.get()));
    timestamp_ms += options.frame_ms;
  }
  if (!WebPAnimEncoderAdd(enc.get(), nullptr, timestamp_ms, nullptr))
    throw SceneError(std::string("WebPAnimEncoderAdd (end) failed: ") +
                     WebPAnimEncoderGetError(enc.get()));
  WebPData data;
  WebPDataInit(&data);
  if (!WebPAnimEncoderAssemble(enc.get(), &data))
    throw SceneError(std::string("WebPAnimEncoderAssemble failed: ") +
                     WebPAnimEncoderGetError(enc.get()));
  std::string bytes(reinterpret_cast<const char*>(data.bytes), data.size);
  WebPDataClear(&data);
  return bytes;
}

}  // namespace magpend::scene
