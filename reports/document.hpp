// document.hpp: the report as a document, built once from the results (build_report.hpp) and
// written twice: as the page (html_writer.hpp) and as the PDF (pdf_writer.hpp).
//
// A Document is a list of Blocks: headings (levels 0–3, an anchor id), paragraphs, tables (a
// header, rows of cells, optional classes), figures (the page's image, the PDF's vector figure, a
// caption), boxes (a failure or a notice), lists, the table of contents, and groups (a card, a
// grid, a folded <details>) that hold blocks. Text inside them is a Text: runs of plain text
// (never markup; each writer escapes it) with a few marks: bold, italic, code, sub/superscript, a
// link, a verdict, a badge, a quiet or alert tone, a line break.
//
// Page and PDF say the same things, but not always in the same words: a block, a column or a run
// can belong to one medium only (Media::kHtml, Media::kPdf). The PDF shows links, code and tones
// as their plain text and verdicts in their colour.
//
//   Text t = Text().Bold("Claim 3").Add(": model 1 ").Verdict("holds");
//   t.HtmlOnly(Text(" (").Link("#fig-5", "Fig 5").Add(")"));
//   Document doc;
//   doc.Add(Paragraph{.text = t, .style = "small"});
//   std::string html = WriteHtml(doc);   // html_writer.hpp
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "renderers/plot/figure.hpp"

namespace magpend::report {

// Where a block, a table column or a run of text appears.
enum class Media { kBoth, kHtml, kPdf };

// Whether something meant for `where` is shown in `medium` (kHtml or kPdf).
inline bool Shown(Media where, Media medium) { return where == Media::kBoth || where == medium; }

// Styles of a run, combined with |.
enum Style : unsigned { kPlain = 0, kBold = 1, kItalic = 2, kCode = 4, kSub = 8, kSup = 16 };

// What a run is, beyond its style.
enum class Mark {
  kNone,
  kVerdict,  // the text is a verdict ("holds", "partly", "does not hold", "not computed")
  kBadge,    // a small label (kind of run, id) after a heading
  kQuiet,    // in the muted colour on the page
  kAlert,    // in the failure colour on the page
  kBreak,    // a line break (no text)
};

struct Run {
  std::string text{};  // plain text
  unsigned style = kPlain;
  Mark mark = Mark::kNone;
  std::string href{};  // a link on the page when not empty
  Media media = Media::kBoth;
};

// Text with inline marks, built by chaining.
class Text {
 public:
  Text() = default;
  Text(std::string plain);  // NOLINT(google-explicit-constructor): plain text reads as Text
  Text(const char* plain);  // NOLINT(google-explicit-constructor)

  // Plain text (nothing when empty) or styled text (kept even when empty: "<code></code>").
  Text& Add(std::string text, unsigned style = kPlain);
  Text& Bold(std::string text) { return Add(std::move(text), kBold); }
  Text& Italic(std::string text) { return Add(std::move(text), kItalic); }
  Text& Code(std::string text) { return Add(std::move(text), kCode); }
  Text& Link(std::string href, std::string text, unsigned style = kPlain);
  Text& Verdict(std::string verdict);
  Text& Badge(std::string text);
  Text& Quiet(std::string text);
  Text& Alert(std::string text);
  Text& Break();
  // The runs of `text`, shown in `media` only (a run already meant for the other medium is
  // dropped).
  Text& Append(const Text& text, Media media = Media::kBoth);
  Text& HtmlOnly(const Text& text) { return Append(text, Media::kHtml); }
  Text& PdfOnly(const Text& text) { return Append(text, Media::kPdf); }

  [[nodiscard]] const std::vector<Run>& runs() const { return runs_; }
  [[nodiscard]] bool empty() const { return runs_.empty(); }
  // The text of the runs shown in `media`, without marks.
  [[nodiscard]] std::string Plain(Media media = Media::kBoth) const;

 private:
  std::vector<Run> runs_{};
};

// The runs of `text` shown in `medium` (kHtml or kPdf), neighbours of the same plain style and
// link joined into one run.
std::vector<Run> Visible(const Text& text, Media medium);

// The paper texts' notation for scripts: "I_{2}" is I with a subscript 2, "s^{−1}" a superscript.
Text Scripted(std::string_view notation);

// level 0: the document's title; 1: a section (listed in the contents, a new page in the PDF);
// 2: a subsection; 3: one experiment.
struct Heading {
  int level = 1;
  Text title{};
  std::string id{};           // the anchor on the page; "" for none
  std::string short_title{};  // in the PDF's contents; "" for the title's text
};

// `style` is space-separated words: "small" (smaller text, 8 pt in the PDF), "muted" (grey on the
// page), "fails" (the failure colour on the page).
struct Paragraph {
  Text text{};
  std::string style{};
};

struct Cell {
  Text text{};
  std::string style{};  // the page's class of the cell ("small"); "" for none
};

struct Column {
  Text header{};
  double width = 0.0;  // the PDF's share of the text width
  Media media = Media::kBoth;
};

struct Row {
  std::vector<Cell> cells{};  // one per column
  std::string id{};           // the anchor on the page; "" for none
};

struct Table {
  std::vector<Column> columns{};
  std::vector<Row> rows{};
  double size_pt = 7.5;  // the PDF's text size
};

// A figure: on the page a picture (PNG, a link to itself) and a looping animation; in the PDF the
// vector figure, built when the PDF is drawn (a failure is drawn as a box in its place). The
// caption is shown on the page always, in the PDF under the vector figure.
struct Figure {
  std::string image{};  // the picture's path relative to the page; "" for none
  std::string alt{};
  std::string animation{};  // a WebP's path relative to the page; "" for none
  std::string animation_alt{};
  Text caption{};
  std::function<plot::Figure()> vector{};  // empty: nothing in the PDF
};

enum class BoxKind {
  kFailed,   // a computation that failed or could not be read
  kMissing,  // something that was not computed at all
};

struct Box {
  BoxKind kind = BoxKind::kFailed;
  Text text{};
};

// Items one below the other: a bulleted list on the page, one paragraph each in the PDF.
struct List {
  std::vector<Text> items{};
  std::string style{};  // as a Paragraph's
};

// The table of contents: every level-1 heading of the document.
struct Contents {
  Text title{};
};

struct Block;

enum class GroupKind {
  kCard,     // one experiment's framed card (`id` its anchor)
  kGrid,     // cards side by side on a wide page
  kDetails,  // folded on the page under `summary`, unless `open`
};

// Blocks kept together on the page; the PDF draws them one after the other.
struct Group {
  GroupKind kind = GroupKind::kCard;
  std::string id{};
  Text summary{};
  bool open = false;
  std::vector<Block> blocks{};

  template <typename T>
  Group& Add(T block, Media media = Media::kBoth);
};

struct Block {
  std::variant<Heading, Paragraph, Table, Figure, Box, List, Contents, Group> content{};
  Media media = Media::kBoth;
};

struct Document {
  std::string short_title{};  // the page's <title>
  std::vector<Block> blocks{};

  template <typename T>
  Document& Add(T block, Media media = Media::kBoth) {
    blocks.push_back(Block{std::move(block), media});
    return *this;
  }
};

template <typename T>
Group& Group::Add(T block, Media media) {
  blocks.push_back(Block{std::move(block), media});
  return *this;
}

}  // namespace magpend::report
