#include "renderers/plot/renderer.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <pango/pangocairo.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace magpend::plot {

namespace {

void Check(cairo_status_t status, const char* call) {
  if (status != CAIRO_STATUS_SUCCESS) {
    std::string msg = call;
    msg.append(": ");
    msg.append(cairo_status_to_string(status));
    throw std::runtime_error(msg);
  }
}

// Unhinted, linearly scaled glyph metrics: what layout measures is what every surface draws.
cairo_font_options_t* TextFontOptions() {
  cairo_font_options_t* o = cairo_font_options_create();
  cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(o, CAIRO_ANTIALIAS_GRAY);
  return o;
}

void ConfigureContext(PangoContext* ctx) {
  cairo_font_options_t* o = TextFontOptions();
  pango_cairo_context_set_font_options(ctx, o);
  cairo_font_options_destroy(o);
  pango_cairo_context_set_resolution(ctx, 72.0);
  pango_context_set_round_glyph_positions(ctx, FALSE);
}

void ConfigureLayout(PangoLayout* layout, const std::string& markup, const std::string& family,
                     const FontSpec& font) {
  if (const std::string why = MarkupProblem(markup); !why.empty()) {
    std::string msg = "malformed Pango markup \"";
    msg.append(markup);
    msg.append("\": ");
    msg.append(why);
    throw std::invalid_argument(msg);
  }
  PangoFontDescription* desc = pango_font_description_new();
  pango_font_description_set_family(desc, family.c_str());
  // A plain (not absolute) size at 72 dpi is points = user units; absolute sizes break the
  // relative scaling of <sub>/<sup> in Pango 1.50.
  pango_font_description_set_size(desc, static_cast<int>(std::lround(font.size_pt * PANGO_SCALE)));
  pango_font_description_set_weight(desc, font.bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
  pango_layout_set_font_description(layout, desc);
  pango_font_description_free(desc);
  pango_layout_set_width(layout,
                         font.wrap_width_pt > 0
                             ? static_cast<int>(std::lround(font.wrap_width_pt * PANGO_SCALE))
                             : -1);
  pango_layout_set_wrap(layout, PANGO_WRAP_WORD_CHAR);
  pango_layout_set_markup(layout, markup.c_str(), -1);
}

// Pango state for measuring without a target surface (thread-local: Pango is not thread-safe).
struct Measurer {
  PangoContext* ctx = nullptr;
  PangoLayout* layout = nullptr;
  Measurer() {
    ctx = pango_font_map_create_context(pango_cairo_font_map_get_default());
    ConfigureContext(ctx);
    layout = pango_layout_new(ctx);
  }
  ~Measurer() {
    g_object_unref(layout);
    g_object_unref(ctx);
  }
};

cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// cairo 1.16 numbers SVG surfaces and images ("surface7", "image12") from process-wide counters,
// so the same figure drawn twice differs. Renumber each kind in order of first appearance: the
// bytes then depend on the figure alone.
std::string RenumberSvgIds(const std::string& svg, std::string_view kWord) {
  std::string out;
  out.reserve(svg.size());
  std::vector<std::pair<std::string, std::string>> seen;  // old digits → new digits
  std::size_t pos = 0;
  while (true) {
    const std::size_t hit = svg.find(kWord, pos);
    if (hit == std::string::npos) break;
    std::size_t end = hit + kWord.size();
    while (end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
    const bool is_id = hit > 0 && (svg[hit - 1] == '"' || svg[hit - 1] == '#');
    out.append(svg, pos, hit + kWord.size() - pos);
    if (is_id && end > hit + kWord.size()) {
      const std::string digits = svg.substr(hit + kWord.size(), end - hit - kWord.size());
      auto it =
          std::find_if(seen.begin(), seen.end(), [&](const auto& p) { return p.first == digits; });
      if (it == seen.end()) {
        seen.emplace_back(digits, std::to_string(seen.size() + 1));
        it = seen.end() - 1;
      }
      out.append(it->second);
    } else {
      out.append(svg, hit + kWord.size(), end - hit - kWord.size());
    }
    pos = end;
  }
  out.append(svg, pos, std::string::npos);
  return out;
}

std::uint32_t Premultiply(std::uint32_t argb) {
  const std::uint32_t a = argb >> 24;
  if (a == 255) return argb;
  auto m = [a](std::uint32_t c) { return (c * a + 127) / 255; };
  return (a << 24) | (m((argb >> 16) & 0xff) << 16) | (m((argb >> 8) & 0xff) << 8) | m(argb & 0xff);
}

std::uint32_t Unpremultiply(std::uint32_t argb) {
  const std::uint32_t a = argb >> 24;
  if (a == 255 || a == 0) return a == 0 ? 0 : argb;
  auto u = [a](std::uint32_t c) { return std::min<std::uint32_t>(255, (c * 255 + a / 2) / a); };
  return (a << 24) | (u((argb >> 16) & 0xff) << 16) | (u((argb >> 8) & 0xff) << 8) | u(argb & 0xff);
}

RasterImage FromImageSurface(cairo_surface_t* s) {
  cairo_surface_flush(s);
  RasterImage img;
  img.width = cairo_image_surface_get_width(s);
  img.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const cairo_format_t fmt = cairo_image_surface_get_format(s);
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
  for (int y = 0; y < img.height; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < img.width; ++x) {
      std::uint32_t p = row[x];
      if (fmt == CAIRO_FORMAT_RGB24) p |= 0xff000000u;
      img.pixels[static_cast<std::size_t>(y) * img.width + x] = Unpremultiply(p);
    }
  }
  return img;
}

}  // namespace

TextExtent MeasureText(const std::string& markup, const std::string& family, const FontSpec& font) {
  thread_local Measurer m;
  ConfigureLayout(m.layout, markup, family, font);
  PangoRectangle logical;
  pango_layout_get_extents(m.layout, nullptr, &logical);
  return TextExtent{static_cast<double>(logical.width) / PANGO_SCALE,
                    static_cast<double>(logical.height) / PANGO_SCALE};
}

struct Renderer::Impl {
  OutputFormat format;
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  std::string bytes;   // SVG/PDF streams write here as they go
  double scale = 1.0;  // device units per point: dpi / 72 for PNG, 1 for SVG/PDF
  bool finished = false;
  // PushTransform's stack: offset and scale of the drawing, composed (text is laid out in device
  // units, so DrawText applies them itself).
  struct Transform {
    double dx_pt = 0.0, dy_pt = 0.0, scale = 1.0;
  };
  std::vector<Transform> transforms{Transform{}};
};

Renderer::Renderer(OutputFormat format, double width_pt, double height_pt, double dpi)
    : impl_(std::make_unique<Impl>()) {
  impl_->format = format;
  switch (format) {
    case OutputFormat::kPng: {
      const double scale = dpi / 72.0;
      const int w = std::max(1, static_cast<int>(std::lround(width_pt * scale)));
      const int h = std::max(1, static_cast<int>(std::lround(height_pt * scale)));
      impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
      break;
    }
    case OutputFormat::kSvg:
      impl_->surface =
          cairo_svg_surface_create_for_stream(AppendToString, &impl_->bytes, width_pt, height_pt);
      cairo_svg_surface_set_document_unit(impl_->surface, CAIRO_SVG_UNIT_PT);
      break;
    case OutputFormat::kPdf:
      impl_->surface =
          cairo_pdf_surface_create_for_stream(AppendToString, &impl_->bytes, width_pt, height_pt);
      // Dates from SOURCE_DATE_EPOCH or fixed: the bytes must not depend on the clock.
      cairo_pdf_surface_set_metadata(impl_->surface, CAIRO_PDF_METADATA_CREATE_DATE,
                                     SourceDate().c_str());
      cairo_pdf_surface_set_metadata(impl_->surface, CAIRO_PDF_METADATA_MOD_DATE,
                                     SourceDate().c_str());
      cairo_pdf_surface_set_metadata(impl_->surface, CAIRO_PDF_METADATA_CREATOR, "magpend");
      break;
  }
  Check(cairo_surface_status(impl_->surface), "cairo_*_surface_create");
  impl_->cr = cairo_create(impl_->surface);
  Check(cairo_status(impl_->cr), "cairo_create");
  // The one points→device conversion: PNG device units are pixels, SVG/PDF are points already.
  if (format == OutputFormat::kPng) impl_->scale = dpi / 72.0;
  cairo_scale(impl_->cr, impl_->scale, impl_->scale);
}

Renderer::~Renderer() {
  if (impl_->cr != nullptr) cairo_destroy(impl_->cr);
  if (impl_->surface != nullptr) cairo_surface_destroy(impl_->surface);
}

namespace {

void SetColor(cairo_t* cr, const Rgba& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void SetStroke(cairo_t* cr, const StrokeStyle& s) {
  SetColor(cr, s.color);
  cairo_set_line_width(cr, s.width_pt);
  cairo_set_line_cap(cr, s.round_caps ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, s.round_caps ? CAIRO_LINE_JOIN_ROUND : CAIRO_LINE_JOIN_MITER);
  const double w = std::max(s.width_pt, 0.5);
  switch (s.dash) {
    case Dash::kSolid:
      cairo_set_dash(cr, nullptr, 0, 0);
      break;
    case Dash::kDashed: {
      const double d[] = {3.7 * w, 1.6 * w};
      cairo_set_dash(cr, d, 2, 0);
      break;
    }
    case Dash::kDotted: {
      const double d[] = {1.0 * w, 1.65 * w};
      cairo_set_dash(cr, d, 2, 0);
      break;
    }
    case Dash::kDashDot: {
      const double d[] = {6.4 * w, 1.6 * w, 1.0 * w, 1.6 * w};
      cairo_set_dash(cr, d, 4, 0);
      break;
    }
  }
}

bool Finite(const Point& p) { return std::isfinite(p.x_pt) && std::isfinite(p.y_pt); }

}  // namespace

void Renderer::Clear(const Rgba& color) {
  cairo_save(impl_->cr);
  cairo_reset_clip(impl_->cr);
  SetColor(impl_->cr, color);
  cairo_set_operator(impl_->cr, CAIRO_OPERATOR_SOURCE);
  cairo_paint(impl_->cr);
  cairo_restore(impl_->cr);
}

void Renderer::FillRect(const Rect& r, const Rgba& color) {
  cairo_t* cr = impl_->cr;
  cairo_rectangle(cr, r.x_pt, r.y_pt, r.width_pt, r.height_pt);
  SetColor(cr, color);
  cairo_fill(cr);
}

void Renderer::StrokeRect(const Rect& r, const StrokeStyle& style) {
  cairo_t* cr = impl_->cr;
  cairo_rectangle(cr, r.x_pt, r.y_pt, r.width_pt, r.height_pt);
  SetStroke(cr, style);
  cairo_stroke(cr);
}

void Renderer::Polyline(const std::vector<Point>& points, const StrokeStyle& style) {
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  bool open = false;
  Point last{};
  constexpr double kMinStep2 = 0.02 * 0.02;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    if (!Finite(p)) {
      open = false;
      continue;
    }
    if (!open) {
      cairo_move_to(cr, p.x_pt, p.y_pt);
      last = p;
      open = true;
      continue;
    }
    const double dx = p.x_pt - last.x_pt, dy = p.y_pt - last.y_pt;
    const bool is_end = i + 1 == points.size() || !Finite(points[i + 1]);
    if (dx * dx + dy * dy < kMinStep2 && !is_end) continue;
    cairo_line_to(cr, p.x_pt, p.y_pt);
    last = p;
  }
  SetStroke(cr, style);
  cairo_stroke(cr);
}

void Renderer::Segments(const std::vector<Point>& e, const StrokeStyle& style) {
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  for (std::size_t i = 0; i + 1 < e.size(); i += 2) {
    if (!Finite(e[i]) || !Finite(e[i + 1])) continue;
    cairo_move_to(cr, e[i].x_pt, e[i].y_pt);
    cairo_line_to(cr, e[i + 1].x_pt, e[i + 1].y_pt);
  }
  SetStroke(cr, style);
  cairo_stroke(cr);
}

void Renderer::FillPolygon(const std::vector<Point>& points, const Rgba& color) {
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  bool first = true;
  for (const Point& p : points) {
    if (!Finite(p)) continue;
    if (first) {
      cairo_move_to(cr, p.x_pt, p.y_pt);
      first = false;
    } else {
      cairo_line_to(cr, p.x_pt, p.y_pt);
    }
  }
  cairo_close_path(cr);
  SetColor(cr, color);
  cairo_fill(cr);
}

void Renderer::Markers(const std::vector<Point>& centres, MarkerShape shape, double size_pt,
                       const Rgba& color, double stroke_pt) {
  if (shape == MarkerShape::kNone) return;
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  const double r = size_pt / 2.0;
  SetColor(cr, color);
  const bool stroked = shape == MarkerShape::kCross || shape == MarkerShape::kPlus;
  if (stroked) {
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_line_width(cr, stroke_pt);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  }
  // One path of 10⁶ overlapping sub-paths makes Cairo's scan conversion superlinear; opaque markers
  // give the same pixels when painted in batches, so flush the path every kBatch markers.
  constexpr std::size_t kBatch = 256;
  const bool batch = color.a >= 1.0;
  std::size_t pending = 0;
  auto flush = [&] {
    if (stroked)
      cairo_stroke(cr);
    else
      cairo_fill(cr);
    pending = 0;
  };
  for (const Point& c : centres) {
    if (!Finite(c)) continue;
    if (batch && pending == kBatch) flush();
    ++pending;
    const double x = c.x_pt, y = c.y_pt;
    switch (shape) {
      case MarkerShape::kCircle:
        cairo_new_sub_path(cr);
        cairo_arc(cr, x, y, r, 0.0, 2.0 * std::numbers::pi);
        break;
      case MarkerShape::kSquare: {
        const double h = r * 0.886;  // same area as the circle
        cairo_rectangle(cr, x - h, y - h, 2 * h, 2 * h);
        break;
      }
      case MarkerShape::kTriangle: {
        const double h = r * 1.15;
        cairo_move_to(cr, x, y - h);
        cairo_line_to(cr, x + h * 0.866, y + h * 0.5);
        cairo_line_to(cr, x - h * 0.866, y + h * 0.5);
        cairo_close_path(cr);
        break;
      }
      case MarkerShape::kDiamond:
        cairo_move_to(cr, x, y - r * 1.2);
        cairo_line_to(cr, x + r * 0.85, y);
        cairo_line_to(cr, x, y + r * 1.2);
        cairo_line_to(cr, x - r * 0.85, y);
        cairo_close_path(cr);
        break;
      case MarkerShape::kCross: {
        const double h = r * 0.7071;
        cairo_move_to(cr, x - h, y - h);
        cairo_line_to(cr, x + h, y + h);
        cairo_move_to(cr, x - h, y + h);
        cairo_line_to(cr, x + h, y - h);
        break;
      }
      case MarkerShape::kPlus:
        cairo_move_to(cr, x - r, y);
        cairo_line_to(cr, x + r, y);
        cairo_move_to(cr, x, y - r);
        cairo_line_to(cr, x, y + r);
        break;
      case MarkerShape::kNone:
        break;
    }
  }
  flush();
}

OutputFormat Renderer::format() const { return impl_->format; }

void Renderer::Image(const std::vector<std::uint32_t>& argb, int w, int h, const Rect& dest,
                     bool smooth) {
  assert(static_cast<std::size_t>(w) * h == argb.size());
  if (w <= 0 || h <= 0 || !std::isfinite(dest.x_pt) || !std::isfinite(dest.y_pt) ||
      !std::isfinite(dest.width_pt) || !std::isfinite(dest.height_pt) || dest.width_pt == 0.0 ||
      dest.height_pt == 0.0) {
    return;
  }
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  Check(cairo_surface_status(img), "cairo_image_surface_create");
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int y = 0; y < h; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < w; ++x) row[x] = Premultiply(argb[static_cast<std::size_t>(y) * w + x]);
  }
  cairo_surface_mark_dirty(img);
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_rectangle(cr, dest.x_pt, dest.y_pt, dest.width_pt, dest.height_pt);
  cairo_clip(cr);
  cairo_translate(cr, dest.x_pt, dest.y_pt);
  cairo_scale(cr, dest.width_pt / w, dest.height_pt / h);
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), smooth ? CAIRO_FILTER_GOOD : CAIRO_FILTER_NEAREST);
  cairo_pattern_set_extend(cairo_get_source(cr), CAIRO_EXTEND_PAD);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(img);
}

