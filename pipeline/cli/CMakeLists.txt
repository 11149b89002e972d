# libmagpend_app: what the subcommands do (testable without a process); `magpend`: the CLI itself.
add_library(magpend_app STATIC runner.cpp probe.cpp forced.cpp sweeps.cpp fit_command.cpp
                               make_rules.cpp)
target_include_directories(magpend_app PUBLIC ${CMAKE_SOURCE_DIR}/pipeline ${CMAKE_SOURCE_DIR})
target_link_libraries(magpend_app PUBLIC magpend_core magpend_fits magpend_reports magpend_figures)

add_executable(magpend main.cpp)
target_link_libraries(magpend PRIVATE magpend_app CLI11::CLI11)
set_target_properties(magpend PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
