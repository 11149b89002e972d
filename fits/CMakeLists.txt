# libmagpend_fits: every Ceres problem of the project (only this folder includes Ceres).
file(GLOB MAGPEND_FITS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(magpend_fits STATIC ${MAGPEND_FITS_SOURCES})
target_link_libraries(magpend_fits PUBLIC magpend_core PRIVATE Ceres::ceres)