void Renderer::DrawText(const PlacedText& t, const std::string& family) {
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  // Text is laid out in device units: Pango 1.50 mis-sizes <sub>/<sup> (font_scale) under a
  // scaled Cairo matrix. Unhinted metrics scale linearly, so the measured box still fits.
  const Impl::Transform& tr = impl_->transforms.back();
  const double s = impl_->scale * tr.scale;
  cairo_identity_matrix(cr);
  cairo_translate(cr, impl_->scale * tr.dx_pt, impl_->scale * tr.dy_pt);
  PangoLayout* layout = pango_cairo_create_layout(cr);
  ConfigureContext(pango_layout_get_context(layout));
  pango_layout_context_changed(layout);
  FontSpec font = t.font;
  font.size_pt *= s;
  font.wrap_width_pt *= s;
  ConfigureLayout(layout, t.markup, family, font);
  PangoRectangle logical;
  pango_layout_get_extents(layout, nullptr, &logical);
  const double w = static_cast<double>(logical.width) / PANGO_SCALE;
  const double h = static_cast<double>(logical.height) / PANGO_SCALE;
  const double lx = static_cast<double>(logical.x) / PANGO_SCALE;
  const double ly = static_cast<double>(logical.y) / PANGO_SCALE;
  cairo_translate(cr, s * (t.box.x_pt + t.box.width_pt / 2.0),
                  s * (t.box.y_pt + t.box.height_pt / 2.0));
  if (t.rotation_deg != 0.0) cairo_rotate(cr, -t.rotation_deg * std::numbers::pi / 180.0);
  cairo_move_to(cr, -w / 2.0 - lx, -h / 2.0 - ly);
  SetColor(cr, t.color);
  pango_cairo_update_layout(cr, layout);
  pango_cairo_show_layout(cr, layout);
  g_object_unref(layout);
  cairo_restore(cr);
}

