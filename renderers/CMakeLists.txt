# renderers/: the only code that talks to Cairo/Pango (plot/) and, later, OSMesa (scene/).
add_library(magpend_plot STATIC
  plot/color.cpp
  plot/figure.cpp
  plot/layout.cpp
  plot/output.cpp
  plot/renderer.cpp
  plot/ticks.cpp)
target_include_directories(magpend_plot PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(magpend_plot PUBLIC magpend_core PkgConfig::PANGOCAIRO PkgConfig::CAIRO)

# magpend_figures: experiment outputs → plot Figures (no Cairo here).
add_library(magpend_figures STATIC figures/figures.cpp)
target_link_libraries(magpend_figures PUBLIC magpend_plot magpend_core)
