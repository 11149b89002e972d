// A PDF one can navigate: outline entries and named destinations for headings, figures and
// tables, a contents line that links with its page, page numbers, metadata, SOURCE_DATE_EPOCH;
// PNGs that carry their dpi. Checked with poppler's pdfinfo / pdftotext (skipped without them).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/io/atomic_file.hpp"
#include "renderers/plot/document.hpp"
#include "renderers/plot/output.hpp"
#include "tests/testing/scratch_dir.hpp"

namespace magpend::plot {
namespace {

bool HavePoppler() {
  return std::system(
             "command -v pdfinfo >/dev/null 2>&1 && command -v pdftotext >/dev/null 2>&1") == 0;
}

std::string Output(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out;
}

Figure SmallFigure() {
  Figure fig({.width_mm = 80, .height_mm = 50});
  fig.At(0, 0).Add(Line{.x = {0, 1, 2}, .y = {0, 1, 4}});
  return fig;
}

// Two passes as the report's PDF does: the first lays out, the second draws with the pages.
std::string NavigableDocument() {
  DocumentOptions o;
  o.title = "Navigation title";
  o.author = "The magpend developers";
  o.subject = "Subject line";
  o.keywords = "pendulum, coils";
  auto write = [&](bool draw, const std::string& second_page) {
    DocumentOptions x = o;
    x.draw = draw;
    Document d(x);
    d.Heading("Title", 0, "Title");
    d.ContentsLine("Second section", 1, second_page, "sec-two");
    d.Heading("First section", 1, "First section", "sec-one");
    d.Table({{"a", "b"}, {"1", "2"}}, {0.5, 0.5}, true, 0.0, "Table: first");
    d.Heading("Second section", 1, "Second section", "sec-two");
    d.AddFigure(SmallFigure(), "A caption", "Figure: small");
    int page = 0;
    for (const Anchor& a : d.anchors())
      if (a.name == "sec-two") page = a.page;
    return std::make_pair(d.Finish(), page);
  };
  const int page = write(false, "").second;
  EXPECT_EQ(page, 3);
  return write(true, std::to_string(page)).first;
}

TEST(Navigation, OutlineDestinationsContentsPageNumbersAndMetadata) {
  if (!HavePoppler()) GTEST_SKIP() << "pdfinfo / pdftotext not installed";
  const test::ScratchDir dir("navigation");
  const auto pdf = dir / "doc.pdf";
  WriteFileAtomically(pdf, NavigableDocument());
  const std::string info = Output("pdfinfo " + pdf.string());
  EXPECT_NE(info.find("Title:           Navigation title"), std::string::npos) << info;
  EXPECT_NE(info.find("Author:          The magpend developers"), std::string::npos);
  EXPECT_NE(info.find("Subject:         Subject line"), std::string::npos);
  EXPECT_NE(info.find("Keywords:        pendulum, coils"), std::string::npos);
  EXPECT_NE(info.find("Pages:           3"), std::string::npos);
  const std::string dests = Output("pdfinfo -dests " + pdf.string());
  EXPECT_NE(dests.find("\"sec-one\""), std::string::npos) << dests;
  EXPECT_NE(dests.find("\"sec-two\""), std::string::npos);
  // The figure's destination lies on the second section's page.
  EXPECT_NE(dests.find("   3 [ XYZ"), std::string::npos);
  // The outline and the link are in the file (cairo writes them uncompressed).
  const std::string bytes = ReadFile(pdf);
  EXPECT_NE(bytes.find("/Outlines"), std::string::npos);
  EXPECT_NE(bytes.find("(Figure: small)"), std::string::npos);
  EXPECT_NE(bytes.find("(Table: first)"), std::string::npos);
  EXPECT_NE(bytes.find("/Subtype /Link"), std::string::npos);
  // The contents line shows the page; every page its number at the foot.
  const std::string p1 = Output("pdftotext -f 1 -l 1 -layout " + pdf.string() + " -");
  EXPECT_NE(p1.find("Second section"), std::string::npos);
  EXPECT_NE(p1.find('3'), std::string::npos);
  for (int p = 1; p <= 3; ++p) {
    const std::string text = Output("pdftotext -f " + std::to_string(p) + " -l " +
                                    std::to_string(p) + " " + pdf.string() + " -");
    EXPECT_NE(text.find(std::to_string(p)), std::string::npos) << "page " << p;
  }
}

TEST(Navigation, PdfDatesFollowSourceDateEpoch) {
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);  // 2023-11-14T22:13:20Z
  EXPECT_EQ(SourceDate(), "2023-11-14T22:13:20Z");
  const std::string pdf = RenderToBytes(SmallFigure(), OutputFormat::kPdf);
  ::unsetenv("SOURCE_DATE_EPOCH");
  EXPECT_NE(pdf.find("/CreationDate (20231114221320"), std::string::npos);
  EXPECT_EQ(SourceDate(), "2026-01-01T00:00:00Z");
  ::setenv("SOURCE_DATE_EPOCH", "not a number", 1);
  EXPECT_EQ(SourceDate(), "2026-01-01T00:00:00Z");
  ::unsetenv("SOURCE_DATE_EPOCH");
}

TEST(Navigation, PngCarriesItsDpi) {
  Figure fig({.width_mm = 40, .height_mm = 30, .dpi = 254});
  fig.At(0, 0).Add(Line{.x = {0, 1}, .y = {0, 1}});
  const std::string png = RenderToBytes(fig, OutputFormat::kPng);
  const std::size_t at = png.find("pHYs");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(at, 8U + 25U + 4U);  // right after IHDR
  auto u32 = [&](std::size_t i) {
    return (static_cast<unsigned char>(png[i]) << 24) |
           (static_cast<unsigned char>(png[i + 1]) << 16) |
           (static_cast<unsigned char>(png[i + 2]) << 8) | static_cast<unsigned char>(png[i + 3]);
  };
  EXPECT_EQ(u32(at + 4), 10000U);  // 254 dpi = 10000 pixels per metre
  EXPECT_EQ(u32(at + 8), 10000U);
  EXPECT_EQ(png[at + 12], 1);
  // Still a PNG that decodes, once pHYs, however often it is set.
  EXPECT_NO_THROW(DecodePng(png));
  const std::string again = WithPngDpi(png, 72);
  EXPECT_EQ(again.find("pHYs", at + 4), std::string::npos);
  EXPECT_NO_THROW(DecodePng(again));
  EXPECT_THROW(WithPngDpi("not a png", 72), PlotError);
}

}  // namespace
}  // namespace magpend::plot