void Renderer::PushClip(const Rect& r) {
  cairo_save(impl_->cr);
  cairo_rectangle(impl_->cr, r.x_pt, r.y_pt, r.width_pt, r.height_pt);
  cairo_clip(impl_->cr);
}

void Renderer::PopClip() { cairo_restore(impl_->cr); }

void Renderer::PushTransform(double dx_pt, double dy_pt, double scale) {
  cairo_save(impl_->cr);
  cairo_translate(impl_->cr, dx_pt, dy_pt);
  cairo_scale(impl_->cr, scale, scale);
  const Impl::Transform& t = impl_->transforms.back();
  impl_->transforms.push_back(
      {t.dx_pt + t.scale * dx_pt, t.dy_pt + t.scale * dy_pt, t.scale * scale});
}

void Renderer::PopTransform() {
  assert(impl_->transforms.size() > 1);
  impl_->transforms.pop_back();
  cairo_restore(impl_->cr);
}

void Renderer::NewPage() {
  if (impl_->format != OutputFormat::kPdf) throw std::logic_error("Renderer::NewPage: PDF only");
  cairo_show_page(impl_->cr);
}

void Renderer::Destination(const std::string& name, double x_pt, double y_pt) {
  if (impl_->format != OutputFormat::kPdf) return;
  char attrs[256];
  std::snprintf(attrs, sizeof attrs, "name='%s' x=%.2f y=%.2f", name.c_str(), x_pt, y_pt);
  cairo_tag_begin(impl_->cr, CAIRO_TAG_DEST, attrs);
  cairo_tag_end(impl_->cr, CAIRO_TAG_DEST);
}

