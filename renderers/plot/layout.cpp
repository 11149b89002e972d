#include "renderers/plot/layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>

namespace magpend::plot {

bool Rect::Intersects(const Rect& o) const {
  return x_pt < o.right() && o.x_pt < right() && y_pt < o.bottom() && o.y_pt < bottom();
}

bool Rect::Contains(const Rect& o) const {
  constexpr double kEps = 1e-6;
  return o.x_pt >= x_pt - kEps && o.right() <= right() + kEps && o.y_pt >= y_pt - kEps &&
         o.bottom() <= bottom() + kEps;
}

Rect AnchorBox(Point anchor, TextExtent e, HAlign h, VAlign v) {
  Rect r{anchor.x_pt, anchor.y_pt, e.width_pt, e.height_pt};
  if (h == HAlign::kCenter) r.x_pt -= e.width_pt / 2.0;
  if (h == HAlign::kRight) r.x_pt -= e.width_pt;
  if (v == VAlign::kCenter) r.y_pt -= e.height_pt / 2.0;
  if (v == VAlign::kBottom) r.y_pt -= e.height_pt;
  return r;
}

double AxesLayout::XToFigure(double x) const {
  const double a = ScaleForward(x_scale, x_lo), b = ScaleForward(x_scale, x_hi);
  return plot.x_pt + (ScaleForward(x_scale, x) - a) / (b - a) * plot.width_pt;
}

double AxesLayout::YToFigure(double y) const {
  const double a = ScaleForward(y_scale, y_lo), b = ScaleForward(y_scale, y_hi);
  // The y-flip: data grows upwards, figure points grow downwards.
  return plot.bottom() - (ScaleForward(y_scale, y) - a) / (b - a) * plot.height_pt;
}

Point AxesLayout::ToFigure(double x, double y) const { return Point{XToFigure(x), YToFigure(y)}; }

namespace {

constexpr double kTickMajorPt = 3.5;
constexpr double kTickPadPt = 2.5;   // tick end → tick label
constexpr double kLabelPadPt = 3.0;  // tick labels → axis label

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v, Scale s) {
    const double f = ScaleForward(s, v);
    if (!std::isfinite(f)) return;
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  bool empty() const { return !(hi >= lo); }
};

struct Ranges {
  Range x, y;          // of points (get a margin)
  Range x_img, y_img;  // of images (tight)
};

Ranges DataRanges(const Axes& ax) {
  Ranges r;
  const Scale xs = ax.x.scale, ys = ax.y.scale;
  auto points = [&](const std::vector<double>& x, const std::vector<double>& y) {
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
      if (!std::isfinite(ScaleForward(xs, x[i])) || !std::isfinite(ScaleForward(ys, y[i])))
        continue;
      r.x.Add(x[i], xs);
      r.y.Add(y[i], ys);
    }
  };
  for (const Artist& a : ax.artists()) {
    if (const auto* l = std::get_if<Line>(&a)) points(l->x, l->y);
    if (const auto* s = std::get_if<Scatter>(&a)) points(s->x, s->y);
    if (const auto* s = std::get_if<Stem>(&a)) {
      points(s->x, s->y);
      if (!s->x.empty()) r.y.Add(s->baseline, ys);
    }
    if (const auto* b = std::get_if<FilledBand>(&a)) {
      points(b->x, b->y_low);
      points(b->x, b->y_high);
    }
    if (const auto* im = std::get_if<Image>(&a)) {
      r.x_img.Add(im->x_min, xs);
      r.x_img.Add(im->x_max, xs);
      r.y_img.Add(im->y_min, ys);
      r.y_img.Add(im->y_max, ys);
    }
    if (const auto* h = std::get_if<Heatmap>(&a)) {
      r.x_img.Add(h->x_min, xs);
      r.x_img.Add(h->x_max, xs);
      r.y_img.Add(h->y_min, ys);
      r.y_img.Add(h->y_max, ys);
    }
  }
  return r;
}

