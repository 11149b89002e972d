# libmagpend_reports: the index of an output folder, and the full report: a document model built
# once from the results (build_report), written as the page (html_writer) and the PDF
# (pdf_writer), with the manifest.
add_library(magpend_reports STATIC
  build_entry.cpp
  build_report.cpp
  compare.cpp
  document.cpp
  format.cpp
  html_writer.cpp
  index.cpp
  manifest.cpp
  paper_text.cpp
  pdf_writer.cpp
  report.cpp
  results.cpp
  sha256.cpp)
target_link_libraries(magpend_reports PUBLIC magpend_core magpend_figures PRIVATE PkgConfig::GLIB)
