# libmagpend_reports: the index of an output folder, and the full report: a document model built
# once from the results (build_report), written as the page (html_writer) and the PDF
# (pdf_writer), with the manifest.
file(GLOB MAGPEND_REPORTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(magpend_reports STATIC ${MAGPEND_REPORTS_SOURCES})
add_dependencies(magpend_reports magpend_revision)  # version.hpp's revision is current
target_link_libraries(magpend_reports PUBLIC magpend_core magpend_figures PRIVATE PkgConfig::GLIB)
