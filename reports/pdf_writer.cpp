#include "reports/pdf_writer.hpp"

#include <cstdio>
#include <exception>

#include "renderers/plot/document.hpp"
#include "reports/html.hpp"

namespace magpend::report {
namespace {

std::string Escape(const std::string& s) { return HtmlEscape(s); }  // Pango shares the rules

plot::Rgba VerdictColor(const std::string& v) {
  if (v == "holds") return plot::FromHex(0x1E7B34);
  if (v == "partly") return plot::FromHex(0x9A6700);
  if (v == "does not hold") return plot::FromHex(0xB42318);
  return plot::FromHex(0x57606A);
}

std::string Hex(plot::Rgba c) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02X%02X%02X", static_cast<int>(c.r * 255),
                static_cast<int>(c.g * 255), static_cast<int>(c.b * 255));
  return hex;
}

std::string RunMarkup(const Run& run) {
  if (run.mark == Mark::kBreak) return "\n";
  std::string s = Escape(run.text);
  if (run.style & kSub) s = "<sub>" + s + "</sub>";
  if (run.style & kSup) s = "<sup>" + s + "</sup>";
  if (run.mark == Mark::kVerdict)
    s = "<span foreground='" + Hex(VerdictColor(run.text)) + "'><b>" + s + "</b></span>";
  if (run.style & kItalic) s = "<i>" + s + "</i>";
  if (run.style & kBold) s = "<b>" + s + "</b>";
  return s;
}

double SizeOf(const std::string& style) {
  return style.find("small") != std::string::npos ? 8.0 : 0.0;
}

void Failed(const std::string& markup, plot::Document* d) {
  d->Box(markup, plot::FromHex(0xFDECEA), plot::FromHex(0xB42318));
}

class Writer {
 public:
  Writer(const Document& doc, plot::Document* d) : doc_(doc), d_(d) {}

  void Blocks(const std::vector<Block>& blocks) {
    for (const Block& b : blocks)
      if (Shown(b.media, Media::kPdf)) std::visit(*this, b.content);
  }

  void operator()(const Heading& h) { d_->Heading(PdfText(h.title), h.level); }
  void operator()(const Paragraph& p) { d_->Paragraph(PdfText(p.text), SizeOf(p.style)); }
  void operator()(const Table& t);
  void operator()(const Figure& f) {
    if (!f.vector) return;
    try {
      d_->AddFigure(f.vector(), PdfText(f.caption));
    } catch (const std::exception& ex) {
      Failed("<b>The figure could not be drawn:</b> " + Escape(ex.what()), d_);
    }
  }
  void operator()(const Box& b) {
    if (b.kind == BoxKind::kFailed)
      Failed(PdfText(b.text), d_);
    else
      d_->Box(PdfText(b.text), plot::FromHex(0xFFF8E1), plot::FromHex(0x9A6700));
  }
  void operator()(const List& l) {
    for (const Text& item : l.items) d_->Paragraph(PdfText(item), SizeOf(l.style));
  }
  void operator()(const Contents& c);
  void operator()(const Group& g) { Blocks(g.blocks); }

 private:
  const Document& doc_;
  plot::Document* d_;
};

void Writer::operator()(const Table& t) {
  std::vector<double> widths;
  std::vector<std::vector<std::string>> rows(1);
  for (const Column& c : t.columns)
    if (Shown(c.media, Media::kPdf)) {
      rows[0].push_back(PdfText(c.header));
      widths.push_back(c.width);
    }
  for (const Row& row : t.rows) {
    rows.emplace_back();
    for (std::size_t c = 0; c < row.cells.size() && c < t.columns.size(); ++c)
      if (Shown(t.columns[c].media, Media::kPdf)) rows.back().push_back(PdfText(row.cells[c].text));
  }
  d_->Table(rows, widths, true, t.size_pt);
}

// The contents as one line of the level-1 headings' short titles.
void Writer::operator()(const Contents& c) {
  d_->Heading(PdfText(c.title), 2);
  std::string line;
  for (const Block& b : doc_.blocks) {
    const auto* h = std::get_if<Heading>(&b.content);
    if (h == nullptr || h->level != 1 || !Shown(b.media, Media::kPdf)) continue;
    line += (line.empty() ? "" : " · ") +
            Escape(h->short_title.empty() ? h->title.Plain(Media::kPdf) : h->short_title);
  }
  d_->Paragraph(line);
}

}  // namespace

std::string PdfText(const Text& text) {
  std::string out;
  const std::vector<Run> runs = Visible(text, Media::kPdf);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].mark != Mark::kBadge) {
      out += RunMarkup(runs[i]);
      continue;
    }
    out += "  <span size='smaller' foreground='#57606A'>" + Escape(runs[i].text);
    while (i + 1 < runs.size() && runs[i + 1].mark == Mark::kBadge)
      out += " · " + Escape(runs[++i].text);
    out += "</span>";
  }
  return out;
}

std::string WritePdf(const Document& document, int* pages) {
  plot::Document d;
  Writer w(document, &d);
  w.Blocks(document.blocks);
  if (pages != nullptr) *pages = d.pages();
  return d.Finish();
}

}  // namespace magpend::report
