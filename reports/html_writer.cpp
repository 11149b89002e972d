#include "reports/html_writer.hpp"

#include <algorithm>

#include "reports/html.hpp"

namespace magpend::report {
namespace {

const char* kCss = R"(
:root{--fg:#1f2328;--muted:#57606a;--line:#d0d7de;--bg:#fff}
*{box-sizing:border-box}body{font-family:"DejaVu Sans",sans-serif;color:var(--fg);background:var(--bg);
margin:0 auto;max-width:64rem;padding:0 1rem 4rem;line-height:1.45;font-size:15px}
h1{font-size:1.7rem;margin:1.2rem 0 .3rem}h2{font-size:1.35rem;border-bottom:1px solid var(--line);
padding-bottom:.2rem;margin-top:2.2rem}h3{font-size:1.08rem;margin:1.4rem 0 .3rem}
img{max-width:100%;height:auto;display:block;margin:.4rem 0;border:1px solid #eee}
.muted{color:var(--muted)}.small{font-size:.85rem}
table{border-collapse:collapse;width:100%;font-size:.86rem;margin:.5rem 0}
th,td{border-bottom:1px solid var(--line);padding:.28rem .4rem;text-align:left;vertical-align:top}
th{background:#f3f4f6}.scroll{overflow-x:auto}.grid th,.grid td{overflow-wrap:anywhere}
.v{font-weight:bold;white-space:nowrap}.holds{color:#1e7b34}.partly{color:#9a6700}
.fails{color:#b42318}.none{color:#57606a}
.card{border:1px solid var(--line);border-radius:6px;padding:.6rem .9rem;margin:.8rem 0}
.failed{border:2px solid #b42318;background:#fdecea;border-radius:6px;padding:.6rem .9rem;margin:.6rem 0}
.missing{border:2px dashed #9a6700;background:#fff8e1;border-radius:6px;padding:.6rem .9rem;margin:.6rem 0}
.badge{display:inline-block;font-size:.78rem;border:1px solid var(--line);border-radius:1rem;
padding:0 .5rem;margin-left:.4rem;color:var(--muted)}
.grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(18rem,1fr));gap:.6rem}
nav ol{columns:2;font-size:.9rem;line-height:1.8}@media(max-width:40rem){nav ol{columns:1}body{font-size:14px}.v{white-space:normal}th,td{padding:.2rem .25rem;overflow-wrap:anywhere}}
.to-contents{position:fixed;right:1rem;bottom:1rem;background:var(--bg);border:1px solid var(--line);
border-radius:1rem;padding:.3rem .8rem;font-size:.85rem;line-height:1.5;box-shadow:0 1px 3px #0002}
details{margin:.3rem 0}summary{cursor:pointer;color:var(--muted)}
code{font-size:.85em;word-break:break-all}
)";

std::string Escape(const std::string& s) { return HtmlEscape(s); }

// ` class="…"` for a non-empty class list, ` id="…"` for a non-empty id.
std::string Attribute(const char* name, const std::string& value) {
  return value.empty() ? "" : std::string(" ") + name + "=\"" + Escape(value) + "\"";
}

std::string VerdictClass(const std::string& v) {
  if (v == "holds") return "holds";
  if (v == "partly") return "partly";
  if (v == "does not hold") return "fails";
  return "none";
}

std::string Wrap(const char* tag, const std::string& inner) {
  return std::string("<") + tag + ">" + inner + "</" + tag + ">";
}

std::string RunHtml(const Run& run) {
  if (run.mark == Mark::kBreak) return "<br>";
  std::string s = Escape(run.text);
  if (run.style & kSub) s = Wrap("sub", s);
  if (run.style & kSup) s = Wrap("sup", s);
  if (run.style & kCode) s = Wrap("code", s);
  switch (run.mark) {
    case Mark::kVerdict:
      s = "<span class=\"v " + VerdictClass(run.text) + "\">" + s + "</span>";
      break;
    case Mark::kBadge:
      s = "<span class=\"badge\">" + s + "</span>";
      break;
    case Mark::kQuiet:
      s = "<span class=\"none\">" + s + "</span>";
      break;
    case Mark::kAlert:
      s = "<span class=\"fails\">" + s + "</span>";
      break;
    default:
      break;
  }
  if (!run.href.empty()) s = "<a href=\"" + Escape(run.href) + "\">" + s + "</a>";
  if (run.style & kItalic) s = Wrap("i", s);
  if (run.style & kBold) s = Wrap("b", s);
  return s;
}

class Writer {
 public:
  explicit Writer(const Document& doc) : doc_(doc) {}

  void Blocks(const std::vector<Block>& blocks) {
    for (const Block& b : blocks)
      if (Shown(b.media, Media::kHtml)) std::visit(*this, b.content);
  }
  [[nodiscard]] const std::string& out() const { return out_; }
  // Whether the page has a table of contents (then a link back to it stays in view).
  [[nodiscard]] bool has_contents() const { return has_contents_; }

  // h1 for the title, h2 for a section, h3 below; never more than one level below the heading
  // before it (a subsection straight after the title is an h2), so that the outline has no gaps.
  void operator()(const Heading& h) {
    const int natural = h.level == 0 ? 1 : h.level == 1 ? 2 : 3;
    last_heading_ = std::min(natural, last_heading_ + 1);
    const std::string tag = {'h', static_cast<char>('0' + last_heading_)};
    out_ += "<" + tag + Attribute("id", h.id) + ">" + HtmlText(h.title) + "</" + tag + ">\n";
  }
  void operator()(const Paragraph& p) {
    out_ += "<p" + Attribute("class", p.style) + ">" + HtmlText(p.text) + "</p>\n";
  }
  void operator()(const Table& t);
  void operator()(const Figure& f);
  void operator()(const Box& b) {
    out_ += std::string("<div class=\"") + (b.kind == BoxKind::kFailed ? "failed" : "missing") +
            "\">" + HtmlText(b.text) + "</div>\n";
  }
  void operator()(const List& l) {
    out_ += "<ul" + Attribute("class", l.style) + ">";
    for (const Text& item : l.items) out_ += Wrap("li", HtmlText(item));
    out_ += "</ul>\n";
  }
  void operator()(const Contents& c);
  void operator()(const Group& g);

 private:
  const Document& doc_;
  std::string out_;
  int last_heading_ = 0;
  bool has_contents_ = false;
};

void Writer::operator()(const Table& t) {
  out_ += "<div class=\"scroll\"><table><tr>";
  for (const Column& c : t.columns)
    if (Shown(c.media, Media::kHtml)) out_ += "<th scope=\"col\">" + HtmlText(c.header) + "</th>";
  out_ += "</tr>";
  for (const Row& row : t.rows) {
    out_ += "<tr" + Attribute("id", row.id) + ">";
    for (std::size_t c = 0; c < row.cells.size() && c < t.columns.size(); ++c)
      if (Shown(t.columns[c].media, Media::kHtml))
        out_ += "<td" + Attribute("class", row.cells[c].style) + ">" + HtmlText(row.cells[c].text) +
                "</td>";
    out_ += "</tr>";
  }
  out_ += "</table></div>\n";
}

void Writer::operator()(const Figure& f) {
  if (!f.image.empty())
    out_ += "<a href=\"" + Escape(f.image) + "\"><img src=\"" + Escape(f.image) + "\" alt=\"" +
            Escape(f.alt) + "\" loading=\"lazy\"></a>\n";
  if (!f.animation.empty())
    out_ += "<p class=\"small muted\">Animation (looping):</p><img src=\"" + Escape(f.animation) +
            "\" alt=\"" + Escape(f.animation_alt) + "\" loading=\"lazy\">\n";
  if (!f.caption.empty()) out_ += "<p class=\"small\">" + HtmlText(f.caption) + "</p>\n";
}

void Writer::operator()(const Contents& c) {
  out_ += "<nav id=\"contents\" aria-label=\"Contents\">" + Wrap("h2", HtmlText(c.title)) + "<ol>";
  last_heading_ = 2;
  for (const Block& b : doc_.blocks) {
    const auto* h = std::get_if<Heading>(&b.content);
    if (h == nullptr || h->level != 1 || !Shown(b.media, Media::kHtml)) continue;
    out_ += "<li><a href=\"#" + Escape(h->id) + "\">" + HtmlText(h->title) + "</a></li>";
  }
  out_ += "</ol></nav>\n";
  has_contents_ = true;
}

void Writer::operator()(const Group& g) {
  switch (g.kind) {
    case GroupKind::kCard:
      out_ += "<div class=\"card\"" + Attribute("id", g.id) + ">";
      break;
    case GroupKind::kGrid:
      out_ += "<div class=\"grid\">";
      break;
    case GroupKind::kDetails:
      out_ += std::string("<details") + (g.open ? " open" : "") + ">" +
              Wrap("summary", HtmlText(g.summary));
      break;
  }
  Blocks(g.blocks);
  out_ += g.kind == GroupKind::kDetails ? "</details>\n" : "</div>\n";
}

}  // namespace

std::string HtmlText(const Text& text) {
  std::string out;
  for (const Run& run : Visible(text, Media::kHtml)) out += RunHtml(run);
  return out;
}

std::string WriteHtml(const Document& document) {
  Writer w(document);
  w.Blocks(document.blocks);
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
         "<title>" +
         Escape(document.short_title) + "</title><style>" + kCss + "</style></head><body><main>\n" +
         w.out() +
         (w.has_contents() ? "<a class=\"to-contents\" href=\"#contents\">Contents ↑</a>\n" : "") +
         "</main></body></html>\n";
}

}  // namespace magpend::report