// Limits in data units.
std::pair<double, double> Limits(const AxisOptions& o, const Range& data, const Range& image) {
  double lo = 0.0, hi = 1.0;
  bool any = false;
  if (!data.empty()) {
    lo = data.lo;
    hi = data.hi;
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
      const double d = o.scale == Scale::kLog ? 0.5 : (lo == 0.0 ? 0.5 : std::abs(lo) * 0.1);
      lo -= d;
      hi += d;
    } else {
      const double m = o.margin * (hi - lo);
      lo -= m;
      hi += m;
    }
    any = true;
  }
  if (!image.empty()) {
    lo = any ? std::min(lo, image.lo) : image.lo;
    hi = any ? std::max(hi, image.hi) : image.hi;
  }
  if (!std::isnan(o.min)) lo = ScaleForward(o.scale, o.min);
  if (!std::isnan(o.max)) hi = ScaleForward(o.scale, o.max);
  if (!(hi > lo)) {
    if (!std::isnan(o.min) && std::isnan(o.max)) {
      hi = lo + 1.0;
    } else {
      lo = hi - 1.0;
    }
  }
  return {ScaleInverse(o.scale, lo), ScaleInverse(o.scale, hi)};
}

int TargetTicks(double length_pt, double per_tick_pt) {
  return std::clamp(static_cast<int>(std::lround(length_pt / per_tick_pt)) + 1, 3, 10);
}

struct Measured {
  std::vector<TextExtent> extents;
  double max_w = 0.0, max_h = 0.0;
};

Measured MeasureAll(const std::vector<std::string>& labels, const std::string& family,
                    const FontSpec& font) {
  Measured m;
  for (const std::string& s : labels) {
    m.extents.push_back(MeasureText(s, family, font));
    m.max_w = std::max(m.max_w, m.extents.back().width_pt);
    m.max_h = std::max(m.max_h, m.extents.back().height_pt);
  }
  return m;
}

// Smallest stride k such that keeping labels 0, k, 2k… leaves `gap` between neighbours along the
// axis. centre[i]: position of label i; size[i]: its extent along the axis.
std::size_t ThinningStride(const std::vector<double>& centre, const std::vector<double>& size,
                           double gap) {
  const std::size_t n = centre.size();
  for (std::size_t k = 1; k < std::max<std::size_t>(n, 2); ++k) {
    bool ok = true;
    for (std::size_t i = 0; i + k < n && ok; i += k) {
      ok = std::abs(centre[i + k] - centre[i]) >= (size[i] + size[i + k]) / 2.0 + gap;
    }
    if (ok) return k;
  }
  return std::max<std::size_t>(n, 1);
}

const Heatmap* LastHeatmap(const Axes& ax) {
  const Heatmap* h = nullptr;
  for (const Artist& a : ax.artists()) {
    if (const auto* p = std::get_if<Heatmap>(&a)) h = p;
  }
  return h;
}

std::pair<double, double> ColorRange(const Heatmap& h) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : h.values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!std::isnan(h.v_min)) lo = h.v_min;
  if (!std::isnan(h.v_max)) hi = h.v_max;
  if (!(hi >= lo)) lo = 0.0, hi = 1.0;
  if (hi == lo) lo -= 0.5, hi += 0.5;
  return {lo, hi};
}

struct Fonts {
  std::string family;
  FontSpec tick, label, title, panel, legend;
};

