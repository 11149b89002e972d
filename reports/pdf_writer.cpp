#include "reports/pdf_writer.hpp"

#include <cctype>
#include <cstdio>
#include <exception>
#include <functional>
#include <map>
#include <set>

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

// A destination name from a heading's id ("" when it has none or one with other characters).
std::string AnchorOf(const Heading& h) {
  if (h.id.empty()) return "";
  for (char c : h.id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      return "";
  return "sec-" + h.id;
}

std::string PlainTitle(const Heading& h) {
  std::string t = h.title.Plain(Media::kPdf);
  for (char& c : t)
    if (c == '\n') c = ' ';
  return t;
}

// `pages`: the page of every destination (from a first pass that only laid out), for the table
// of contents; empty in that first pass.
class Writer {
 public:
  Writer(const Document& doc, plot::Document* d, const std::map<std::string, int>& pages)
      : doc_(doc), d_(d), pages_(pages) {
    // Headings without an id get "h<N>" in document order, the same in both passes.
    int n = 0;
    std::function<void(const std::vector<Block>&)> walk = [&](const std::vector<Block>& blocks) {
      for (const Block& b : blocks) {
        if (!Shown(b.media, Media::kPdf)) continue;
        if (const auto* h = std::get_if<Heading>(&b.content)) {
          const std::string a = AnchorOf(*h);
          anchors_[h] =
              a.empty() || used_.count(a) ? std::string("h").append(std::to_string(++n)) : a;
          used_.insert(anchors_[h]);
        } else if (const auto* g = std::get_if<Group>(&b.content)) {
          walk(g->blocks);
        }
      }
    };
    walk(doc.blocks);
  }

  void Blocks(const std::vector<Block>& blocks) {
    for (const Block& b : blocks)
      if (Shown(b.media, Media::kPdf)) std::visit(*this, b.content);
  }

  void operator()(const Heading& h) {
    d_->Heading(PdfText(h.title), h.level, PlainTitle(h), anchors_.at(&h));
    section_ = PlainTitle(h);
  }
  void operator()(const Paragraph& p) { d_->Paragraph(PdfText(p.text), SizeOf(p.style)); }
  void operator()(const Table& t);
  void operator()(const Figure& f) {
    if (!f.vector) return;
    try {
      d_->AddFigure(f.vector(), PdfText(f.caption),
                    "Figure: " + (f.alt.empty() ? section_ : f.alt));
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
  const std::map<std::string, int>& pages_;
  std::map<const Heading*, std::string> anchors_;
  std::set<std::string> used_;
  std::string section_;  // the last heading's title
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
  d_->Table(rows, widths, true, t.size_pt, "Table: " + section_);
}

// The contents: every section and subsection of the document's top level with its page, each
// line a link to it.
void Writer::operator()(const Contents& c) {
  d_->Heading(PdfText(c.title), 2);
  for (const Block& b : doc_.blocks) {
    const auto* h = std::get_if<Heading>(&b.content);
    if (h == nullptr || h->level < 1 || h->level > 2 || !Shown(b.media, Media::kPdf)) continue;
    const std::string& anchor = anchors_.at(h);
    const auto page = pages_.find(anchor);
    d_->ContentsLine(
        h->level == 1 && !h->short_title.empty() ? Escape(h->short_title) : PdfText(h->title),
        h->level, page == pages_.end() ? "" : std::to_string(page->second), anchor);
  }
  d_->Space(6);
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
  plot::DocumentOptions o;
  o.title = document.short_title;
  for (const Block& b : document.blocks)
    if (const auto* h = std::get_if<Heading>(&b.content); h != nullptr && h->level == 0) {
      o.title = PlainTitle(*h);
      break;
    }
  o.author = "The magpend developers";
  o.subject =
      "Reproduction and check of Nana, Polczyński, Woafo, Awrejcewicz: Nonlinear dynamics of a "
      "vertical pendulum driven by magnetic field provided by two coils magnets (arXiv:2602.17836)";
  o.keywords =
      "magnetic pendulum, two coils, nonlinear dynamics, multistability, bifurcation, "
      "basins of attraction, reproduction";
  // First pass: laid out only, for the pages of the contents; the second draws.
  std::map<std::string, int> at;
  {
    plot::DocumentOptions measure = o;
    measure.draw = false;
    plot::Document d(measure);
    Writer w(document, &d, at);
    w.Blocks(document.blocks);
    d.Flush();
    for (const plot::Anchor& a : d.anchors()) at[a.name] = a.page;
  }
  plot::Document d(o);
  Writer w(document, &d, at);
  w.Blocks(document.blocks);
  d.Flush();
  if (pages != nullptr) *pages = d.pages();
  return d.Finish();
}

}  // namespace magpend::report
