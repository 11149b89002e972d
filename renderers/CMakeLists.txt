# renderers/: the only code that talks to Cairo/Pango (plot/), OSMesa and libwebp (scene/). Each
# library takes every source of its folder (CMake finds them: a new file needs no list).
file(GLOB MAGPEND_PLOT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plot/*.cpp)
add_library(magpend_plot STATIC ${MAGPEND_PLOT})
target_link_libraries(magpend_plot PUBLIC magpend_core PkgConfig::PANGOCAIRO PkgConfig::CAIRO)

# magpend_scene: 3-D scenes drawn off-screen by OSMesa, and animated WebP output.
file(GLOB MAGPEND_SCENE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp)
add_library(magpend_scene STATIC ${MAGPEND_SCENE})
target_link_libraries(magpend_scene PUBLIC magpend_plot magpend_core PRIVATE PkgConfig::OSMESA
                      PkgConfig::WEBPMUX)

# magpend_figures: experiment outputs → plot Figures (no Cairo here): every figures/*.cpp, one file
# per family of analysis kinds with its panel builders and its rows of the panel table.
file(GLOB MAGPEND_FIGURES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/figures/*.cpp)
add_library(magpend_figures STATIC ${MAGPEND_FIGURES})
target_link_libraries(magpend_figures PUBLIC magpend_plot magpend_scene magpend_core)