void Renderer::Link(const Rect& rect, const std::string& destination) {
  if (impl_->format != OutputFormat::kPdf) return;
  char attrs[320];
  std::snprintf(attrs, sizeof attrs, "dest='%s' rect=[%.2f %.2f %.2f %.2f]", destination.c_str(),
                rect.x_pt, rect.y_pt, rect.width_pt, rect.height_pt);
  cairo_tag_begin(impl_->cr, CAIRO_TAG_LINK, attrs);
  cairo_tag_end(impl_->cr, CAIRO_TAG_LINK);
}

int Renderer::Outline(int parent, const std::string& title, const std::string& destination,
                      bool open) {
  if (impl_->format != OutputFormat::kPdf) return 0;
  const std::string attrs = "dest='" + destination + "'";
  return cairo_pdf_surface_add_outline(
      impl_->surface, parent, title.c_str(), attrs.c_str(),
      open ? CAIRO_PDF_OUTLINE_FLAG_OPEN : static_cast<cairo_pdf_outline_flags_t>(0));
}

void Renderer::Metadata(const std::string& title, const std::string& author,
                        const std::string& subject, const std::string& keywords) {
  if (impl_->format != OutputFormat::kPdf) return;
  cairo_pdf_surface_set_metadata(impl_->surface, CAIRO_PDF_METADATA_TITLE, title.c_str());
  cairo_pdf_surface_set_metadata(impl_->surface, CAIRO_PDF_METADATA_AUTHOR, author.c_str());
  cairo_pdf_surface_set_metadata(impl_->surface, CAIRO_PDF_METADATA_SUBJECT, subject.c_str());
  cairo_pdf_surface_set_metadata(impl_->surface, CAIRO_PDF_METADATA_KEYWORDS, keywords.c_str());
}

