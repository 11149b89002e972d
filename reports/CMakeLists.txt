# libmagpend_reports: assembly of outputs into an index (the full report builds on this).
add_library(magpend_reports STATIC index.cpp report.cpp)
target_include_directories(magpend_reports PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(magpend_reports PUBLIC magpend_core magpend_figures)
