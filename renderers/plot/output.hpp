// output.hpp: draw a Figure (layout + artists → Renderer) and write it as PNG, SVG or PDF.
//
// The format follows the file extension. Files are written atomically: the bytes go to
// `<path>.tmp-<pid>` beside the target, which is then renamed over it, so a reader never sees a
// half-written figure. Same Figure in, same bytes out.
//
//   plot::Save(fig, "build/out/fig04d/fig04d.pdf");
//   std::string svg = plot::RenderToBytes(fig, plot::OutputFormat::kSvg);
//   plot::RasterImage img = plot::RenderToRaster(fig, {.draw_text = false});
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "renderers/plot/figure.hpp"
#include "renderers/plot/renderer.hpp"

namespace magpend::plot {

// Thrown for an invalid figure, an unknown extension or a failed write; the message says which.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RenderOptions {
  bool draw_text = true;   // false: skip every glyph (layout unchanged), for pixel comparisons
  bool clear_page = true;  // false: paint only the figure's rectangle (a figure in a document)
};

// The format of ".png", ".svg", ".pdf" (case-insensitive). Throws PlotError otherwise.
OutputFormat FormatFromExtension(const std::filesystem::path& path);

// PNG bytes with their resolution: a pHYs chunk of `dpi` (in pixels per metre, as PNG stores it)
// right after IHDR, replacing one that is there. Throws PlotError for bytes that are not a PNG.
std::string WithPngDpi(const std::string& png, double dpi);

// PNG bytes carry the figure's dpi (WithPngDpi).
std::string RenderToBytes(const Figure& fig, OutputFormat format,
                          const RenderOptions& options = {});
RasterImage RenderToRaster(const Figure& fig, const RenderOptions& options = {});
// Creates parent directories. Throws PlotError.
void Save(const Figure& fig, const std::filesystem::path& path, const RenderOptions& options = {});

// Draws an already laid-out figure onto a renderer (the artists → primitives step).
void DrawFigure(const Figure& fig, const FigureLayout& layout, Renderer& renderer,
                const RenderOptions& options = {});

}  // namespace magpend::plot
