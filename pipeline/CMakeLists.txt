# The orchestration, on top of everything: spec reading (spec/), the analysis kinds (kinds/, one
# file per family of kinds), the runner, make rules, profiles and the subcommands (cli/), all in
# libmagpend_app (testable without a process), and `magpend`, the CLI itself (cli/main.cpp only
# dispatches). CMake finds the sources: a new file needs no list.
file(GLOB MAGPEND_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinds/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/spec/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM MAGPEND_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(magpend_app STATIC ${MAGPEND_APP_SOURCES})
add_dependencies(magpend_app magpend_revision)  # version.hpp's revision is current
target_link_libraries(magpend_app PUBLIC magpend_core magpend_fits magpend_reports magpend_figures
                      CLI11::CLI11 PRIVATE yaml-cpp)

add_executable(magpend cli/main.cpp)
target_link_libraries(magpend PRIVATE magpend_app)
set_target_properties(magpend PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
