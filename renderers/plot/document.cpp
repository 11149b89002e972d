#include "renderers/plot/document.hpp"

#include <algorithm>
#include <numeric>

#include "renderers/plot/layout.hpp"
#include "renderers/plot/output.hpp"

namespace magpend::plot {

namespace {
constexpr double kLineGap = 1.25;  // paragraph spacing, in font sizes
const Rgba kRule{0.75, 0.77, 0.80, 1.0};
const Rgba kHeaderFill{0.93, 0.94, 0.96, 1.0};
}  // namespace

Document::Document(DocumentOptions options)
    : o_(std::move(options)),
      r_(std::make_unique<Renderer>(OutputFormat::kPdf, o_.page_width_pt, o_.page_height_pt, 72)),
      y_(o_.margin_pt) {
  if (!o_.title.empty() || !o_.author.empty())
    r_->Metadata(o_.title, o_.author, o_.subject, o_.keywords);
}

Document::~Document() = default;

double Document::TextHeight(const std::string& markup, double size_pt, bool bold,
                            double width) const {
  return MeasureText(markup, o_.font_family, FontSpec{size_pt, bold, width}).height_pt;
}

void Document::DrawTextAt(const std::string& markup, double size_pt, bool bold, Rgba color,
                          double x, double y, double width) {
  const FontSpec font{size_pt, bold, width};
  if (!o_.draw) return;
  const TextExtent e = MeasureText(markup, o_.font_family, font);
  r_->DrawText(PlacedText{markup, font, color, Rect{x, y, e.width_pt, e.height_pt}, 0.0, "text"},
               o_.font_family);
}

void Document::Fit(double height_pt) {
  if (y_ + height_pt > o_.page_height_pt - o_.margin_pt && y_ > o_.margin_pt + 1e-6) NewPage();
}

void Document::Ensure(double height_pt) {
  if (pending_) {
    const PendingHeading h = std::move(*pending_);
    pending_.reset();
    const double head = 0.4 * h.size + h.height + 0.45 * h.size;
    const double page = o_.page_height_pt - 2 * o_.margin_pt;
    Fit(head + (head + height_pt <= page ? height_pt : 4 * o_.font_size_pt));
    DrawHeading(h);
  }
  Fit(height_pt);
}

void Document::Flush() {
  if (pending_) Ensure(4 * o_.font_size_pt);
}

void Document::DrawHeading(const PendingHeading& h) {
  y_ += h.level == 0 ? 0.0 : 0.4 * h.size;
  if (!h.outline.empty()) {
    const int l = std::clamp(h.level, 0, 3);
    // Appends instead of "literal" + string: GCC 12 warns falsely (-Wrestrict) on that.
    Mark(h.anchor.empty() ? std::string("h").append(std::to_string(anchors_.size() + 1)) : h.anchor,
         h.outline, l);
    heading_level_ = l;
  }
  DrawTextAt(h.markup, h.size, true, colors::kBlack, o_.margin_pt, y_, TextWidth());
  y_ += h.height + 0.45 * h.size;
}

void Document::PageNumber() {
  if (!o_.page_numbers || !o_.draw) return;
  const std::string n = std::to_string(pages_);
  const FontSpec font{0.85 * o_.font_size_pt, false, 0.0};
  const TextExtent e = MeasureText(n, o_.font_family, font);
  const double y = o_.page_height_pt - o_.margin_pt / 2 - e.height_pt / 2;
  r_->DrawText(PlacedText{n, font, Rgba{0.34, 0.38, 0.42, 1},
                          Rect{(o_.page_width_pt - e.width_pt) / 2, y, e.width_pt, e.height_pt},
                          0.0, "text"},
               o_.font_family);
}

void Document::Mark(const std::string& name, const std::string& title, int level) {
  anchors_.push_back({name, title, level, pages_});
  if (!o_.draw) return;
  r_->Destination(name, o_.margin_pt, std::max(0.0, y_ - 4.0));
  int parent = 0;
  for (int l = std::min(level, 5) - 1; l >= 0 && parent == 0; --l) parent = outline_ids_[l];
  const int id = r_->Outline(parent, title, name, level <= 1);
  if (level < 5) {
    outline_ids_[level] = id;
    for (int l = level + 1; l < 5; ++l) outline_ids_[l] = 0;
  }
}

void Document::NewPage() {
  PageNumber();
  r_->NewPage();
  ++pages_;
  y_ = o_.margin_pt;
}

void Document::Space(double pt) {
  Flush();
  y_ += pt;
}

void Document::Heading(const std::string& markup, int level, const std::string& outline,
                       const std::string& anchor) {
  Flush();  // an earlier heading with nothing after it
  const double sizes[] = {2.0, 1.55, 1.25, 1.08};
  const double size = o_.font_size_pt * sizes[std::clamp(level, 0, 3)];
  PendingHeading h{markup, outline, anchor,
                   level,  size,    TextHeight(markup, size, true, TextWidth())};
  if (level >= 2) {
    pending_ = std::move(h);
    return;
  }
  if (level == 1 && y_ > o_.margin_pt + 1e-6) NewPage();
  Fit(h.height + 4 * o_.font_size_pt);  // keep a heading with what follows
  DrawHeading(h);
}

void Document::Paragraph(const std::string& markup, double size_pt, Rgba color) {
  const double size = size_pt > 0 ? size_pt : o_.font_size_pt;
  const double h = TextHeight(markup, size, false, TextWidth());
  // Pango does not split a layout: a paragraph that does not fit starts a new page (one longer
  // than a whole page would run off it).
  Ensure(h);
  DrawTextAt(markup, size, false, color, o_.margin_pt, y_, TextWidth());
  y_ += h + (kLineGap - 1.0) * size + 0.3 * size;
}

void Document::Box(const std::string& markup, Rgba fill, Rgba border) {
  const double pad = 0.7 * o_.font_size_pt;
  const double h = TextHeight(markup, o_.font_size_pt, false, TextWidth() - 2 * pad) + 2 * pad;
  Ensure(h);
  const Rect box{o_.margin_pt, y_, TextWidth(), h};
  if (o_.draw) {
    r_->FillRect(box, fill);
    r_->StrokeRect(box, StrokeStyle{border, 0.8, Dash::kSolid, false});
  }
  DrawTextAt(markup, o_.font_size_pt, false, colors::kBlack, o_.margin_pt + pad, y_ + pad,
             TextWidth() - 2 * pad);
  y_ += h + 0.6 * o_.font_size_pt;
}

void Document::Table(const std::vector<std::vector<std::string>>& rows,
                     const std::vector<double>& fractions, bool header, double size_pt,
                     const std::string& outline) {
  if (rows.empty()) return;
  const double size = size_pt > 0 ? size_pt : 0.9 * o_.font_size_pt;
  const double total = std::accumulate(fractions.begin(), fractions.end(), 0.0);
  std::vector<double> x = {o_.margin_pt}, w;
  for (double f : fractions) {
    w.push_back(TextWidth() * f / total);
    x.push_back(x.back() + w.back());
  }
  const double pad = 0.3 * size;
  auto row_height = [&](const std::vector<std::string>& row, bool bold) {
    double h = 0.0;
    for (std::size_t c = 0; c < row.size() && c < w.size(); ++c)
      h = std::max(h, TextHeight(row[c], size, bold, w[c] - 2 * pad));
    return h + 2 * pad;
  };
  auto draw_row = [&](const std::vector<std::string>& row, bool bold) {
    const double h = row_height(row, bold);
    if (bold && o_.draw) r_->FillRect(Rect{o_.margin_pt, y_, TextWidth(), h}, kHeaderFill);
    for (std::size_t c = 0; c < row.size() && c < w.size(); ++c)
      DrawTextAt(row[c], size, bold, colors::kBlack, x[c] + pad, y_ + pad, w[c] - 2 * pad);
    y_ += h;
    if (o_.draw)
      r_->Segments({{o_.margin_pt, y_}, {o_.margin_pt + TextWidth(), y_}},
                   StrokeStyle{kRule, 0.5, Dash::kSolid, false});
  };
  std::size_t first = 0;
  if (!header && !rows.empty()) Ensure(row_height(rows[0], false));
  if (header) {
    Ensure(row_height(rows[0], true) + row_height(rows.size() > 1 ? rows[1] : rows[0], false));
    if (!outline.empty())
      Mark(std::string("t").append(std::to_string(anchors_.size() + 1)), outline,
           heading_level_ + 1);
    draw_row(rows[0], true);
    first = 1;
  }
  for (std::size_t k = first; k < rows.size(); ++k) {
    const double h = row_height(rows[k], false);
    if (y_ + h > o_.page_height_pt - o_.margin_pt) {
      NewPage();
      if (header) draw_row(rows[0], true);
    }
    draw_row(rows[k], false);
  }
  y_ += 0.8 * o_.font_size_pt;
}

void Document::AddFigure(const Figure& figure, const std::string& caption,
                         const std::string& outline) {
  const FigureLayout lay = ComputeLayout(figure);
  const double cap_size = 0.9 * o_.font_size_pt;
  const double cap_h = caption.empty() ? 0.0 : TextHeight(caption, cap_size, false, TextWidth());
  const double room = o_.page_height_pt - 2 * o_.margin_pt - cap_h - cap_size;
  const double scale = std::min({1.0, TextWidth() / lay.width_pt, room / lay.height_pt});
  const double w = lay.width_pt * scale, h = lay.height_pt * scale;
  Ensure(h + cap_h + cap_size);
  if (!outline.empty())
    Mark(std::string("f").append(std::to_string(anchors_.size() + 1)), outline, heading_level_ + 1);
  if (o_.draw) {
    r_->PushTransform(o_.margin_pt + (TextWidth() - w) / 2.0, y_, scale);
    RenderOptions ro;
    ro.clear_page = false;
    DrawFigure(figure, lay, *r_, ro);
    r_->PopTransform();
  }
  y_ += h + 0.4 * cap_size;
  if (!caption.empty()) {
    DrawTextAt(caption, cap_size, false, Rgba{0.2, 0.22, 0.25, 1}, o_.margin_pt, y_, TextWidth());
    y_ += cap_h;
  }
  y_ += o_.font_size_pt;
}

void Document::ContentsLine(const std::string& markup, int level, const std::string& page,
                            const std::string& anchor) {
  const double size = level <= 1 ? o_.font_size_pt : 0.92 * o_.font_size_pt;
  const double indent = std::max(0, level - 1) * 1.6 * o_.font_size_pt;
  const double page_w = 3.0 * o_.font_size_pt;
  const double w = TextWidth() - indent - page_w;
  const double h = TextHeight(markup, size, level <= 1, w);
  Ensure(h);
  DrawTextAt(markup, size, level <= 1, colors::kBlack, o_.margin_pt + indent, y_, w);
  const FontSpec font{size, level <= 1, 0.0};
  const TextExtent e = MeasureText(page, o_.font_family, font);
  DrawTextAt(page, size, level <= 1, colors::kBlack, o_.margin_pt + TextWidth() - e.width_pt, y_,
             page_w);
  if (o_.draw) r_->Link(Rect{o_.margin_pt, y_, TextWidth(), h}, anchor);
  y_ += h + 0.25 * size;
}

std::string Document::Finish() {
  Flush();
  PageNumber();
  return r_->Finish();
}

}  // namespace magpend::plot
