// html_writer.hpp: a report Document as one offline HTML page (its CSS inline, no scripts, no
// network fonts; readable on a phone).
//
// Headings are h1 (level 0), h2 (sections, with their anchors) and h3; verdicts are coloured
// spans, boxes framed panels, groups cards, grids and <details>. Blocks meant for the PDF only
// are left out. Each block starts a new line of the source.
//
//   WriteFileAtomically(dir / "index.html", WriteHtml(BuildReport(…)));
#pragma once

#include <string>

#include "reports/document.hpp"

namespace magpend::report {

std::string WriteHtml(const Document& document);

// The page's markup of `text` (escaped; marks as tags and classes).
std::string HtmlText(const Text& text);

}  // namespace magpend::report