std::string SourceDate() {
  const char* env = std::getenv("SOURCE_DATE_EPOCH");
  if (env != nullptr && *env != '\0') {
    char* end = nullptr;
    const long long t = std::strtoll(env, &end, 10);
    if (end != nullptr && *end == '\0' && t >= 0) {
      const std::time_t tt = static_cast<std::time_t>(t);
      std::tm tm{};
      gmtime_r(&tt, &tm);
      char buf[32];
      std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
      return buf;
    }
  }
  return "2026-01-01T00:00:00Z";
}

std::string LibraryVersions() {
  return std::string("Cairo ") + cairo_version_string() + ", Pango " + pango_version_string();
}

std::string Renderer::Finish() {
  assert(!impl_->finished);
  impl_->finished = true;
  Check(cairo_status(impl_->cr), "drawing");
  if (impl_->format == OutputFormat::kPng) {
    cairo_surface_flush(impl_->surface);
    std::string out;
    Check(cairo_surface_write_to_png_stream(impl_->surface, AppendToString, &out),
          "cairo_surface_write_to_png_stream");
    return out;
  }
  cairo_destroy(impl_->cr);
  impl_->cr = nullptr;
  cairo_surface_finish(impl_->surface);
  Check(cairo_surface_status(impl_->surface), "cairo_surface_finish");
  if (impl_->format == OutputFormat::kSvg) {
    std::string svg = RenumberSvgIds(impl_->bytes, "surface");
    svg = RenumberSvgIds(svg, "image");
    return RenumberSvgIds(svg, "pattern");
  }
  return std::move(impl_->bytes);
}

