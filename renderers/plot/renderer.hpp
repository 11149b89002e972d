// renderer.hpp: the drawing primitives, the only part of the plot layer that talks to Cairo/Pango.
//
// matplotlib's RendererBase: artists are turned into these few calls (polylines, polygons,
// markers, segments, images, text), all in figure points with y downwards. The Renderer owns the
// Cairo surface; PNG, SVG and PDF differ only in the surface it creates, and the points→pixels
// scale (dpi / 72, PNG only) is applied here and nowhere else. `Finish()` returns the file's bytes,
// which are deterministic (fixed PDF metadata, no clocks).
//
//   plot::Renderer r(plot::OutputFormat::kPng, 200, 100, /*dpi=*/144);
//   r.Polyline({{10, 50}, {190, 50}}, {.color = plot::colors::kBlack, .width_pt = 1});
//   std::string png = r.Finish();
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "renderers/plot/layout.hpp"
#include "renderers/plot/markup.hpp"

namespace magpend::plot {

enum class OutputFormat { kPng, kSvg, kPdf };

struct StrokeStyle {
  Rgba color = colors::kBlack;  // stroke colour
  double width_pt = 1.0;        // stroke width, pt
  Dash dash = Dash::kSolid;     // dash pattern, lengths scale with width
  bool round_caps = false;      // round caps and joins (else butt caps, miter joins)
};

// A raster in memory: ARGB32 (0xAARRGGBB, straight alpha), row 0 at the top.
struct RasterImage {
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels{};  // width * height
  std::uint32_t At(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

class Renderer {
 public:
  Renderer(OutputFormat format, double width_pt, double height_pt, double dpi);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Paints the whole surface (also the partial last pixel row/column of a PNG).
  void Clear(const Rgba& color);
  void FillRect(const Rect& rect, const Rgba& color);
  void StrokeRect(const Rect& rect, const StrokeStyle& style);
  // One path; a point with a NaN coordinate breaks it. Points closer than 0.02 pt to the last
  // kept one are dropped (invisible at any print resolution, and it keeps 10⁶-point lines fast).
  void Polyline(const std::vector<Point>& points, const StrokeStyle& style);
  // Independent segments (a0,a1), (b0,b1)…: ticks, grid lines, stems. One path.
  void Segments(const std::vector<Point>& endpoints, const StrokeStyle& style);
  void FillPolygon(const std::vector<Point>& points, const Rgba& color);
  // Markers of one shape and size centred at `centres` (NaN centres skipped). One path.
  void Markers(const std::vector<Point>& centres, MarkerShape shape, double size_pt,
               const Rgba& color, double stroke_pt);
  // Paints an image of w × h straight-alpha ARGB32 pixels (row 0 on top) scaled into `dest`,
  // nearest-neighbour (cells of a heatmap) or smoothly filtered (pictures).
  void Image(const std::vector<std::uint32_t>& argb, int w, int h, const Rect& dest,
             bool smooth = false);
  void DrawText(const PlacedText& text, const std::string& family);
  // Clip to a rectangle until PopClip.
  void PushClip(const Rect& rect);
  void PopClip();
  // Until PopTransform, everything drawn is scaled by `scale` and moved by (dx, dy) points:
  // a figure placed on a page of a document.
  void PushTransform(double dx_pt, double dy_pt, double scale);
  void PopTransform();
  // PDF: ends the page; the next drawing is on a new page of the same size.
  void NewPage();

  // PDF navigation and metadata; no effect on PNG and SVG. Names are [A-Za-z0-9_.-]+.
  // A named destination at (x, y) points of the current page (a link's or a bookmark's target).
  void Destination(const std::string& name, double x_pt, double y_pt);
  // A link over `rect` of the current page to a named destination.
  void Link(const Rect& rect, const std::string& destination);
  // An outline entry (bookmark) under `parent` (0: the top level) going to a destination,
  // shown open or closed; returns its id, the parent of entries below it.
  int Outline(int parent, const std::string& title, const std::string& destination, bool open);
  // The document's title, author, subject and keywords (comma-separated).
  void Metadata(const std::string& title, const std::string& author, const std::string& subject,
                const std::string& keywords);

  [[nodiscard]] OutputFormat format() const;

  // Ends the drawing and returns the bytes of the PNG/SVG/PDF file. Call once.
  std::string Finish();
  // PNG only: the pixels of the surface (call instead of, or before, Finish).
  RasterImage Pixels();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The date written into files, ISO 8601 in UTC: SOURCE_DATE_EPOCH (seconds since 1970) when set
// to a number, else a fixed date, so that the bytes never depend on the clock.
std::string SourceDate();

// "Cairo 1.16.0, Pango 1.50.12": the libraries that draw every figure, for provenance.
std::string LibraryVersions();

// MarkupProblem (whether a label is valid Pango markup) is in markup.hpp.

// Reads a PNG file (e.g. one written by pdftoppm). Throws std::runtime_error.
RasterImage ReadPng(const std::string& path);
// Decodes PNG bytes. Throws std::runtime_error.
RasterImage DecodePng(const std::string& bytes);
// Encodes an image (unpremultiplied ARGB, as ReadPng returns) as PNG bytes. Throws
// std::runtime_error.
std::string EncodePng(const RasterImage& image);

}  // namespace magpend::plot