void LayoutLegend(const Axes& ax, const Fonts& f, AxesLayout& out) {
  if (ax.legend == LegendLocation::kNone) return;
  const double fs = f.legend.size_pt;
  const double pad = 0.45 * fs, sample_w = 2.2 * fs, sep = 0.5 * fs, row_gap = 0.15 * fs;
  std::vector<std::pair<std::size_t, std::string>> items;
  for (std::size_t i = 0; i < ax.artists().size(); ++i) {
    std::visit(
        [&](const auto& a) {
          if constexpr (requires { a.label; }) {
            using T = std::decay_t<decltype(a)>;
            if (!std::is_same_v<T, Heatmap> && !a.label.empty()) items.emplace_back(i, a.label);
          }
        },
        ax.artists()[i]);
  }
  if (items.empty()) return;
  std::vector<TextExtent> ext;
  double text_w = 0.0, height = pad;
  for (const auto& it : items) {
    ext.push_back(MeasureText(it.second, f.family, f.legend));
    text_w = std::max(text_w, ext.back().width_pt);
    height += ext.back().height_pt + row_gap;
  }
  height += pad - row_gap;
  const double width = pad + sample_w + sep + text_w + pad;
  const double inset = 0.5 * fs;
  Rect box{0, 0, width, height};
  const bool right =
      ax.legend == LegendLocation::kUpperRight || ax.legend == LegendLocation::kLowerRight;
  const bool upper =
      ax.legend == LegendLocation::kUpperRight || ax.legend == LegendLocation::kUpperLeft;
  box.x_pt = right ? out.plot.right() - inset - width : out.plot.x_pt + inset;
  box.y_pt = upper ? out.plot.y_pt + inset : out.plot.bottom() - inset - height;
  out.has_legend = true;
  out.legend = box;
  double y = box.y_pt + pad;
  for (std::size_t k = 0; k < items.size(); ++k) {
    LegendEntry e;
    e.artist = items[k].first;
    e.sample = Rect{box.x_pt + pad, y, sample_w, ext[k].height_pt};
    e.text.markup = items[k].second;
    e.text.font = f.legend;
    e.text.box = Rect{box.x_pt + pad + sample_w + sep, y, ext[k].width_pt, ext[k].height_pt};
    e.text.role = "legend";
    out.legend_entries.push_back(std::move(e));
    y += ext[k].height_pt + row_gap;
  }
}

