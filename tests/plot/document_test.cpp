// plot::Document: pages break where blocks no longer fit, text wraps, figures stay vector.
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/io/atomic_file.hpp"
#include "renderers/plot/document.hpp"
#include "tests/testing/scratch_dir.hpp"

namespace magpend::plot {
namespace {

std::string PdfText(const std::string& pdf) {
  const test::ScratchDir dir("document");
  const auto in = dir / "doc.pdf";
  const auto out = dir / "doc.txt";
  WriteFileAtomically(in, pdf);
  const std::string cmd = "pdftotext -layout " + in.string() + " " + out.string();
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  return ReadFile(out);
}

TEST(Document, BreaksPagesWrapsTextAndKeepsFiguresVector) {
  Document doc;
  doc.Heading("Title of the document", 0);
  std::string long_text;
  for (int i = 0; i < 60; ++i) long_text += "wrapped words of a long paragraph ";
  doc.Paragraph(long_text);
  std::vector<std::vector<std::string>> rows = {{"name", "value"}};
  for (int i = 0; i < 120; ++i) rows.push_back({"row " + std::to_string(i), std::to_string(i * i)});
  doc.Table(rows, {0.5, 0.5});
  Figure fig({.width_mm = 300, .height_mm = 80});  // wider than the page: scaled down
  fig.At(0, 0).x.label = "UniqueAxisLabel";
  fig.At(0, 0).Add(Line{.x = {0, 1, 2}, .y = {0, 1, 4}});
  doc.AddFigure(fig, "Caption under the figure");
  doc.Box("A failure box", FromHex(0xFDECEA), FromHex(0xB42318));
  EXPECT_GE(doc.pages(), 3);
  const int pages = doc.pages();
  const std::string pdf = doc.Finish();
  ASSERT_EQ(pdf.substr(0, 5), "%PDF-");
  const std::string text = PdfText(pdf);
  EXPECT_NE(text.find("UniqueAxisLabel"), std::string::npos);  // drawn as text, not pixels
  EXPECT_NE(text.find("Caption under the figure"), std::string::npos);
  EXPECT_NE(text.find("row 119"), std::string::npos);
  // The table's header is repeated on every page it runs over.
  std::size_t headers = 0;
  for (std::size_t at = text.find("name"); at != std::string::npos; at = text.find("name", at + 4))
    ++headers;
  EXPECT_GE(headers, 2u);
  std::size_t breaks = 0;
  for (char c : text) breaks += c == '\f';
  EXPECT_EQ(static_cast<int>(breaks), pages);
}

// A subsection heading goes to the next page with the figure after it when the two do not fit
// together, instead of staying alone at the foot of the page; with room for both it stays.
TEST(Document, AHeadingStaysWithTheFigureAfterIt) {
  DocumentOptions o;
  o.draw = false;
  Document doc(o);
  doc.Heading("Section", 1, "Section");
  std::string words;
  for (int i = 0; i < 150; ++i) words += "words filling most of the first page ";
  doc.Paragraph(words);
  doc.Heading("Figure heading", 2, "Figure heading", "fh");
  Figure fig({.width_mm = 150, .height_mm = 120});
  fig.At(0, 0).Add(Line{.x = {0, 1}, .y = {0, 1}});
  doc.AddFigure(fig, "caption", "the figure");
  doc.Heading("Small heading", 2, "Small heading", "sh");
  doc.Paragraph("one line");
  doc.Heading("Last heading", 3, "Last heading", "lh");  // nothing after it: drawn at the end
  doc.Flush();
  int heading_page = 0, figure_page = 0, small_page = 0, last_page = 0;
  for (const Anchor& a : doc.anchors()) {
    if (a.name == "fh") heading_page = a.page;
    if (a.title == "the figure") figure_page = a.page;
    if (a.name == "sh") small_page = a.page;
    if (a.name == "lh") last_page = a.page;
  }
  EXPECT_EQ(heading_page, 2);
  EXPECT_EQ(figure_page, 2);
  EXPECT_EQ(small_page, 2);
  EXPECT_EQ(last_page, 2);
}

}  // namespace
}  // namespace magpend::plot
