// document.hpp: a paginated PDF of headings, wrapped paragraphs, tables, boxes and vector figures.
//
// The report's PDF (reports/) is written through this: Pango lays out and wraps every text,
// figures are the plot Figures themselves drawn onto the page (vector, scaled to the text width
// when wider), and a block that does not fit on the page starts a new one. Headings, figures and
// tables can carry an outline entry (bookmark) with a named destination, and a table of contents
// links to them; every page has its number. Same calls in, same bytes out (the PDF's dates are
// SourceDate()).
//
//   plot::Document doc;
//   doc.Heading("Claims", 1);
//   doc.Paragraph("Each claim with the verdict computed by the pipeline.");
//   doc.Table({{"claim", "verdict"}, {"1", "holds"}}, {0.2, 0.8});
//   doc.AddFigure(fig, "Fig 4: the potential …");
//   std::string pdf = doc.Finish();
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderers/plot/figure.hpp"
#include "renderers/plot/renderer.hpp"

namespace magpend::plot {

struct DocumentOptions {
  double page_width_pt = 595.28;   // A4
  double page_height_pt = 841.89;  // A4
  double margin_pt = 48.0;         // all four sides
  std::string font_family = "DejaVu Sans";
  double font_size_pt = 9.0;  // body text; headings derive from it
  // The PDF's metadata (dates: SourceDate()).
  std::string title, author, subject, keywords;
  bool page_numbers = true;  // the page's number centred in the bottom margin
  // false: lay out only (every block measured and paginated, nothing drawn): a first pass that
  // learns the pages of the anchors, for a table of contents.
  bool draw = true;
};

// A place one can go to: a heading, figure or table with an outline entry.
struct Anchor {
  std::string name;   // the PDF destination's name
  std::string title;  // plain text
  int level = 1;      // headings 0–3; figures and tables one below their heading
  int page = 1;
};

class Document {
 public:
  explicit Document(DocumentOptions options = {});
  ~Document();
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  // level 0: the title; 1: a section (starts a new page unless at its top); 2, 3: subsections.
  // With an `outline` title (plain text) the heading gets an outline entry and a destination
  // named `anchor` (or "h<N>"), listed in anchors().
  void Heading(const std::string& markup, int level, const std::string& outline = "",
               const std::string& anchor = "");
  void Paragraph(const std::string& markup, double size_pt = 0.0, Rgba color = colors::kBlack);
  // A paragraph on a coloured panel with a border (failures, notes).
  void Box(const std::string& markup, Rgba fill, Rgba border);
  // Rows of cells (Pango markup) over the text width split by `column_fractions`; row 0 is a
  // header (bold, repeated on a new page) when `header`.
  // With an `outline` title, an outline entry under the current heading (destination "t<N>").
  void Table(const std::vector<std::vector<std::string>>& rows,
             const std::vector<double>& column_fractions, bool header = true, double size_pt = 0.0,
             const std::string& outline = "");
  // The figure at its size (scaled down to the text width and the page height when larger),
  // centred, with a caption below; with an `outline` title, an outline entry under the current
  // heading (destination "f<N>").
  void AddFigure(const Figure& figure, const std::string& caption, const std::string& outline = "");
  // One line of a table of contents: `markup` indented by `level`, `page` right-aligned, the
  // whole line a link to the destination `anchor`.
  void ContentsLine(const std::string& markup, int level, const std::string& page,
                    const std::string& anchor);
  void Space(double pt);
  void NewPage();
  [[nodiscard]] int pages() const { return pages_; }
  [[nodiscard]] const std::vector<Anchor>& anchors() const { return anchors_; }

  // Draws a heading still waiting for its block (kept with four lines of what may follow): before
  // reading pages() or anchors() at the end. Finish() does it too.
  void Flush();
  // The PDF bytes. Call once.
  std::string Finish();

 private:
  double TextHeight(const std::string& markup, double size_pt, bool bold, double width) const;
  void DrawTextAt(const std::string& markup, double size_pt, bool bold, Rgba color, double x,
                  double y, double width);
  // Room for a block of height_pt: a new page unless it fits (or the page is empty). A heading
  // (levels 2, 3) waits for the block after it and goes to the next page with it when the two do
  // not fit together (a block taller than a page keeps four lines with the heading).
  void Ensure(double height_pt);
  void Fit(double height_pt);
  struct PendingHeading {
    std::string markup, outline, anchor;
    int level = 2;
    double size = 0, height = 0;
  };
  void DrawHeading(const PendingHeading& h);
  double TextWidth() const { return o_.page_width_pt - 2 * o_.margin_pt; }
  // A destination here and an outline entry under the heading above `level`.
  void Mark(const std::string& name, const std::string& title, int level);
  void PageNumber();

  DocumentOptions o_;
  std::unique_ptr<Renderer> r_;
  double y_;  // top of the next block, pt from the page top
  int pages_ = 1;
  std::vector<Anchor> anchors_;
  int outline_ids_[5] = {0, 0, 0, 0, 0};   // the last outline entry per level (0: none yet)
  int heading_level_ = 0;                  // of the last heading with an outline entry
  std::optional<PendingHeading> pending_;  // a heading drawn with the next block
};

}  // namespace magpend::plot