AxesLayout LayoutAxes(const Figure& fig, const Axes& ax, std::size_t index, const Rect& cell,
                      const Fonts& f) {
  AxesLayout out;
  out.cell = cell;
  out.tick_length_pt = kTickMajorPt;
  out.x_scale = ax.x.scale;
  out.y_scale = ax.y.scale;
  const Ranges ranges = DataRanges(ax);
  std::tie(out.x_lo, out.x_hi) = Limits(ax.x, ranges.x, ranges.x_img);
  std::tie(out.y_lo, out.y_hi) = Limits(ax.y, ranges.y, ranges.y_img);
  const double fs = f.tick.size_pt;

  std::string panel = ax.panel_label;
  if (panel.empty() && fig.options().auto_panel_labels && fig.rows() * fig.cols() >= 2) {
    const char label[4] = {'(', static_cast<char>('a' + index % 26), ')', '\0'};
    panel.assign(label, 3);
  }
  const TextExtent panel_e = panel.empty() ? TextExtent{} : MeasureText(panel, f.family, f.panel);
  const TextExtent title_e =
      ax.title.empty() ? TextExtent{} : MeasureText(ax.title, f.family, f.title);
  const TextExtent xlabel_e =
      ax.x.label.empty() ? TextExtent{} : MeasureText(ax.x.label, f.family, f.label);
  const TextExtent ylabel_e =
      ax.y.label.empty() ? TextExtent{} : MeasureText(ax.y.label, f.family, f.label);

  // Colorbar content does not depend on the plot size except for the tick count.
  const Heatmap* heat = ax.colorbar.show ? LastHeatmap(ax) : nullptr;
  std::string cb_label;
  TextExtent cb_label_e;
  if (heat != nullptr) {
    cb_label = heat->label;
    if (!cb_label.empty()) cb_label_e = MeasureText(cb_label, f.family, f.label);
  }

  Rect plot{cell.x_pt + 6 * fs, cell.y_pt + 2 * fs, cell.width_pt - 8 * fs,
            cell.height_pt - 6 * fs};
  Measured xm, ym, cbm;
  for (int pass = 0; pass < 2; ++pass) {
    out.x_ticks = ComputeTicks(ax.x.scale, out.x_lo, out.x_hi,
                               TargetTicks(std::max(plot.width_pt, 1.0), 5.5 * fs));
    out.y_ticks = ComputeTicks(ax.y.scale, out.y_lo, out.y_hi,
                               TargetTicks(std::max(plot.height_pt, 1.0), 3.2 * fs));
    xm = ax.frame && ax.x.tick_labels ? MeasureAll(out.x_ticks.labels, f.family, f.tick)
                                      : Measured{};
    ym = ax.frame && ax.y.tick_labels ? MeasureAll(out.y_ticks.labels, f.family, f.tick)
                                      : Measured{};
    const double tick_pt = ax.frame ? kTickMajorPt : 0.0;
    double left = tick_pt + (ym.max_w > 0 ? kTickPadPt + ym.max_w : 0.0);
    if (!ax.y.label.empty()) left += kLabelPadPt + ylabel_e.height_pt;
    double bottom = tick_pt + (xm.max_h > 0 ? kTickPadPt + xm.max_h : 0.0);
    if (!ax.x.label.empty()) bottom += kLabelPadPt + xlabel_e.height_pt;
    // Title and panel label sit in a band above the half of the top y tick label that overhangs.
    double band = 0.0;
    if (!ax.title.empty()) band = std::max(band, title_e.height_pt + kLabelPadPt);
    if (!panel.empty()) band = std::max(band, panel_e.height_pt + 0.3 * fs);
    double top = ym.max_h / 2.0 + band;
    double right = 0.3 * fs;
    if (!xm.extents.empty()) {
      left = std::max(left, xm.extents.front().width_pt / 2.0);
      right = std::max(right, xm.extents.back().width_pt / 2.0);
    }
    bottom = std::max(bottom, ym.max_h / 2.0);
    if (heat != nullptr) {
      if (heat->mapping == Heatmap::Mapping::kCategorical) {
        out.colorbar_ticks = TickSet{};
        for (std::size_t c = 0; c < heat->palette.colors.size(); ++c) {
          out.colorbar_ticks.major.push_back(static_cast<double>(c));
          out.colorbar_ticks.labels.push_back(
              c < heat->palette.names.size() ? heat->palette.names[c] : std::to_string(c));
        }
      } else {
        std::tie(out.colorbar_lo, out.colorbar_hi) = ColorRange(*heat);
        out.colorbar_ticks = ComputeTicks(Scale::kLinear, out.colorbar_lo, out.colorbar_hi,
                                          TargetTicks(std::max(plot.height_pt, 1.0), 3.2 * fs));
      }
      cbm = MeasureAll(out.colorbar_ticks.labels, f.family, f.tick);
      double cb = ax.colorbar.gap_mm * kPointsPerMm + ax.colorbar.width_mm * kPointsPerMm +
                  kTickMajorPt + kTickPadPt + cbm.max_w;
      if (!cb_label.empty()) cb += kLabelPadPt + cb_label_e.height_pt;
      right = std::max(right, cb + 0.3 * fs);
      top = std::max(top, cbm.max_h / 2.0);
      bottom = std::max(bottom, cbm.max_h / 2.0);
    }
    plot = Rect{cell.x_pt + left, cell.y_pt + top, std::max(cell.width_pt - left - right, 1.0),
                std::max(cell.height_pt - top - bottom, 1.0)};
  }

  if (ax.equal_aspect) {
    const double sx = ScaleForward(ax.x.scale, out.x_hi) - ScaleForward(ax.x.scale, out.x_lo);
    const double sy = ScaleForward(ax.y.scale, out.y_hi) - ScaleForward(ax.y.scale, out.y_lo);
    const double pt_per_unit = std::min(plot.width_pt / sx, plot.height_pt / sy);
    const double w = sx * pt_per_unit, h = sy * pt_per_unit;
    plot.x_pt += (plot.width_pt - w) / 2.0;
    plot.y_pt += (plot.height_pt - h) / 2.0;
    plot.width_pt = w;
    plot.height_pt = h;
  }
  out.plot = plot;

  // Tick labels, thinned so that neighbours keep half a font size apart.
  const double gap = 0.5 * fs;
  if (!xm.extents.empty()) {
    std::vector<double> c, s;
    for (std::size_t i = 0; i < out.x_ticks.major.size(); ++i) {
      c.push_back(out.XToFigure(out.x_ticks.major[i]));
      s.push_back(xm.extents[i].width_pt);
    }
    const std::size_t k = ThinningStride(c, s, gap);
    const double y = plot.bottom() + kTickMajorPt + kTickPadPt;
    for (std::size_t i = 0; i < c.size(); i += k) {
      out.texts.push_back(PlacedText{
          out.x_ticks.labels[i], f.tick, colors::kBlack,
          AnchorBox({c[i], y}, xm.extents[i], HAlign::kCenter, VAlign::kTop), 0.0, "xtick"});
    }
  }
  if (!ym.extents.empty()) {
    std::vector<double> c, s;
    for (std::size_t i = 0; i < out.y_ticks.major.size(); ++i) {
      c.push_back(out.YToFigure(out.y_ticks.major[i]));
      s.push_back(ym.extents[i].height_pt);
    }
    const std::size_t k = ThinningStride(c, s, 0.2 * fs);
    const double x = plot.x_pt - kTickMajorPt - kTickPadPt;
    for (std::size_t i = 0; i < c.size(); i += k) {
      out.texts.push_back(PlacedText{
          out.y_ticks.labels[i], f.tick, colors::kBlack,
          AnchorBox({x, c[i]}, ym.extents[i], HAlign::kRight, VAlign::kCenter), 0.0, "ytick"});
    }
  }
  // In the bottom-left corner a large font can make the lowest y label meet the first x label;
  // the x label wins.
  std::erase_if(out.texts, [&](const PlacedText& t) {
    if (t.role != "ytick") return false;
    return std::any_of(out.texts.begin(), out.texts.end(), [&](const PlacedText& o) {
      return o.role == "xtick" && o.box.Intersects(t.box);
    });
  });
  if (!ax.x.label.empty()) {
    const double y =
        plot.bottom() + kTickMajorPt + (xm.max_h > 0 ? kTickPadPt + xm.max_h : 0.0) + kLabelPadPt;
    Rect box =
        AnchorBox({plot.x_pt + plot.width_pt / 2.0, y}, xlabel_e, HAlign::kCenter, VAlign::kTop);
    // A label wider than the plot stays inside its cell.
    box.x_pt = std::max(cell.x_pt, std::min(box.x_pt, cell.right() - box.width_pt));
    out.texts.push_back(PlacedText{ax.x.label, f.label, colors::kBlack, box, 0.0, "xlabel"});
  }
  if (!ax.y.label.empty()) {
    const double x =
        plot.x_pt - kTickMajorPt - (ym.max_w > 0 ? kTickPadPt + ym.max_w : 0.0) - kLabelPadPt;
    const TextExtent rotated{ylabel_e.height_pt, ylabel_e.width_pt};
    Rect box =
        AnchorBox({x, plot.y_pt + plot.height_pt / 2.0}, rotated, HAlign::kRight, VAlign::kCenter);
    // A label taller than the plot starts below the title band rather than run into it.
    box.y_pt = std::max(box.y_pt, plot.y_pt - ym.max_h / 2.0);
    out.texts.push_back(PlacedText{ax.y.label, f.label, colors::kBlack, box, 90.0, "ylabel"});
  }
  if (!ax.title.empty()) {
    Rect box =
        AnchorBox({plot.x_pt + plot.width_pt / 2.0, plot.y_pt - ym.max_h / 2.0 - kLabelPadPt},
                  title_e, HAlign::kCenter, VAlign::kBottom);
    // A title wider than the plot must not run into the panel label at the cell's corner: it
    // moves right of the label, and back left no further than the cell's edge.
    if (!panel.empty()) box.x_pt = std::max(box.x_pt, cell.x_pt + panel_e.width_pt + 0.5 * fs);
    box.x_pt = std::min(box.x_pt, cell.right() - box.width_pt);
    out.texts.push_back(PlacedText{ax.title, f.title, colors::kBlack, box, 0.0, "title"});
  }
  if (!panel.empty()) {
    out.texts.push_back(PlacedText{
        panel, f.panel, colors::kBlack,
        AnchorBox({cell.x_pt, cell.y_pt}, panel_e, HAlign::kLeft, VAlign::kTop), 0.0, "panel"});
  }

  if (heat != nullptr) {
    out.has_colorbar = true;
    out.colorbar = Rect{plot.right() + ax.colorbar.gap_mm * kPointsPerMm, plot.y_pt,
                        ax.colorbar.width_mm * kPointsPerMm, plot.height_pt};
    const bool categorical = heat->mapping == Heatmap::Mapping::kCategorical;
    const double n = static_cast<double>(out.colorbar_ticks.major.size());
    std::vector<double> c, s;
    for (std::size_t i = 0; i < out.colorbar_ticks.major.size(); ++i) {
      const double v = out.colorbar_ticks.major[i];
      // Categorical: category 0 on top, as a legend reads.
      const double y =
          categorical
              ? out.colorbar.y_pt + (static_cast<double>(i) + 0.5) / n * out.colorbar.height_pt
              : out.colorbar.bottom() - (v - out.colorbar_lo) /
                                            (out.colorbar_hi - out.colorbar_lo) *
                                            out.colorbar.height_pt;
      c.push_back(y);
      s.push_back(cbm.extents[i].height_pt);
    }
    const std::size_t k = ThinningStride(c, s, 0.1 * fs);
    const double x = out.colorbar.right() + kTickMajorPt + kTickPadPt;
    for (std::size_t i = 0; i < c.size(); i += k) {
      out.texts.push_back(PlacedText{
          out.colorbar_ticks.labels[i], f.tick, colors::kBlack,
          AnchorBox({x, c[i]}, cbm.extents[i], HAlign::kLeft, VAlign::kCenter), 0.0, "cbtick"});
    }
    if (!cb_label.empty()) {
      const TextExtent rotated{cb_label_e.height_pt, cb_label_e.width_pt};
      out.texts.push_back(PlacedText{
          cb_label, f.label, colors::kBlack,
          AnchorBox({x + cbm.max_w + kLabelPadPt, out.colorbar.y_pt + out.colorbar.height_pt / 2.0},
                    rotated, HAlign::kLeft, VAlign::kCenter),
          90.0, "cblabel"});
    }
  }
  LayoutLegend(ax, f, out);
  return out;
}

}  // namespace

FigureLayout ComputeLayout(const Figure& fig) {
  const FigureOptions& o = fig.options();
  FigureLayout lay;
  lay.width_pt = o.width_mm * kPointsPerMm;
  lay.height_pt = o.height_mm * kPointsPerMm;
  lay.pixels_per_point = o.dpi / 72.0;
  const double fs = o.font_size_pt;
  Fonts f{o.font_family,     {fs, false},      {fs * 1.05, false},
          {fs * 1.1, false}, {fs * 1.1, true}, {fs * 0.9, false}};
  const double pad = o.padding_mm * kPointsPerMm;
  const double cw = (lay.width_pt - 2 * pad - (fig.cols() - 1) * pad) / fig.cols();
  const double ch = (lay.height_pt - 2 * pad - (fig.rows() - 1) * pad) / fig.rows();
  for (int r = 0; r < fig.rows(); ++r) {
    for (int c = 0; c < fig.cols(); ++c) {
      const Rect cell{pad + c * (cw + pad), pad + r * (ch + pad), cw, ch};
      lay.axes.push_back(
          LayoutAxes(fig, fig.At(r, c), static_cast<std::size_t>(r) * fig.cols() + c, cell, f));
    }
  }
  return lay;
}

}  // namespace magpend::plot