RasterImage Renderer::Pixels() {
  if (impl_->format != OutputFormat::kPng) throw std::logic_error("Renderer::Pixels: PNG only");
  return FromImageSurface(impl_->surface);
}

namespace {
struct PngReader {
  const std::string* bytes;
  std::size_t pos = 0;
};
cairo_status_t ReadFromString(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<PngReader*>(closure);
  if (r->pos + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::copy_n(r->bytes->data() + r->pos, length, reinterpret_cast<char*>(data));
  r->pos += length;
  return CAIRO_STATUS_SUCCESS;
}
RasterImage TakeSurface(cairo_surface_t* s, const std::string& what) {
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    std::string msg = "cannot read PNG ";
    msg.append(what);
    msg.append(": ");
    msg.append(cairo_status_to_string(cairo_surface_status(s)));
    cairo_surface_destroy(s);
    throw std::runtime_error(msg);
  }
  RasterImage img = FromImageSurface(s);
  cairo_surface_destroy(s);
  return img;
}
}  // namespace

RasterImage ReadPng(const std::string& path) {
  return TakeSurface(cairo_image_surface_create_from_png(path.c_str()), path);
}

RasterImage DecodePng(const std::string& bytes) {
  PngReader reader{&bytes};
  return TakeSurface(cairo_image_surface_create_from_png_stream(ReadFromString, &reader),
                     "(in memory)");
}

std::string EncodePng(const RasterImage& image) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw std::runtime_error("cannot encode PNG: no image surface");
  }
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint32_t p = image.At(x, y);
      const std::uint32_t a = p >> 24;
      auto premultiply = [a](std::uint32_t c) { return (c * a + 127) / 255; };
      row[x] = (a << 24) | (premultiply((p >> 16) & 0xff) << 16) |
               (premultiply((p >> 8) & 0xff) << 8) | premultiply(p & 0xff);
    }
  }
  cairo_surface_mark_dirty(s);
  std::string out;
  const cairo_status_t status = cairo_surface_write_to_png_stream(s, AppendToString, &out);
  cairo_surface_destroy(s);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot encode PNG: ") + cairo_status_to_string(status));
  return out;
}

}  // namespace magpend::plot
