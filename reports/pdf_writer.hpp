// pdf_writer.hpp: a report Document as a paginated PDF with vector figures, through
// plot::Document (Cairo and Pango).
//
// Every level-1 heading starts a page; tables repeat their header on a new page; groups are drawn
// one block after the other. Links, code and tones are their plain text, verdicts bold in their
// colour, a heading's badges a small grey tail joined by " · ". A figure's vector figure is built
// when it is drawn; a figure that cannot be drawn is a box with the reason. Blocks and columns
// meant for the page only are left out. Every heading, figure and table has an outline entry
// (bookmark; headings nest by level, figures and tables under their heading) and a named
// destination ("sec-<id>" for a heading with an id, else "h<N>", "f<N>", "t<N>"); the contents
// list the sections and subsections with their pages as links (the pages from a first pass that
// only lays out); every page has its number; the metadata has title, author, subject and
// keywords. Same document in, same bytes out.
//
//   int pages = 0;
//   WriteFileAtomically(dir / "report.pdf", WritePdf(BuildReport(…), &pages));
#pragma once

#include <string>

#include "reports/document.hpp"

namespace magpend::report {

// The PDF's bytes; `pages` (when not null) receives the page count.
std::string WritePdf(const Document& document, int* pages = nullptr);

// The PDF's Pango markup of `text`.
std::string PdfText(const Text& text);

}  // namespace magpend::report
